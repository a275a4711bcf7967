# Run by obj_test.cpp: blender -b --factory-startup --python blender_face_counts.py -- FILE.obj
# Imports the OBJ with Blender's own importer and prints how many faces of each vertex count it made,
# counting only the objects the import added (the factory scene has a cube), and the diffuse colour
# of each material the import gave them (from the .mtl beside the OBJ).
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "blender"))
import sketchform_blender as sf  # noqa: E402

path = sf.script_args()[0]
imported = sf.import_obj(path)
counts = {}
for ob in imported:
    for polygon in ob.data.polygons:
        counts[len(polygon.vertices)] = counts.get(len(polygon.vertices), 0) + 1
for ob in imported:
    for material in ob.data.materials:
        r, g, b, _ = material.diffuse_color
        print("SKETCHFORM_MATERIAL %s %.3f %.3f %.3f" % (material.name, r, g, b))
print("SKETCHFORM_FACES objects=%d %s" % (len(imported), " ".join("%d:%d" % kv for kv in sorted(counts.items()))))
