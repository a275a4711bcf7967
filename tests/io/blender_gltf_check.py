# Run by gltf_clients_test.cpp:
#   blender -b --factory-startup --python-exit-code 1 --python blender_gltf_check.py -- \
#       FILE.glb FPS FRACTION FRAME=FRAME.obj...
# Imports FILE.glb with Blender 3.4's own glTF importer, then for each FRAME (frames after the first
# exported one, at FPS) sets the scene there and compares every shown mesh object (its evaluated mesh:
# shape keys and animation applied, in world space, converted back to glTF's y-up axes) with the object
# of the same name in Sketchform's OBJ export of that frame: every vertex of each must lie within
# FRACTION of the object's largest extent of a vertex of the other. Prints one line per node,
#   SKETCHFORM_NODE <name>|<parent name or empty>|<component extra or empty>
# and one line per frame, SKETCHFORM_FRAME <frame> objects=<n> worst=<fraction of the tolerance>;
# exits 1 with SKETCHFORM_MISMATCH lines when anything differs.
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "blender"))
import sketchform_blender as sf  # noqa: E402

sf.allow_gltf_addon()

import bpy  # noqa: E402
from mathutils import kdtree  # noqa: E402

args = sf.script_args()
path, fps, fraction = args[0], float(args[1]), float(args[2])
pairs = [a.split("=", 1) for a in args[3:]]

for ob in list(bpy.data.objects):
    bpy.data.objects.remove(ob, do_unlink=True)
scene = bpy.context.scene
scene.render.fps = max(1, round(fps))
scene.render.fps_base = scene.render.fps / fps
result = bpy.ops.import_scene.gltf(filepath=path)
if result != {"FINISHED"}:
    print("SKETCHFORM_IMPORT_FAILED", result)
    sys.exit(1)

for ob in bpy.data.objects:
    parent = ob.parent.name if ob.parent else ""
    print("SKETCHFORM_NODE %s|%s|%s" % (ob.name, parent, ob.get("component", "")))


def obj_name(name):
    return "".join("_" if ord(c) <= 0x20 or ord(c) == 0x7F or c == "#" else c for c in name)


def parse_obj(text):
    objects, current = {}, None
    for line in text.splitlines():
        if line.startswith("o "):
            current = line[2:].strip()
            objects[current] = []
        elif line.startswith("v ") and current is not None:
            objects[current].append(tuple(float(x) for x in line.split()[1:4]))
    return objects


def tree(points):
    t = kdtree.KDTree(len(points))
    for i, p in enumerate(points):
        t.insert(p, i)
    t.balance()
    return t


failed = False
for frame_text, obj_path in pairs:
    frame = float(frame_text)
    scene.frame_set(int(frame), subframe=frame - int(frame))
    depsgraph = bpy.context.evaluated_depsgraph_get()
    expected = parse_obj(open(obj_path).read())
    shown = {}
    for ob in bpy.data.objects:
        if ob.type != "MESH":
            continue
        evaluated = ob.evaluated_get(depsgraph)
        world = evaluated.matrix_world
        if abs(world.determinant()) < 1e-12:
            continue  # scaled to zero: hidden
        mesh = evaluated.to_mesh()
        # Blender is z-up; glTF (and Sketchform) y-up: the importer mapped (x, y, z) to (x, -z, y).
        points = [tuple(world @ v.co) for v in mesh.vertices]
        evaluated.to_mesh_clear()
        name = obj_name(ob.get("component", ob.name))
        shown[name] = [(x, z, -y) for (x, y, z) in points]
    worst = 0.0
    for name in sorted(set(expected) | set(shown)):
        if name not in shown or name not in expected:
            print("SKETCHFORM_MISMATCH frame %g: %s is %s" % (frame, name, "missing in Blender" if name not in shown else "not in the OBJ"))
            failed = True
            continue
        a, b = expected[name], shown[name]
        lo = [min(p[k] for p in a) for k in range(3)]
        hi = [max(p[k] for p in a) for k in range(3)]
        extent = max(hi[k] - lo[k] for k in range(3))
        tolerance = fraction * extent + 1e-5 * max(extent, 1.0)
        error = 0.0
        for points, other in ((a, tree(b)), (b, tree(a))):
            for p in points:
                error = max(error, other.find(p)[2])
        if error > tolerance:
            print("SKETCHFORM_MISMATCH frame %g: %s is off by %g (tolerance %g)" % (frame, name, error, tolerance))
            failed = True
        worst = max(worst, error / tolerance)
    print("SKETCHFORM_FRAME %g objects=%d worst=%.3f" % (frame, len(shown), worst))

sys.exit(1 if failed else 0)
