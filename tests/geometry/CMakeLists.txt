sketchform_test(geometry_tests
  SOURCES polyline_test.cpp function_test.cpp segment_bvh_test.cpp
  LIBS sf_geometry)
