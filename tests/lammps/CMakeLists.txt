# An independent engine: the same short 1D and 2D columns run by LAMMPS (Debian's lammps, `lmp`,
# pair_style gran/hertz/history without damping or friction) from grainpulse's exact ground state, and
# the pulse's arrival times at three depths compared (lammps_arrivals.py says how). Label `lammps`;
# where lmp or python3-h5py/numpy is missing the tests exit 77 and ctest lists them as Skipped.
# GP_LMP=/path/to/lmp overrides the lmp found on PATH (e.g. GP_LMP=/nonexistent shows the skip).
#
# Tolerance. Both programs integrate the same equations (velocity Verlet, the same dt and number of
# steps) from the same 17-digit ground state, and the front is formed from LAMMPS's row speeds with
# grainpulse's own definition, so they differ only by round-off: LAMMPS keeps absolute positions (a
# ground-state residual of ~1e-10 of the largest contact force at z ~ 2000), grainpulse displacements
# from the ground state. Measured (2026-12-17, LAMMPS 29 Sep 2021): |t_lammps/t_gp - 1| = 1.0e-9,
# 5.7e-10, 6.4e-10 (1D, depths 300/900/1500) and 2.4e-10, 2.3e-10, 1.4e-10 (2D, 100/200/300); the
# worst over every depth of the runs, 6.0e-9 (1D, z = 953) and 5.9e-10 (2D). The band, 1e-7, is 16x
# that worst case, room for other builds' round-off, and still sees a physical difference: LAMMPS's
# contact constant raised by 1e-6 moves the 2D arrival times by 4.7e-7..4.9e-7 (measured), 5x the
# band; the 2D tangential term moves c0 by 1e-4. Issue 15 asked for 1e-3.
set(GP_LAMMPS_TOLERANCE 1e-7)
# Debian's interpreter, which has python3-h5py/numpy (as bench/compare-lammps.sh uses).
find_program(GP_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT GP_SYSTEM_PYTHON3)
  find_program(GP_SYSTEM_PYTHON3 python3)
endif()
foreach(case 1d 2d)
  if(case STREQUAL "1d")
    set(claim "1D chain (2000 grains): arrival times at depths 300, 900, 1500")
  else()
    set(claim "2D column (W = 8, 400 rows): arrival times at depths 100, 200, 300")
  endif()
  set(name "lammps: ${claim} agree with LAMMPS gran/hertz/history within ${GP_LAMMPS_TOLERANCE}")
  if(GP_SYSTEM_PYTHON3)
    add_test(NAME "${name}"
             COMMAND ${GP_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/lammps_arrivals.py
                     --grainpulse $<TARGET_FILE:grainpulse> --case ${case}
                     --out ${CMAKE_CURRENT_BINARY_DIR}/out --tolerance ${GP_LAMMPS_TOLERANCE})
  else()
    add_test(NAME "${name}" COMMAND sh -c "echo 'SKIPPED: no python3 interpreter'; exit 77")
  endif()
  set_tests_properties("${name}" PROPERTIES LABELS lammps SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()
