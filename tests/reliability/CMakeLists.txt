# Reliability: bad input, interruption and resume (real child processes),
# determinism, run.h5 validation. See docs/reliability.md.
add_executable(reliability_tests
  child_process.cpp
  h5_compare.cpp
  test_bad_input.cpp
  test_interrupt_resume.cpp
  test_determinism.cpp
  test_run_file.cpp
  test_pinned_hashes.cpp
)
target_link_libraries(reliability_tests PRIVATE grainpulse_core gp_catch_main)
target_compile_definitions(reliability_tests PRIVATE GP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GP_BINARY="$<TARGET_FILE:grainpulse>")
add_dependencies(reliability_tests grainpulse)
# Under the sanitizers, system libraries' own leaks are suppressed (tests/lsan.supp).
set(REL_TEST_PROPERTIES TIMEOUT 300)
if(GRAINPULSE_SANITIZE)
  list(APPEND REL_TEST_PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp")
endif()
catch_discover_tests(reliability_tests TEST_PREFIX "reliability: " PROPERTIES ${REL_TEST_PROPERTIES})

# With the renderer: movies across interruption and resume.
if(TARGET grainpulse_render)
  pkg_check_modules(REL_LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil)
  add_executable(reliability_movie_tests child_process.cpp h5_compare.cpp test_movie_interrupt.cpp test_render_ui_refusals.cpp
                 test_output_failures.cpp)
  target_link_libraries(reliability_movie_tests PRIVATE grainpulse_core gp_catch_main PkgConfig::REL_LIBAV)
  # Whether the grainpulse program was built with `ui` (src/cli links grainpulse_ui when it exists):
  # the UI-script refusal test skips only when it was not, and fails when `ui` is broken.
  if(TARGET grainpulse_ui)
    set(rel_have_ui 1)
  else()
    set(rel_have_ui 0)
  endif()
  target_compile_definitions(reliability_movie_tests PRIVATE GP_BINARY="$<TARGET_FILE:grainpulse>" GP_HAVE_UI=${rel_have_ui})
  add_dependencies(reliability_movie_tests grainpulse)
  catch_discover_tests(reliability_movie_tests TEST_PREFIX "reliability: " PROPERTIES ${REL_TEST_PROPERTIES})
else()
  gp_skipped_test("reliability:movies across interruption and resume, render and ui refusals"
                  "this build has no renderer (grainpulse_render)")
endif()
