# Renders a glTF file exported by Sketchform with Blender (its own glTF importer and Cycles on the CPU,
# so no GPU or display is needed): one PNG per frame of the file's animation, for the README's picture of
# an export playing in another tool. Run by assets/render-previews.sh:
#   blender -b --factory-startup --python-exit-code 1 --python assets/blender_gltf_preview.py -- \
#       FILE.glb OUT_PREFIX WIDTH HEIGHT
# writes OUT_PREFIX0000.png, OUT_PREFIX0001.png, ... (frame 0 is the file's time 0).
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools", "blender"))
import sketchform_blender as sf  # noqa: E402

sf.allow_gltf_addon()

import bpy  # noqa: E402
from mathutils import Vector  # noqa: E402

path, prefix, width, height = sf.script_args()[:4]

for ob in list(bpy.data.objects):
    bpy.data.objects.remove(ob, do_unlink=True)
scene = bpy.context.scene
scene.render.fps = 24
if bpy.ops.import_scene.gltf(filepath=path) != {"FINISHED"}:
    sys.exit(1)

# The last key of any action is the end of the animation.
last = 0
for action in bpy.data.actions:
    last = max(last, int(math.ceil(action.frame_range[1])))
scene.frame_start, scene.frame_end = 0, last

# Frame the meshes at frame 0 from the front and a little above, as `sketchform render` does.
scene.frame_set(0)
lo, hi = Vector((1e9, 1e9, 1e9)), Vector((-1e9, -1e9, -1e9))
for ob in scene.objects:
    if ob.type == "MESH":
        for corner in ob.bound_box:
            p = ob.matrix_world @ Vector(corner)
            lo, hi = Vector(map(min, lo, p)), Vector(map(max, hi, p))
centre, radius = (lo + hi) / 2, (hi - lo).length / 2
camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
scene.collection.objects.link(camera)
scene.camera = camera
direction = Vector((math.sin(math.radians(30)), -math.cos(math.radians(30)), 0.45)).normalized()
camera.location = centre + direction * radius * 2.6
camera.rotation_euler = (centre - camera.location).to_track_quat("-Z", "Y").to_euler()
sun = bpy.data.objects.new("Sun", bpy.data.lights.new("Sun", "SUN"))
sun.data.energy = 3.0
sun.rotation_euler = (math.radians(40), math.radians(10), math.radians(30))
scene.collection.objects.link(sun)
world = bpy.data.worlds.new("World")
world.color = (0.55, 0.6, 0.68)
scene.world = world

scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = 16
scene.cycles.use_denoising = False
scene.render.resolution_x, scene.render.resolution_y = int(width), int(height)
scene.render.resolution_percentage = 100
scene.render.film_transparent = False
scene.view_settings.view_transform = "Standard"  # Filmic (the default) washes the colours out
scene.render.image_settings.file_format = "PNG"
for frame in range(scene.frame_start, scene.frame_end + 1):
    scene.frame_set(frame)
    scene.render.filepath = "%s%04d.png" % (prefix, frame)
    bpy.ops.render.render(write_still=True)
