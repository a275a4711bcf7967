# Run by obj_test.cpp: blender -b --factory-startup --python blender_face_counts.py -- FILE.obj
# Imports the OBJ with Blender's own importer and prints how many faces of each vertex count it made,
# counting only the objects the import added (the factory scene has a cube), and the diffuse colour
# of each material the import gave them (from the .mtl beside the OBJ).
import sys

import bpy

path = sys.argv[sys.argv.index("--") + 1]
before = set(bpy.data.objects)
result = bpy.ops.wm.obj_import(filepath=path)
if result != {"FINISHED"}:
    print("SKETCHFORM_IMPORT_FAILED", result)
    sys.exit(1)

counts = {}
imported = [ob for ob in bpy.data.objects if ob not in before and ob.type == "MESH"]
for ob in imported:
    for polygon in ob.data.polygons:
        counts[len(polygon.vertices)] = counts.get(len(polygon.vertices), 0) + 1
for ob in imported:
    for material in ob.data.materials:
        r, g, b, _ = material.diffuse_color
        print("SKETCHFORM_MATERIAL %s %.3f %.3f %.3f" % (material.name, r, g, b))
print("SKETCHFORM_FACES objects=%d %s" % (len(imported), " ".join("%d:%d" % kv for kv in sorted(counts.items()))))
