sketchform_test(pick_tests
  SOURCES picker_test.cpp
  LIBS sf_pick)
