# Run by obj_test.cpp: blender -b --factory-startup --python blender_subdivision_check.py -- PLAIN.obj OURS.obj
# Imports PLAIN (Sketchform's export without subdivision) and gives each object Blender 3.4's own
# Subdivision Surface modifier at level 2 with its defaults (Catmull-Clark, quality 3, limit surface,
# boundary smooth "All", UV smooth "Keep Boundaries"); imports OURS (export --subdivide 2) and compares
# each object with its namesake: counts, faces that are not quads, and the farthest any vertex of one
# lies from the nearest vertex of the other (both ways), and the same for UVs at those vertices. One line
# per object:
#   SKETCHFORM_SUBDIV object size=S reach=R blender_vertices=N ours_vertices=N blender_faces=N ours_faces=N
#     ours_non_quads=N to_ours=D to_blender=D uv=D
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "blender"))
import sketchform_blender as sf  # noqa: E402

import bpy  # noqa: E402
from mathutils import kdtree  # noqa: E402

plain, ours = sf.script_args()
imported = sf.import_obj


def tree(points):
    t = kdtree.KDTree(len(points))
    for i, p in enumerate(points):
        t.insert(p, i)
    t.balance()
    return t


def farthest(points, other_tree):
    return max(other_tree.find(p)[2] for p in points)


def corner_uvs(mesh):
    # Per vertex, the UVs of its corners (a seam vertex has several).
    uvs = [[] for _ in mesh.vertices]
    layer = mesh.uv_layers.active.data
    for loop in mesh.loops:
        uvs[loop.vertex_index].append(tuple(layer[loop.index].uv))
    return uvs


base = imported(plain)
for ob in base:
    ob.name = "plain:" + ob.name
    modifier = ob.modifiers.new("Subdivision", "SUBSURF")
    modifier.levels = 2
    modifier.render_levels = 2
ours_objects = {o.name: o for o in imported(ours)}
depsgraph = bpy.context.evaluated_depsgraph_get()
for ob in base:
    name = ob.name[len("plain:"):]
    mine = ours_objects.get(name)
    if mine is None:
        print("SKETCHFORM_MISSING", name)
        continue
    theirs = ob.evaluated_get(depsgraph).to_mesh()
    a = [v.co.copy() for v in theirs.vertices]
    b = [v.co.copy() for v in mine.data.vertices]
    ta, tb = tree(a), tree(b)
    to_ours = farthest(a, tb)
    to_blender = farthest(b, ta)
    # UVs: for each of our vertices, every corner UV must be one Blender has at the matching vertex.
    uv_a, uv_b = corner_uvs(theirs), corner_uvs(mine.data)
    uv_error = 0.0
    for i, p in enumerate(b):
        j = ta.find(p)[1]
        for uv in set(uv_b[i]):
            uv_error = max(uv_error, min(max(abs(uv[0] - w[0]), abs(uv[1] - w[1])) for w in uv_a[j]))
    size = max(ob.dimensions)
    reach = max(max(abs(c) for c in p) for p in a)  # float rounding grows with the distance from the origin
    print("SKETCHFORM_SUBDIV %s size=%g reach=%g blender_vertices=%d ours_vertices=%d blender_faces=%d ours_faces=%d "
          "ours_non_quads=%d to_ours=%g to_blender=%g uv=%g"
          % (name, size, reach, len(theirs.vertices), len(mine.data.vertices), len(theirs.polygons),
             len(mine.data.polygons), sum(1 for f in mine.data.polygons if len(f.vertices) != 4),
             to_ours, to_blender, uv_error))
    ob.evaluated_get(depsgraph).to_mesh_clear()
