# `grainpulse sweep`: sweep files in-process, and the command itself through real child
# processes (local, shards, signals, and mpirun when the build has MPI); `grainpulse figures`
# on the same engine (its runs' hand-over between ranks, and under mpirun). ctest -R sweep.
add_executable(sweep_tests process.cpp test_sweep_file.cpp test_sweep_command.cpp test_figures_ranks.cpp test_run_cost.cpp)
target_link_libraries(sweep_tests PRIVATE grainpulse_sweep grainpulse_figures gp_catch_main)
target_compile_definitions(sweep_tests PRIVATE GP_BINARY="$<TARGET_FILE:grainpulse>")
add_dependencies(sweep_tests grainpulse)
set(SWEEP_TEST_ENV "")
if(GRAINPULSE_SANITIZE)
  set(SWEEP_TEST_ENV "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp")
endif()
catch_discover_tests(sweep_tests TEST_SPEC "~[mpi]" TEST_PREFIX "sweep: " PROPERTIES TIMEOUT 300 ENVIRONMENT "${SWEEP_TEST_ENV}")

# The [mpi] cases run mpirun, which as root (CI) refuses unless both variables say it is meant.
# (Registered one by one: catch_discover_tests would split the two variables apart.)
if(GRAINPULSE_MPI)
  target_compile_definitions(sweep_tests PRIVATE GP_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  foreach(name
      "Under mpirun -n 2 the runs are handed out to both ranks and the rows equal the local sweep's"
      "SIGTERM on one MPI rank stops the whole sweep with valid tables, and the same mpirun line then finishes it"
      "Under mpirun -n 2 figures --quick spreads its runs over both ranks and writes the numbers and PNGs of one process")
    string(REPLACE "," "\\," filter "${name}")  # a bare comma separates Catch test specs
    add_test(NAME "sweep:${name}" COMMAND sweep_tests "${filter}")
    set_tests_properties("sweep:${name}" PROPERTIES TIMEOUT 300 LABELS mpi
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;${SWEEP_TEST_ENV}")
  endforeach()
endif()
