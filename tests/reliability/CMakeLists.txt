# Reliability: bad input, interruption and resume (real child processes),
# determinism, run.h5 validation. See docs/reliability.md.
add_executable(reliability_tests
  child_process.cpp
  h5_compare.cpp
  test_bad_input.cpp
  test_interrupt_resume.cpp
  test_determinism.cpp
  test_run_file.cpp
)
target_link_libraries(reliability_tests PRIVATE grainpulse_core gp_catch_main)
target_compile_definitions(reliability_tests PRIVATE GP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GP_BINARY="$<TARGET_FILE:grainpulse>")
add_dependencies(reliability_tests grainpulse)
catch_discover_tests(reliability_tests TEST_PREFIX "reliability: " PROPERTIES TIMEOUT 300)
