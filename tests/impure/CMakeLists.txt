# Impure columns (voids, mass defects), shocks, spectra, kinetic-energy profiles, and the figure generator.
add_executable(impure_tests
  test_defects.cpp
  test_void_prefactor.cpp
  test_void_study.cpp
  test_mass_collapse.cpp
  test_shock.cpp
  test_lm_fit.cpp
  test_spectra.cpp
  test_ke_profile.cpp
  test_figures_quick.cpp
  test_fig_pulse_spectra_shocks.cpp
  test_fig_3d.cpp
  quick_figures.cpp
  png_content.cpp
)
target_link_libraries(impure_tests PRIVATE grainpulse_core grainpulse_figures gp_catch_main)
# GP_FIGURES_QUICK_DIR: the `figures --quick` output the figures test cases share (stamped with the binary).
target_compile_definitions(impure_tests PRIVATE GP_BINARY="$<TARGET_FILE:grainpulse>"
                           GP_FIGURES_QUICK_DIR="${CMAKE_CURRENT_BINARY_DIR}/figures_quick")
add_dependencies(impure_tests grainpulse)
catch_discover_tests(impure_tests TEST_PREFIX "impure: " PROPERTIES TIMEOUT 300)
