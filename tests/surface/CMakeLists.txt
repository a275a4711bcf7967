sketchform_test(surface_tests
  SOURCES subdivide_test.cpp ../generate/mesh_properties.cpp
  LIBS sf_surface sf_generate)
# Fuse (issue 15): the engine's fuse on analytic shapes, and every example through io's fuseDocument.
sketchform_test(fuse_tests
  SOURCES fuse_test.cpp
  LIBS sf_io sf_surface sf_generate)
