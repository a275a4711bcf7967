sketchform_test(geometry_tests
  SOURCES polyline_test.cpp function_test.cpp segment_bvh_test.cpp
  LIBS sf_geometry)
# The triangle BVH is tested on generated meshes, so this executable also links the generators.
sketchform_test(mesh_bvh_tests
  SOURCES mesh_bvh_test.cpp
  LIBS sf_geometry sf_generate)
