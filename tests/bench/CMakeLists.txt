# Google Benchmark executables: run by hand (see README, "Speed"), never as timed tests. A smoke test
# runs each once with a tiny time budget so a benchmark that crashes or fails to build is caught.
find_package(benchmark REQUIRED)
add_executable(generate_bench generate_bench.cpp)
target_link_libraries(generate_bench PRIVATE sf_generate benchmark::benchmark)
target_include_directories(generate_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
sketchform_warnings(generate_bench)
add_test(NAME generate_bench_runs
         COMMAND generate_bench --benchmark_min_time=0.001 --benchmark_filter=/64)

add_executable(eval_bench eval_bench.cpp)
target_link_libraries(eval_bench PRIVATE sf_eval benchmark::benchmark)
target_include_directories(eval_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
sketchform_warnings(eval_bench)
add_test(NAME eval_bench_runs
         COMMAND eval_bench --benchmark_min_time=0.001 --benchmark_filter=components:21/)
# A filter that matches nothing still exits 0: make it a failure, so a renamed benchmark is noticed.
set_tests_properties(generate_bench_runs eval_bench_runs PROPERTIES FAIL_REGULAR_EXPRESSION "Failed to match")

add_executable(pick_bench pick_bench.cpp)
target_link_libraries(pick_bench PRIVATE sf_pick benchmark::benchmark)
# Embree (Debian's libembree-dev, in the install script) only to compare our picking BVH with it in the
# same run; without it the comparison rows are left out.
find_package(embree 3 QUIET)
if(embree_FOUND)
  target_link_libraries(pick_bench PRIVATE embree)
  target_compile_definitions(pick_bench PRIVATE SKETCHFORM_HAVE_EMBREE=1)
endif()
target_include_directories(pick_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
sketchform_warnings(pick_bench)
add_test(NAME pick_bench_runs
         COMMAND pick_bench --benchmark_min_time=0.001 --benchmark_filter=Static|Build|Unchanged)
set_tests_properties(pick_bench_runs PROPERTIES FAIL_REGULAR_EXPRESSION "Failed to match")

add_executable(export_bench export_bench.cpp)
target_link_libraries(export_bench PRIVATE sf_io benchmark::benchmark)
target_include_directories(export_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(export_bench PRIVATE SKETCHFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sketchform_warnings(export_bench)
add_test(NAME export_bench_runs
         COMMAND export_bench --benchmark_min_time=0.001 --benchmark_filter=Example/example:2)
set_tests_properties(export_bench_runs PROPERTIES FAIL_REGULAR_EXPRESSION "Failed to match")

add_executable(surface_bench surface_bench.cpp)
target_link_libraries(surface_bench PRIVATE sf_surface sf_generate benchmark::benchmark)
target_include_directories(surface_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
sketchform_warnings(surface_bench)
add_test(NAME surface_bench_runs
         COMMAND surface_bench --benchmark_min_time=0.001 --benchmark_filter=level:1)
set_tests_properties(surface_bench_runs PROPERTIES FAIL_REGULAR_EXPRESSION "Failed to match")

# Fuse (issue 15): the crab, biped and snail at the default voxel size (target: at most 5 s each).
add_executable(fuse_bench fuse_bench.cpp)
target_link_libraries(fuse_bench PRIVATE sf_io benchmark::benchmark)
target_compile_definitions(fuse_bench PRIVATE SKETCHFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sketchform_warnings(fuse_bench)
add_test(NAME fuse_bench_runs
         COMMAND fuse_bench --benchmark_min_time=0.001 --benchmark_filter=snail)
set_tests_properties(fuse_bench_runs PROPERTIES FAIL_REGULAR_EXPRESSION "Failed to match")

add_executable(reference_bench reference_bench.cpp)
target_link_libraries(reference_bench PRIVATE sf_editor_core benchmark::benchmark)
sketchform_warnings(reference_bench)
add_test(NAME reference_bench_runs COMMAND reference_bench --benchmark_min_time=0.001 --benchmark_filter=Layer/1)
set_tests_properties(reference_bench_runs PROPERTIES FAIL_REGULAR_EXPRESSION "Failed to match")
