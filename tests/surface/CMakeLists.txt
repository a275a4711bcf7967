sketchform_test(surface_tests
  SOURCES subdivide_test.cpp ../generate/mesh_properties.cpp
  LIBS sf_surface sf_generate)
