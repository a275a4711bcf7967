# The anchor for `sketchform bench --synthetic 21 --subdivide 2` (README, "Speed"): the same meshes in
# Blender 3.4, subdivided by Blender's own Subdivision Surface modifier at level 2 (its defaults), timed
# per frame_set while they deform. Each object gets the second pose as a shape key whose value is
# animated from 0 to 1, so every frame changes every mesh and Blender re-subdivides all of them, as
# Sketchform does. Run by hand:
#   sketchform bench --synthetic 21 --frames 1 --save syn21.sketchform
#   sketchform export syn21.sketchform -o a.obj --frame 1
#   sketchform export syn21.sketchform -o b.obj --frame 24
#   blender -b --factory-startup --python tests/bench/blender_subdivision_anchor.py -- a.obj b.obj [THREADS]
# Prints the first evaluated frame and the median of the 48 frames after, in milliseconds.
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "blender"))
import sketchform_blender as sf  # noqa: E402

import bpy  # noqa: E402

args = sf.script_args()
first_pose, second_pose = args[0], args[1]
threads = int(args[2]) if len(args) > 2 else 2
scene = bpy.context.scene
scene.render.threads_mode = "FIXED"
scene.render.threads = threads


imported = sf.import_obj


meshes = imported(first_pose)
for ob in meshes:
    ob.name = "anchor:" + ob.name
targets = {o.name: o for o in imported(second_pose)}
for ob in meshes:
    other = targets[ob.name[len("anchor:"):]]
    ob.shape_key_add(name="Basis")
    key = ob.shape_key_add(name="Pose")
    for i, v in enumerate(other.data.vertices):
        key.data[i].co = v.co
    key.value = 0.0
    key.keyframe_insert("value", frame=1)
    key.value = 1.0
    key.keyframe_insert("value", frame=49)
    bpy.data.objects.remove(other)
    modifier = ob.modifiers.new("Subdivision", "SUBSURF")
    modifier.levels = 2
    modifier.render_levels = 2
scene.frame_start, scene.frame_end = 1, 49
t0 = time.perf_counter()
scene.frame_set(1)
bpy.context.evaluated_depsgraph_get()
first = (time.perf_counter() - t0) * 1e3
times = []
for frame in range(2, 50):
    t0 = time.perf_counter()
    scene.frame_set(frame)
    times.append((time.perf_counter() - t0) * 1e3)
depsgraph = bpy.context.evaluated_depsgraph_get()
vertices = sum(len(o.evaluated_get(depsgraph).data.vertices) for o in meshes)
print("SKETCHFORM_ANCHOR objects=%d vertices=%d first_ms=%.1f median_ms=%.1f threads=%d"
      % (len(meshes), vertices, first, statistics.median(times), threads))
