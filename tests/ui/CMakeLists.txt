# UI tests: the script parser (no GL), scripted panel runs (off-screen), the
# screenshots they leave, failures reported with FILE:LINE, and a windowed
# smoke test under xvfb-run when it exists.
if(NOT TARGET grainpulse_ui)
  # Not silently nothing: one test stands for the suite and is reported Skipped, with the reason.
  gp_skipped_test("ui:the UI suite (scripted panel runs, failing scripts, screenshots, window smoke test)"
                  "this build has no UI target (grainpulse_ui needs the renderer and Dear ImGui, libimgui-dev; see cmake's 'ui:' message)")
  return()
endif()

add_executable(ui_tests test_script.cpp)
target_link_libraries(ui_tests PRIVATE grainpulse_ui_panel gp_catch_main)
catch_discover_tests(ui_tests TEST_PREFIX "ui: " PROPERTIES TIMEOUT 60)

set(UI_OUT ${CMAKE_CURRENT_BINARY_DIR}/ui_out)
set(UI_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# Every run starts from an empty ui_out/, so the screenshot checks never look at an earlier run's
# pictures (a script that stopped writing one would otherwise pass on the stale file).
add_test(NAME ui_out_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${UI_OUT})
set_tests_properties(ui_out_clean PROPERTIES FIXTURES_SETUP ui_out_clean TIMEOUT 30)

# Scripts that must pass; they leave screenshots for ui_screenshot_tests.
foreach(name voids_run mass_defects_run invalid_values controls 3d_pristine_run 3d_voids_run 3d_mass_defects_run)
  add_test(NAME ui_script_${name}
           COMMAND grainpulse ui --script ${UI_DIR}/${name}.gpscript --out ${UI_OUT})
  set_tests_properties(ui_script_${name} PROPERTIES TIMEOUT 300 FIXTURES_SETUP ui_screenshots FIXTURES_REQUIRED ui_out_clean)
endforeach()

# Scripts that must fail, with their line number.
function(ui_failing_script name expect)
  add_test(NAME ui_script_fails_${name}
           COMMAND ${CMAKE_COMMAND} -DGRAINPULSE=$<TARGET_FILE:grainpulse> -DSCRIPT=${UI_DIR}/${name}.gpscript
                   -DOUT=${UI_OUT} "-DEXPECT=${expect}" -P ${UI_DIR}/expect_failure.cmake)
  set_tests_properties(ui_script_fails_${name} PROPERTIES TIMEOUT 120 FIXTURES_REQUIRED ui_out_clean)
endfunction()
ui_failing_script(unknown_label "unknown_label.gpscript:3: unknown widget \"Launch\"")
ui_failing_script(failed_expect "failed_expect.gpscript:2: expect failed: \"front depth\" is 0, expected > 200")
ui_failing_script(malformed "malformed.gpscript:2: 'fast' is not a number")
ui_failing_script(rejected_input "rejected_input.gpscript:3: \"W\" holds 12 after typing 12.5")

add_executable(ui_screenshot_tests test_screenshots.cpp)
target_link_libraries(ui_screenshot_tests PRIVATE grainpulse_render gp_catch_main nlohmann_json::nlohmann_json)
target_include_directories(ui_screenshot_tests PRIVATE ${PROJECT_SOURCE_DIR}/render)
add_test(NAME ui_screenshots COMMAND ui_screenshot_tests --warn NoAssertions)
set_tests_properties(ui_screenshots PROPERTIES ENVIRONMENT "GP_UI_OUT=${UI_OUT}" FIXTURES_REQUIRED ui_screenshots TIMEOUT 60
                                               SKIP_RETURN_CODE ${GP_SKIP_RETURN_CODE})

find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN AND TARGET grainpulse-window)
  add_test(NAME ui_window_smoke
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:grainpulse-window> --frames 40 --msaa 1 --run
                   --screenshot ${UI_OUT}/window.png)
  set_tests_properties(ui_window_smoke PROPERTIES TIMEOUT 120 FIXTURES_REQUIRED ui_out_clean)
elseif(NOT TARGET grainpulse-window)
  gp_skipped_test(ui_window_smoke "this build has no grainpulse-window (GRAINPULSE_WINDOW=OFF, or no GLFW / libGL)")
else()
  gp_skipped_test(ui_window_smoke "xvfb-run not found (Debian: xvfb)")
endif()
