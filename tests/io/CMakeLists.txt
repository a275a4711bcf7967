# engine/io: project files, atomic saving, OBJ export, and the fuzzer's corpus and crash inputs replayed
# in the normal builds (tests/fuzz holds the libFuzzer target itself).
sketchform_test(io_tests
  SOURCES atomic_file_test.cpp project_test.cpp obj_test.cpp gltf_test.cpp fuzz_regression_test.cpp
  LIBS sf_io)
