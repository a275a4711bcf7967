# libFuzzer targets, built only with SKETCHFORM_FUZZ=ON and clang (the "fuzz" preset, which also
# compiles the engine libraries with coverage instrumentation and ASan/UBSan so the fuzzer can see into
# them). Seeds are in corpus/; inputs that once crashed are in regressions/ and are replayed by
# tests/io/fuzz_regression_test.cpp in the normal builds.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SKETCHFORM_FUZZ needs clang (libFuzzer): configure with the \"fuzz\" preset")
endif()

add_executable(project_fuzz project_fuzz.cpp)
target_link_libraries(project_fuzz PRIVATE sf_io)
target_compile_options(project_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(project_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
sketchform_warnings(project_fuzz)

# A short run as a test of the fuzz build: `ctest --preset fuzz` (or ctest in build/fuzz).
add_test(NAME project_fuzz_short_run
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-fuzz.sh $<TARGET_FILE:project_fuzz> 180)
