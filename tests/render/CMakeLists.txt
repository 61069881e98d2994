# Renderer tests: headless (OSMesa), no simulation core needed.
#
# Golden images live in golden/; regenerate them after an intended change of
# the pictures with   GP_UPDATE_GOLDEN=1 ctest --test-dir build -R golden
# and look at the new PNGs before committing them.
pkg_check_modules(TEST_LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil)

add_executable(render_tests
  test_colour_map.cpp
  test_scales_camera.cpp
  test_draw_list.cpp
  test_gl_render.cpp
  test_golden.cpp
  test_png_mp4.cpp
  test_frame_sinks.cpp
  test_text.cpp
  test_yuv420.cpp
  test_bounded_worker.cpp
  test_colour_range.cpp
  test_draw_3d.cpp
  test_png_writer.cpp
  test_pictures.cpp
)
find_package(ZLIB REQUIRED)  # an independent PNG decoder for test_png_writer.cpp
target_link_libraries(render_tests PRIVATE grainpulse_render gp_catch_main PkgConfig::TEST_LIBAV ZLIB::ZLIB)
target_compile_definitions(render_tests PRIVATE GP_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
catch_discover_tests(render_tests TEST_PREFIX "render: " PROPERTIES TIMEOUT 120)

# End-to-end: the grainpulse program with movies, frames and re-rendering.
add_executable(render_cli_tests test_cli_movie.cpp test_colour_range_key.cpp test_pictures_cli.cpp)
target_link_libraries(render_cli_tests PRIVATE grainpulse_core grainpulse_render gp_catch_main PkgConfig::TEST_LIBAV stb)
target_compile_definitions(render_cli_tests PRIVATE GP_BINARY="$<TARGET_FILE:grainpulse>")
catch_discover_tests(render_cli_tests TEST_PREFIX "render-cli: " PROPERTIES TIMEOUT 300)
