sketchform_test(core_tests
  SOURCES result_test.cpp utf8_test.cpp
  LIBS sf_core)
