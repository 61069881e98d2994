# Fuzzing (docs/reliability.md).
#
# Always: replay_<name> runs the seed corpus and every regression input through
# the fuzz target's oracle, as an ordinary ctest (under ASan/UBSan in the
# GRAINPULSE_SANITIZE build). Targets: scene (gp::parse_scene), ui_script
# (gp::ui::parse_script).
#
# -DGRAINPULSE_FUZZ=ON (with CC=clang CXX=clang++): libFuzzer binaries fuzz_<name>,
# run by .ci/run as  fuzz_<name> -max_total_time=60 tests/fuzz/<name>_corpus.
# Each links only the sources it fuzzes, compiled with coverage instrumentation.
#
# Adding a target: write fuzz_<name>.cpp with LLVMFuzzerTestOneInput, a seed
# corpus <name>_corpus/ and a <name>_regressions/ folder, and call gp_fuzz_target.
set(GP_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
if(GRAINPULSE_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GRAINPULSE_FUZZ needs clang (libFuzzer): CC=clang CXX=clang++ cmake -DGRAINPULSE_FUZZ=ON ...")
endif()

# gp_fuzz_target(NAME SOURCES... INCLUDES dir... LIBS lib...): replay_NAME + its ctest, and fuzz_NAME with GRAINPULSE_FUZZ.
function(gp_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;INCLUDES;LIBS;REPLAY_LIBS" ${ARGN})
  add_executable(replay_${name} fuzz_${name}.cpp replay_main.cpp)
  target_include_directories(replay_${name} PRIVATE ${F_INCLUDES})
  target_link_libraries(replay_${name} PRIVATE ${F_REPLAY_LIBS})
  add_test(NAME "fuzz: ${name} corpus and regression inputs replay without a crash"
           COMMAND replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}_corpus ${CMAKE_CURRENT_SOURCE_DIR}/${name}_regressions)
  if(GRAINPULSE_FUZZ)
    # The fuzzed sources are compiled into the target with coverage instrumentation.
    add_executable(fuzz_${name} fuzz_${name}.cpp ${F_SOURCES})
    target_include_directories(fuzz_${name} PRIVATE ${F_INCLUDES})
    target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
    target_compile_options(fuzz_${name} PRIVATE ${GP_FUZZ_FLAGS})
    target_link_options(fuzz_${name} PRIVATE ${GP_FUZZ_FLAGS})
  endif()
endfunction()

# The scene parser validates through the column kinds' closed forms (src/kinds/), fuzzed with it; the
# kinds' builders, which parsing never calls, are stubs that throw (builders_not_linked.cpp): the
# real ones pull in the step kernels, which clang does not compile.
gp_fuzz_target(scene
  SOURCES ${PROJECT_SOURCE_DIR}/src/scene/scene.cpp ${PROJECT_SOURCE_DIR}/src/scene/utf8.cpp ${PROJECT_SOURCE_DIR}/src/scene/text.cpp
          ${PROJECT_SOURCE_DIR}/src/kinds/registry.cpp ${PROJECT_SOURCE_DIR}/src/kinds/chain_1d.cpp
          ${PROJECT_SOURCE_DIR}/src/kinds/lattice_2d.cpp ${PROJECT_SOURCE_DIR}/src/kinds/lattice_3d.cpp
          ${PROJECT_SOURCE_DIR}/src/kinds/lattice_geometry.cpp
          ${PROJECT_SOURCE_DIR}/src/builder/lattice_3d.cpp ${CMAKE_CURRENT_SOURCE_DIR}/builders_not_linked.cpp
  INCLUDES ${PROJECT_SOURCE_DIR}/src
  LIBS fmt::fmt
  REPLAY_LIBS grainpulse_core)

if(EXISTS ${PROJECT_SOURCE_DIR}/ui/script.cpp)
  gp_fuzz_target(ui_script
    SOURCES ${PROJECT_SOURCE_DIR}/ui/script.cpp
    INCLUDES ${PROJECT_SOURCE_DIR}/ui
    LIBS fmt::fmt
    REPLAY_LIBS fmt::fmt)
  target_sources(replay_ui_script PRIVATE ${PROJECT_SOURCE_DIR}/ui/script.cpp)
endif()

