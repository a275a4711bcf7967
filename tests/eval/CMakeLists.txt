sketchform_test(eval_tests
  SOURCES evaluator_test.cpp synthetic_scene_test.cpp subdivision_test.cpp
  LIBS sf_eval)
