# tools/blender/sketchform_blender.py: what Sketchform's Blender scripts share (the checks in tests/io and
# tests/bench, the README's preview in assets/). Blender 3.4 from Debian, run as
#   blender -b --factory-startup --python SCRIPT.py -- ARGS...
# A script finds this module beside the repository's root:
#   sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "blender"))
import sys
import warnings


def script_args():
    """The script's own arguments: everything after "--" on Blender's command line."""
    return sys.argv[sys.argv.index("--") + 1:]


def allow_gltf_addon():
    """Debian's numpy no longer has numpy.bool, which Blender 3.4's glTF add-on still uses: the alias,
    made before the add-on is first imported (call it before importing a glTF file)."""
    import numpy

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if not hasattr(numpy, "bool"):
            numpy.bool = numpy.bool_


def import_obj(path):
    """Imports `path` with Blender's own OBJ importer and returns the mesh objects it added (the factory
    scene has a cube of its own). A failed import prints SKETCHFORM_IMPORT_FAILED and exits 1."""
    import bpy

    before = set(bpy.data.objects)
    result = bpy.ops.wm.obj_import(filepath=path)
    if result != {"FINISHED"}:
        print("SKETCHFORM_IMPORT_FAILED", path, result)
        sys.exit(1)
    return [o for o in bpy.data.objects if o not in before and o.type == "MESH"]
