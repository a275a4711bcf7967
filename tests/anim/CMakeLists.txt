sketchform_test(anim_tests
  SOURCES easing_test.cpp keyframes_test.cpp interpolate_test.cpp timeline_test.cpp evaluate_test.cpp
  LIBS sf_anim)
