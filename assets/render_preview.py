# Renders an OBJ written by `sketchform export` to a PNG with Blender's Cycles on the CPU, for the
# README's pictures until Sketchform's own renderer exists (issue 4). Not part of the build or tests.
#   blender -b --factory-startup --python assets/render_preview.py -- IN.obj OUT.png [WIDTH HEIGHT]
import math
import sys

import bpy
from mathutils import Vector

args = sys.argv[sys.argv.index("--") + 1:]
src, dst = args[0], args[1]
width, height = (int(args[2]), int(args[3])) if len(args) >= 4 else (640, 400)

bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.wm.obj_import(filepath=src, forward_axis="NEGATIVE_Z", up_axis="Y")
objects = [o for o in bpy.context.scene.objects if o.type == "MESH"]
lo = Vector((1e9, 1e9, 1e9))
hi = Vector((-1e9, -1e9, -1e9))
for o in objects:
    bpy.context.view_layer.objects.active = o
    bpy.ops.object.shade_smooth()
    for corner in o.bound_box:
        w = o.matrix_world @ Vector(corner)
        lo = Vector(map(min, lo, w))
        hi = Vector(map(max, hi, w))
    if not o.data.materials:
        mat = bpy.data.materials.new(o.name)
        mat.diffuse_color = (0.8, 0.8, 0.8, 1)
        o.data.materials.append(mat)
centre = (lo + hi) / 2
size = (hi - lo).length

scene = bpy.context.scene
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = 128
scene.cycles.use_denoising = False
scene.render.resolution_x, scene.render.resolution_y = width, height
scene.render.film_transparent = False
world = bpy.data.worlds.new("world")
world.color = (0.9, 0.92, 0.95)
world.use_nodes = True
world.node_tree.nodes["Background"].inputs[0].default_value = (0.85, 0.88, 0.93, 1)
world.node_tree.nodes["Background"].inputs[1].default_value = 0.6
scene.world = world

cam_data = bpy.data.cameras.new("camera")
cam_data.lens = 50
cam = bpy.data.objects.new("camera", cam_data)
scene.collection.objects.link(cam)
direction = Vector((1.0, -1.6, 0.9)).normalized()
cam.location = centre + direction * size * 1.7
cam.rotation_euler = (centre - cam.location).to_track_quat("-Z", "Y").to_euler()
scene.camera = cam

sun_data = bpy.data.lights.new("sun", "SUN")
sun_data.energy = 3.0
sun_data.angle = math.radians(10)
sun = bpy.data.objects.new("sun", sun_data)
sun.rotation_euler = (math.radians(40), math.radians(10), math.radians(-30))
scene.collection.objects.link(sun)

scene.render.filepath = dst
bpy.ops.render.render(write_still=True)
