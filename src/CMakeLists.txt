# Simulation core: scene → builder → stepper → observers → sinks. No GL here.
add_library(grainpulse_core STATIC
  scene/scene.cpp
  scene/utf8.cpp
  scene/text.cpp
  scene/key_table.cpp
  model/column.cpp
  kinds/registry.cpp
  kinds/chain_1d.cpp
  kinds/lattice_2d.cpp
  kinds/lattice_3d.cpp
  kinds/lattice_geometry.cpp
  builder/inclusions.cpp
  analysis/echo.cpp
  analysis/sounding.cpp
  observers/sensors.cpp

  builder/ground_state.cpp
  builder/defects.cpp
  builder/relaxation.cpp
  builder/lattice_3d.cpp
  stepper/stepper.cpp
  stepper/yoshida4.cpp
  stepper/gear_start.cpp
  stepper/dopri5.cpp
  stepper/mode_analysis.cpp
  stepper/stiffness_bound.cpp
  stepper/chain_kernel.cpp
  stepper/chain_blocked.cpp
  stepper/lattice_bonds.cpp
  stepper/lattice_kernel.cpp
  stepper/layer_bonds.cpp
  stepper/layer_kernel.cpp
  stepper/contact_list_kernel.cpp
  observers/pulse_tracker.cpp
  observers/energy.cpp
  observers/speed_profile.cpp
  observers/snapshot.cpp
  observers/grain_recorders.cpp
  run/time_step.cpp
  run/simulation.cpp
  run/checkpoint.cpp
  run/program_version.cpp
  sinks/h5md_writer.cpp
  sinks/h5md_reader.cpp
  sinks/summary.cpp
  sinks/atomic_file.cpp
  analysis/exponential_fit.cpp
  analysis/shock.cpp
  analysis/spectrum.cpp
  analysis/scaling_fits.cpp
  analysis/harmonic_chain.cpp
  sinks/h5_util.cpp
  sinks/checkpoint_io.cpp
  sinks/run_file.cpp
  sinks/stored_run.cpp
  sinks/export_frame.cpp
  sinks/export_extxyz.cpp
  sinks/export_lammps.cpp
  sinks/export_vtk.cpp
  sinks/export_csv.cpp
)
target_include_directories(grainpulse_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The build's version and git commit (run/program_version.hpp), refreshed on every build.
set(GP_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/program_version_info.hpp)
add_custom_target(grainpulse_version_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${GP_VERSION_HEADER} -DVERSION=${PROJECT_VERSION}
          -P ${PROJECT_SOURCE_DIR}/cmake/program_version.cmake
  BYPRODUCTS ${GP_VERSION_HEADER}
  COMMENT "" VERBATIM)
add_dependencies(grainpulse_core grainpulse_version_info)
target_include_directories(grainpulse_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(grainpulse_core SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(grainpulse_core PUBLIC ${HDF5_C_LIBRARIES} fmt::fmt nlohmann_json::nlohmann_json Eigen3::Eigen)
# Power spectra (analysis/spectrum.cpp).
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
target_link_libraries(grainpulse_core PUBLIC PkgConfig::FFTW3)
target_compile_options(grainpulse_core PRIVATE -ffp-contract=off)

add_subdirectory(figures)   # the figure generator (PLplot), linked by the CLI

# Studies (work–precision, error estimates): src/study/.
add_subdirectory(study)

# Sweeps (`grainpulse sweep`): src/sweep/.
add_subdirectory(sweep)

# Step kernels: errno and FP-trap flags are never read, and dropping them lets
# sqrt and the contact select vectorise. Neither changes a computed value.
set_source_files_properties(stepper/chain_kernel.cpp stepper/chain_blocked.cpp stepper/contact_list_kernel.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
# -fno-gcse for the 2D and 3D kernels: their entry points inline every force law and width
# into one large function per SIMD clone, on which GCC's RTL PRE pass alone took
# 5 of the 6.5 minutes the file compiled in; without it (and its after-reload
# pass) the file compiles in 1.5 minutes and the 2D step runs at the same speed
# (bench_step, A/B alternated). No effect on results (no reassociation).
set_source_files_properties(stepper/lattice_kernel.cpp stepper/layer_kernel.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-fno-gcse;-fno-gcse-after-reload")
if(OpenMP_CXX_FOUND)
  target_link_libraries(grainpulse_core PUBLIC OpenMP::OpenMP_CXX)
endif()
