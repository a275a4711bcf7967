sketchform_test(scene_tests
  SOURCES document_test.cpp
  LIBS sf_scene)
