# Fuzzing (docs/reliability.md).
#
# Always: replay_scene runs the seed corpus and every regression input through
# the fuzz target's oracle, as an ordinary ctest (under ASan/UBSan in the
# GRAINPULSE_SANITIZE build).
#
# -DGRAINPULSE_FUZZ=ON (with CC=clang CXX=clang++): libFuzzer binaries fuzz_<name>,
# run by .ci/run as  fuzz_<name> -max_total_time=60 tests/fuzz/<name>_corpus
# (scene_corpus for fuzz_scene). Each links only the sources it fuzzes, compiled
# with coverage instrumentation.
#
# Adding a target: write fuzz_<name>.cpp with LLVMFuzzerTestOneInput, a seed
# corpus <name>_corpus/ and an empty <name>_regressions/, and add it below in
# both places. The UI script parser (ui/, on its own branch) is the next one:
# see tests/fuzz/README.md.
set(GP_SCENE_SOURCES ${PROJECT_SOURCE_DIR}/src/scene/scene.cpp ${PROJECT_SOURCE_DIR}/src/scene/utf8.cpp)

add_executable(replay_scene fuzz_scene.cpp replay_main.cpp)
target_link_libraries(replay_scene PRIVATE grainpulse_core)
add_test(NAME "fuzz: scene corpus and regression inputs replay without a crash"
         COMMAND replay_scene ${CMAKE_CURRENT_SOURCE_DIR}/scene_corpus ${CMAKE_CURRENT_SOURCE_DIR}/scene_regressions)

if(GRAINPULSE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GRAINPULSE_FUZZ needs clang (libFuzzer): CC=clang CXX=clang++ cmake -DGRAINPULSE_FUZZ=ON ...")
  endif()
  set(GP_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
  add_executable(fuzz_scene fuzz_scene.cpp ${GP_SCENE_SOURCES})
  target_include_directories(fuzz_scene PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(fuzz_scene PRIVATE fmt::fmt)
  target_compile_options(fuzz_scene PRIVATE ${GP_FUZZ_FLAGS})
  target_link_options(fuzz_scene PRIVATE ${GP_FUZZ_FLAGS})
endif()
