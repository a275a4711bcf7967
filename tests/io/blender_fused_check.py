# Run by fused_test.cpp: blender -b --factory-startup --python blender_fused_check.py -- FILE.obj...
# Imports each fused OBJ with Blender's own importer (bpy.ops.wm.obj_import) and checks it as the
# issue's "done when" asks: every edge manifold (bmesh e.is_manifold: exactly two faces), plus the
# counts a test can compare with the file. One line per object:
#   SKETCHFORM_FUSED file object vertices=N faces=N quads=N edges=N manifold_edges=N nonmanifold_edges=N colour_attributes=N
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "blender"))
import sketchform_blender as sf  # noqa: E402

import bmesh  # noqa: E402

for path in sf.script_args():
    for ob in sf.import_obj(path):
        bm = bmesh.new()
        bm.from_mesh(ob.data)
        manifold = sum(1 for e in bm.edges if e.is_manifold)
        quads = sum(1 for f in bm.faces if len(f.verts) == 4)
        colours = len(getattr(ob.data, "color_attributes", []))
        print("SKETCHFORM_FUSED %s %s vertices=%d faces=%d quads=%d edges=%d manifold_edges=%d nonmanifold_edges=%d colour_attributes=%d"
              % (path, ob.name, len(bm.verts), len(bm.faces), quads, len(bm.edges), manifold,
                 len(bm.edges) - manifold, colours))
        bm.free()
