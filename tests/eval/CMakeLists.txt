sketchform_test(eval_tests
  SOURCES evaluator_test.cpp
  LIBS sf_eval)
