# ui: the Dear ImGui explorer panel (docs/ui.md).
#
#   grainpulse_ui_panel  panel + script parser + input driver. Calls gl* and
#                        the renderer's GL rasteriser but links no GL library:
#                        the executable decides which GL resolves them.
#   grainpulse_ui        + the off-screen scripted app (`grainpulse ui`), on
#                        the renderer's off-screen context (OSMesa or EGL).
#   grainpulse-window    a separate executable: GLFW window + libGL. libGL and
#                        libOSMesa both define gl*, so never both in one binary.
if(NOT TARGET grainpulse_render)
  message(STATUS "ui: no renderer target, the explorer panel is not built")
  return()
endif()

pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
if(NOT IMGUI_FOUND)
  message(STATUS "ui: Dear ImGui (libimgui-dev) not found, the explorer panel is not built")
  return()
endif()

add_library(grainpulse_ui_panel STATIC panel.cpp script.cpp input_driver.cpp)
target_include_directories(grainpulse_ui_panel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
get_target_property(_render_includes grainpulse_render INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(grainpulse_ui_panel PUBLIC ${_render_includes})
target_link_libraries(grainpulse_ui_panel PUBLIC grainpulse_core PkgConfig::IMGUI fmt::fmt)

add_library(grainpulse_ui STATIC offscreen_app.cpp)
target_link_libraries(grainpulse_ui PUBLIC grainpulse_ui_panel grainpulse_render PkgConfig::IMGUI nlohmann_json::nlohmann_json)

# The renderer's sources without its off-screen contexts (OSMesa or EGL), for
# the windowed program: its GL calls then resolve to libGL, and the window is
# the context.
get_target_property(_render_sources grainpulse_render SOURCES)
get_target_property(_render_dir grainpulse_render SOURCE_DIR)
set(_window_render_sources "")
foreach(src IN LISTS _render_sources)
  if(src MATCHES "osmesa_context|egl_context|offscreen_context")
    continue()
  endif()
  if(NOT IS_ABSOLUTE "${src}")
    set(src "${_render_dir}/${src}")
  endif()
  list(APPEND _window_render_sources "${src}")
endforeach()

find_package(OpenGL COMPONENTS OpenGL GLX)
find_package(Threads REQUIRED)  # the renderer links it (imported targets are per directory)
pkg_check_modules(GLFW IMPORTED_TARGET glfw3)
if(GRAINPULSE_WINDOW AND OpenGL_OpenGL_FOUND AND OpenGL_GLX_FOUND AND GLFW_FOUND)
  add_library(grainpulse_render_window STATIC ${_window_render_sources})
  target_include_directories(grainpulse_render_window PUBLIC ${_render_includes})
  target_compile_definitions(grainpulse_render_window PRIVATE GL_GLEXT_PROTOTYPES)
  get_target_property(_render_links grainpulse_render LINK_LIBRARIES)
  foreach(lib IN LISTS _render_links)
    if(NOT lib MATCHES "OSMESA|osmesa|EGL|egl")
      target_link_libraries(grainpulse_render_window PRIVATE ${lib})
    endif()
  endforeach()

  add_executable(grainpulse-window window_main.cpp)
  target_link_libraries(grainpulse-window PRIVATE grainpulse_ui_panel grainpulse_render_window PkgConfig::IMGUI
                        PkgConfig::GLFW OpenGL::GL OpenGL::GLX)
  set_target_properties(grainpulse-window PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
else()
  message(STATUS "ui: grainpulse-window is not built (GRAINPULSE_WINDOW=OFF, or libGL/GLX or GLFW not found)")
endif()
