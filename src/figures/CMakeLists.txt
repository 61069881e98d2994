# `grainpulse figures`: the paper's Figs. 1–11 from fresh runs, drawn with PLplot (pngcairo).
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
add_library(grainpulse_figures STATIC
  plot.cpp
  config.cpp
  catalogue.cpp
  runs.cpp
  common.cpp
  column_picture.cpp
  fig_speed.cpp
  fig_shock.cpp
  fig_spectra.cpp
  fig_voids.cpp
  fig_void_prefactor.cpp
  void_study.cpp
  fig_mass.cpp
  fig_noise.cpp
  fig_3d.cpp
  figures_command.cpp
)
target_include_directories(grainpulse_figures PUBLIC ${PROJECT_SOURCE_DIR}/src)
# Its runs go through the sweep engine (local threads, or MPI ranks under mpirun).
target_link_libraries(grainpulse_figures PUBLIC grainpulse_core grainpulse_sweep PkgConfig::PLPLOT)
find_package(Threads REQUIRED)
target_link_libraries(grainpulse_figures PUBLIC Threads::Threads)
