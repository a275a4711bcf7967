sketchform_test(core_tests
  SOURCES result_test.cpp
  LIBS sf_core)
