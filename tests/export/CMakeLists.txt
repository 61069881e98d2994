add_executable(export_tests test_export.cpp)
target_link_libraries(export_tests PRIVATE grainpulse_core gp_catch_main)
target_compile_definitions(export_tests PRIVATE GP_BINARY="$<TARGET_FILE:grainpulse>")
catch_discover_tests(export_tests TEST_PREFIX "export: " PROPERTIES TIMEOUT 300)

# The exported files opened by real readers from Debian's packages (readers.py says how): ASE for
# extended XYZ and the LAMMPS dump, VTK for the legacy VTK files, h5py and MDAnalysis for run.h5.
# A reader that is not installed, or that refuses run.h5 for a documented limitation of its own,
# makes the test exit 77: ctest lists it as Skipped, never as passed. Debian's interpreter, which has them.
find_program(GP_EXPORT_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
foreach(reader h5md ase-extxyz ase-lammps vtk mdanalysis)
  foreach(case 1d 2d 3d)
    set(name "export: ${reader} reads the ${case} run's files with the scene's grains, box and run.h5's values")
    if(GP_EXPORT_PYTHON3)
      add_test(NAME "${name}"
               COMMAND ${GP_EXPORT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/readers.py --grainpulse $<TARGET_FILE:grainpulse>
                       --reader ${reader} --case ${case} --out ${CMAKE_CURRENT_BINARY_DIR}/readers)
    else()
      add_test(NAME "${name}" COMMAND sh -c "echo 'SKIPPED: no python3 interpreter'; exit 77")
    endif()
    set_tests_properties("${name}" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()
endforeach()
