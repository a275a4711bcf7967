# Tests mirror engine/src: tests/<module>/<file>_test.cpp. GoogleTest through CTest; benchmarks
# (tests/bench) are Google Benchmark executables, built but never run as timed tests.
if(SKETCHFORM_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

find_package(GTest REQUIRED)
include(GoogleTest)

# sketchform_test(<name> SOURCES ... LIBS ...): one test executable, its tests discovered by CTest.
function(sketchform_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE SKETCHFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  sketchform_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
                       PROPERTIES ENVIRONMENT "SKETCHFORM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(generate)
add_subdirectory(surface)
add_subdirectory(scene)
add_subdirectory(anim)
add_subdirectory(eval)
add_subdirectory(render)
add_subdirectory(pick)
add_subdirectory(io)
add_subdirectory(cli)
add_subdirectory(slurm)
add_subdirectory(gallery)
add_subdirectory(editor)
add_subdirectory(editor_window)
add_subdirectory(bench)
