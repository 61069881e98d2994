# Studies built on the simulation core: work–precision, step-doubling error estimates.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
# `run --error-estimate` needs only the probes and the step-doubling rerun: they are a library
# of their own, without PLplot, so that the lean `grainpulse` front (src/cli) can link them.
add_library(grainpulse_error_estimate STATIC
  peak_probe.cpp
  error_estimate.cpp
)
target_link_libraries(grainpulse_error_estimate PUBLIC grainpulse_core)
add_library(grainpulse_study STATIC
  precision.cpp
  loglog_plot.cpp
)
target_link_libraries(grainpulse_study PUBLIC grainpulse_error_estimate PRIVATE PkgConfig::PLPLOT)
