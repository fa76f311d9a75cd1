find_package(benchmark REQUIRED)

function(granary_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE granary_studies benchmark::benchmark)
  granary_target_options(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/benchmarks)
  # A smoke run keeps the benchmarks building and running; it asserts nothing about time.
  add_test(NAME ${name}_smoke COMMAND ${name} --benchmark_min_time=0.01)
endfunction()

granary_benchmark(sim_bench sim_bench.cpp)
granary_benchmark(registration_bench registration_bench.cpp)
granary_benchmark(sweep_bench sweep_bench.cpp)
granary_benchmark(scene_bench scene_bench.cpp)

# The issue's network (10,000 tie points) takes minutes: the smoke run takes the 1,000-point one.
add_executable(photo_bench photo_bench.cpp)
target_link_libraries(photo_bench PRIVATE granary_photo benchmark::benchmark)
granary_target_options(photo_bench)
set_target_properties(photo_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/benchmarks)
add_test(NAME photo_bench_smoke COMMAND photo_bench --benchmark_filter=tie_points:1000/)

# scripts/bench-compare (interleaved rounds, minimum times, Simulate / Bare ratios) on one
# round of one sensor: it keeps reading what sim_bench prints. Timing is still not asserted.
add_test(NAME bench_compare_smoke
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/bench-compare --rounds 1 --filter "BM_(Simulate|BareEmbree)/avia"
                 $<TARGET_FILE:sim_bench>)
set_tests_properties(bench_compare_smoke PROPERTIES PASS_REGULAR_EXPRESSION "ratio avia +[0-9]+\\.[0-9]+")
add_test(NAME bench_compare_rejects_bad_rounds
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/bench-compare --rounds none $<TARGET_FILE:sim_bench>)
set_tests_properties(bench_compare_rejects_bad_rounds PROPERTIES
                     PASS_REGULAR_EXPRESSION "--rounds: expected a positive integer, got 'none'")
