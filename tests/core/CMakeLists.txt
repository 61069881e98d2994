add_executable(core_tests
  test_ground_state.cpp
  test_lattice_3d.cpp
  test_integrators.cpp
  test_pulse_speed.cpp
  test_c0_reference.cpp
  test_scene.cpp
  test_outputs.cpp
  test_column_kinds.cpp
  test_column_3d.cpp
  test_getting_started.cpp
)
target_link_libraries(core_tests PRIVATE grainpulse_core gp_catch_main)
target_compile_definitions(core_tests PRIVATE GP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GP_BINARY="$<TARGET_FILE:grainpulse>" GP_PROJECT_VERSION="${PROJECT_VERSION}")
catch_discover_tests(core_tests TEST_PREFIX "core: " PROPERTIES TIMEOUT 600)
