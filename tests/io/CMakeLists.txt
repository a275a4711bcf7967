# engine/io: project files, atomic saving, OBJ export, and the fuzzer's corpus and crash inputs replayed
# in the normal builds (tests/fuzz holds the libFuzzer target itself).
sketchform_test(io_tests
  SOURCES atomic_file_test.cpp project_test.cpp obj_test.cpp gltf_test.cpp fuzz_regression_test.cpp
  LIBS sf_io)

# The glTF export checked by the real clients: the Khronos validator and three.js in Node.js, Blender.
sketchform_test(gltf_clients_tests
  SOURCES gltf_clients_test.cpp
  LIBS sf_io)

# The fused export (issue 15): OBJ read back, the glb through the Khronos validator, Blender's manifold
# check of the fused crab.
sketchform_test(fused_export_tests
  SOURCES fused_test.cpp
  LIBS sf_io)
