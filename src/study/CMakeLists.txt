# Studies built on the simulation core: work–precision, step-doubling error estimates.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
add_library(grainpulse_study STATIC
  peak_probe.cpp
  precision.cpp
  error_estimate.cpp
  loglog_plot.cpp
)
target_link_libraries(grainpulse_study PUBLIC grainpulse_core PRIVATE PkgConfig::PLPLOT)
