# Step-kernel benchmarks (Google Benchmark). CI builds them as a check and does
# not run them: timings on shared CI machines mean nothing. See docs/performance.md.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_step bench_step.cpp)
  target_link_libraries(bench_step PRIVATE grainpulse_core benchmark::benchmark)
else()
  message(STATUS "bench: Google Benchmark not found (libbenchmark-dev), bench_step not built")
endif()
