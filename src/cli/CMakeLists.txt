# Two programs from the same sources, one command name (docs/performance.md, "Start-up"):
#   grainpulse           the lean front: run, sweep, keys and scene without pictures; links the core
#                        (HDF5, FFTW, OpenMP, fmt) only, so it starts in a few milliseconds
#   grainpulse-pictures  everything (renderer, figures, precision plots, UI, MPI sweeps); the front
#                        execs it, with the same argv, for any command that may draw (front.cpp)
# Users and tests type `grainpulse`; building the grainpulse target builds both.
add_library(grainpulse_cli_objects OBJECT progress.cpp resume.cpp preflight.cpp sweep_command.cpp commands.cpp export_command.cpp)
target_link_libraries(grainpulse_cli_objects PUBLIC grainpulse_core)

add_executable(grainpulse-pictures main.cpp run_command.cpp render_command.cpp precision_command.cpp figure_pictures.cpp sound_command.cpp)
target_link_libraries(grainpulse-pictures PRIVATE grainpulse_cli_objects grainpulse_core grainpulse_figures grainpulse_study grainpulse_sweep)
if(TARGET grainpulse_render)
  target_link_libraries(grainpulse-pictures PRIVATE grainpulse_render)
  target_compile_definitions(grainpulse-pictures PRIVATE GRAINPULSE_HAVE_RENDER=1)
endif()
if(TARGET grainpulse_ui)
  target_link_libraries(grainpulse-pictures PRIVATE grainpulse_ui)
  target_compile_definitions(grainpulse-pictures PRIVATE GRAINPULSE_HAVE_UI=1)
endif()

add_executable(grainpulse front.cpp pictures_needed.cpp run_command.cpp)
target_link_libraries(grainpulse PRIVATE grainpulse_cli_objects grainpulse_core grainpulse_error_estimate grainpulse_sweep_local)
add_dependencies(grainpulse grainpulse-pictures)  # the front is of no use without the program it hands over to

set_target_properties(grainpulse grainpulse-pictures PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
