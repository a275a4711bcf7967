# The example projects in assets/ as a regression suite: every project loads, generates at chosen frames,
# passes the shared mesh checks (compiled in from tests/generate), and matches the counts and geometry
# hashes recorded in expected.txt. Re-record with SKETCHFORM_RECORD_GALLERY=1 (assets/README.md).
sketchform_test(gallery_tests
  SOURCES gallery_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../generate/mesh_properties.cpp
  LIBS sf_io sf_eval sf_anim)

# Every project rendered on lavapipe (validation on) against a golden image in golden/.
sketchform_test(gallery_render_tests
  SOURCES gallery_render_test.cpp
  LIBS sf_io sf_eval sf_render)
