# Numerics: integrator order and stability limits, the stability matrix (small sizes), the 2D lattice's
# symmetry, the precision study and error estimates. Each case is small (< 30 s on a loaded 2-core machine).
add_executable(numerics_tests
  test_mode_analysis.cpp
  test_integrator_order.cpp
  test_stability_matrix.cpp
  test_symmetry.cpp
  test_precision_outputs.cpp
)
target_link_libraries(numerics_tests PRIVATE grainpulse_core grainpulse_study gp_catch_main)
target_include_directories(numerics_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
target_compile_definitions(numerics_tests PRIVATE GP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GP_BINARY="$<TARGET_FILE:grainpulse>")
catch_discover_tests(numerics_tests TEST_PREFIX "numerics: " PROPERTIES TIMEOUT 300)
