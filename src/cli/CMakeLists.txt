# The command-line program links the core and, when present, the renderer and UI.
add_executable(grainpulse main.cpp run_command.cpp progress.cpp resume.cpp preflight.cpp)
target_link_libraries(grainpulse PRIVATE grainpulse_core)
if(TARGET grainpulse_render)
  target_link_libraries(grainpulse PRIVATE grainpulse_render)
  target_compile_definitions(grainpulse PRIVATE GRAINPULSE_HAVE_RENDER=1)
endif()
set_target_properties(grainpulse PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
