# Step-kernel benchmarks (Google Benchmark). CI builds them as a check and does
# not run them: timings on shared CI machines mean nothing. See docs/performance.md.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_step bench_step.cpp)
  target_link_libraries(bench_step PRIVATE grainpulse_core benchmark::benchmark)
else()
  message(STATUS "bench: Google Benchmark not found (libbenchmark-dev), bench_step not built")
endif()

# The build check CI runs: bench_step links and registers the 1D and 2D kernel benchmarks
# (--benchmark_list_tests lists them without running, so nothing is timed).
if(TARGET bench_step)
  add_test(NAME bench_step_registers_1d_and_2d_kernels COMMAND bench_step --benchmark_list_tests)
  set_tests_properties(bench_step_registers_1d_and_2d_kernels PROPERTIES
                       PASS_REGULAR_EXPRESSION "BM_Chain/10000[\r\n].*BM_Lattice/8/10000/1")
endif()
