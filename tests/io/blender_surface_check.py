# Run by obj_test.cpp: blender -b --factory-startup --python blender_surface_check.py -- FILE.obj...
# Imports each OBJ with Blender's own importer and measures each object it adds as a 3D-printing check
# or a boolean would: edges of one face (boundary) and how many loops they make, edges of three or
# more faces, vertices within 1e-6 of the object's size of another (bmesh find_doubles, what Merge by
# Distance would remove), and faces of (near) zero area. One line per object:
#   SKETCHFORM_SURFACE file object boundary_loops=N boundary_edges=N nonmanifold_edges=N doubles=N zero_area=N
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "blender"))
import sketchform_blender as sf  # noqa: E402

import bmesh  # noqa: E402

for path in sf.script_args():
    for ob in sf.import_obj(path):
        bm = bmesh.new()
        bm.from_mesh(ob.data)
        size = max(ob.dimensions) if max(ob.dimensions) > 0 else 1.0
        boundary = [e for e in bm.edges if len(e.link_faces) == 1]
        nonmanifold = sum(1 for e in bm.edges if len(e.link_faces) > 2)
        # Boundary loops: connected groups of boundary edges.
        remaining = set(boundary)
        loops = 0
        while remaining:
            loops += 1
            stack = [remaining.pop()]
            while stack:
                e = stack.pop()
                for v in e.verts:
                    for other in v.link_edges:
                        if other in remaining:
                            remaining.discard(other)
                            stack.append(other)
        doubles = len(bmesh.ops.find_doubles(bm, verts=bm.verts, dist=1e-6 * size)["targetmap"])
        zero_area = sum(1 for f in bm.faces if f.calc_area() <= 1e-12 * size * size)
        print("SKETCHFORM_SURFACE %s %s boundary_loops=%d boundary_edges=%d nonmanifold_edges=%d doubles=%d zero_area=%d"
              % (path, ob.name, loops, len(boundary), nonmanifold, doubles, zero_area))
        bm.free()
