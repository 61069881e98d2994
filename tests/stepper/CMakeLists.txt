add_executable(stepper_tests
  test_kernels.cpp
  test_threads.cpp
  test_chain_blocked.cpp
  test_sampled_passes.cpp
  test_layer_kernel.cpp
)
target_link_libraries(stepper_tests PRIVATE grainpulse_core gp_catch_main)
catch_discover_tests(stepper_tests TEST_PREFIX "stepper: " PROPERTIES TIMEOUT 300)
