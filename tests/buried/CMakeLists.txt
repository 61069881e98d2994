# Buried objects (issue 16): [[inclusion]] and [[sensor]] keys, the inclusions' ground state, sensors, sounding.
add_executable(buried_tests
  test_inclusion_keys.cpp
  test_inclusion_ground_state.cpp
  test_sensors.cpp
  test_sounding.cpp
)
target_link_libraries(buried_tests PRIVATE grainpulse_core gp_catch_main)
target_include_directories(buried_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(buried_tests PRIVATE GP_BINARY="$<TARGET_FILE:grainpulse>")
catch_discover_tests(buried_tests TEST_PREFIX "buried: " PROPERTIES TIMEOUT 120)
