# The lean `grainpulse` front and grainpulse-pictures behind it (src/cli/front.cpp): which
# libraries the front loads, and that every command still works through it. ctest -R front.
add_executable(front_tests test_front.cpp ${PROJECT_SOURCE_DIR}/tests/sweep/process.cpp)
target_include_directories(front_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/sweep)
target_link_libraries(front_tests PRIVATE gp_catch_main nlohmann_json::nlohmann_json)
target_compile_definitions(front_tests PRIVATE GP_BINARY="$<TARGET_FILE:grainpulse>"
                           GP_PICTURES_BINARY="$<TARGET_FILE:grainpulse-pictures>")
add_dependencies(front_tests grainpulse)
catch_discover_tests(front_tests TEST_PREFIX "front: " PROPERTIES TIMEOUT 300)
if(TARGET grainpulse_render)
  target_compile_definitions(front_tests PRIVATE GP_HAVE_RENDER=1)
endif()
