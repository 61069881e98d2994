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

# The README's plotting helper, on Debian's interpreter (its matplotlib and h5py come with
# scripts/install-deps.sh): it draws c(z) from a real run.h5, or the test says why it cannot.
find_program(GP_PLOT_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(GP_PLOT_PYTHON3)
  add_test(NAME "core: scripts/plot_cz.py draws c(z) and c0(z) from a run.h5"
    COMMAND sh -c "${GP_PLOT_PYTHON3} -c 'import matplotlib, h5py' 2>/dev/null || { echo 'SKIPPED: no matplotlib/h5py for ${GP_PLOT_PYTHON3}'; exit ${GP_SKIP_RETURN_CODE}; }; d=$(mktemp -d) && $<TARGET_FILE:grainpulse> run --set column.grains=400 --set analysis.fit_from=20 --set analysis.fit_to=300 --quiet --out $d && ${GP_PLOT_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/plot_cz.py $d/cz.png $d/run.h5 test && test $(stat -c %s $d/cz.png) -gt 10000 && rm -rf $d")
  set_tests_properties("core: scripts/plot_cz.py draws c(z) and c0(z) from a run.h5" PROPERTIES SKIP_RETURN_CODE ${GP_SKIP_RETURN_CODE} TIMEOUT 120)
else()
  gp_skipped_test("core: scripts/plot_cz.py draws c(z) and c0(z) from a run.h5" "no /usr/bin/python3")
endif()
