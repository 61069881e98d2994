# grainpulse_render: turns ColumnSnapshots into pictures (PNG frames, MP4 movies).
#
# It depends only on the snapshot/scene/frame-sink *headers* in src/, never on
# the core library, so it builds and tests on its own.
#
#   draw_list, colour_map, scales, camera, layout ...  pure C++, no GL (unit tested)
#   gl_context + osmesa_context / egl_context          the only platform-specific code
#   gl_backend                                          legacy GL 2 rasteriser of a DrawList
#   png_writer, mp4_encoder                             outputs (libdeflate, libav*)
#   frame_renderer, frame_sinks                         what the run driver uses

pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET GLOBAL libavformat libavcodec libavutil)
# libdeflate-dev: the frames' deflate in one call (png_writer.cpp; bench/png_deflate has the figures).
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET GLOBAL libdeflate)

# Off-screen GL: OSMesa (Mesa < 25.1) and/or EGL surfaceless (any Mesa).
# "auto" builds OSMesa when found, else EGL. Both libraries export the gl*
# entry points, so one binary links one of them.
set(GRAINPULSE_RENDER_GL "auto" CACHE STRING "Off-screen GL platform: auto, osmesa or egl")
set_property(CACHE GRAINPULSE_RENDER_GL PROPERTY STRINGS auto osmesa egl)
set(gl_platform ${GRAINPULSE_RENDER_GL})
if(gl_platform STREQUAL "auto")
  pkg_check_modules(OSMESA IMPORTED_TARGET GLOBAL osmesa)
  if(OSMESA_FOUND)
    set(gl_platform osmesa)
  else()
    set(gl_platform egl)
  endif()
endif()
if(gl_platform STREQUAL "osmesa")
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET GLOBAL osmesa)
  set(gl_sources osmesa_context.cpp)
  set(gl_libs PkgConfig::OSMESA)
  set(gl_defs GP_HAVE_OSMESA=1 GP_HAVE_EGL=0)
elseif(gl_platform STREQUAL "egl")
  pkg_check_modules(EGL REQUIRED IMPORTED_TARGET GLOBAL egl opengl)
  set(gl_sources egl_context.cpp)
  set(gl_libs PkgConfig::EGL)
  set(gl_defs GP_HAVE_OSMESA=0 GP_HAVE_EGL=1)
else()
  message(FATAL_ERROR "GRAINPULSE_RENDER_GL must be auto, osmesa or egl (got ${GRAINPULSE_RENDER_GL})")
endif()
message(STATUS "render: off-screen GL via ${gl_platform}")

add_library(grainpulse_render STATIC
  colour_map.cpp
  scales.cpp
  camera.cpp
  text.cpp
  layout.cpp
  column_view.cpp
  overview.cpp
  annotations.cpp
  profiles.cpp
  draw_list.cpp
  synthetic_snapshot.cpp
  ${gl_sources}
  offscreen_context.cpp
  gl_backend.cpp
  png_writer.cpp
  yuv420.cpp
  mp4_encoder.cpp
  frame_renderer.cpp
  frame_sinks.cpp
  frame_pipeline.cpp
)
target_include_directories(grainpulse_render PUBLIC
  ${PROJECT_SOURCE_DIR}/src
  ${PROJECT_SOURCE_DIR}/render)
# GL_GLEXT_PROTOTYPES: the FBO entry points are linked directly (libOSMesa, and
# libOpenGL for a future EGL context, both export them), no loader needed.
target_compile_definitions(grainpulse_render PRIVATE GL_GLEXT_PROTOTYPES ${gl_defs})
find_package(Threads REQUIRED)
target_link_libraries(grainpulse_render PUBLIC Threads::Threads)
target_link_libraries(grainpulse_render PRIVATE ${gl_libs} PkgConfig::LIBAV PkgConfig::LIBDEFLATE stb)

# Google Benchmark target (bench/CMakeLists.txt belongs to the bench module).
if(GRAINPULSE_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(render_bench ${PROJECT_SOURCE_DIR}/bench/render_bench.cpp)
    target_link_libraries(render_bench PRIVATE grainpulse_render benchmark::benchmark)
  else()
    message(STATUS "render: Google Benchmark not found, render_bench not built")
  endif()
  # A 3D frame's cost against a 2D one, medians and ratios from one run (no Google Benchmark needed).
  add_executable(render_3d_bench ${PROJECT_SOURCE_DIR}/bench/render_3d.cpp)
  target_link_libraries(render_3d_bench PRIVATE grainpulse_render)
  # PNG encoder settings on real frames (stb, libpng, and the frames' own libdeflate writer).
  find_package(PNG)
  if(PNG_FOUND)
    add_executable(png_deflate ${PROJECT_SOURCE_DIR}/bench/png_deflate.cpp)
    target_link_libraries(png_deflate PRIVATE PNG::PNG stb grainpulse_render)
  endif()
endif()

# Example frames of synthetic columns, to inspect the pictures by eye.
add_executable(render_demo tools/render_demo.cpp)
target_link_libraries(render_demo PRIVATE grainpulse_render)
