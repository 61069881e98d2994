# Simulation core: scene → builder → stepper → observers → sinks. No GL here.
add_library(grainpulse_core STATIC
  scene/scene.cpp
  scene/utf8.cpp
  model/column.cpp
  builder/ground_state.cpp
  stepper/stepper.cpp
  observers/pulse_tracker.cpp
  observers/energy.cpp
  observers/speed_profile.cpp
  observers/snapshot.cpp
  run/time_step.cpp
  run/simulation.cpp
  run/checkpoint.cpp
  sinks/h5md_writer.cpp
  sinks/h5md_reader.cpp
  sinks/summary.cpp
  sinks/atomic_file.cpp
  sinks/h5_util.cpp
  sinks/checkpoint_io.cpp
  sinks/run_file.cpp
)
target_include_directories(grainpulse_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(grainpulse_core SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(grainpulse_core PUBLIC ${HDF5_C_LIBRARIES} fmt::fmt nlohmann_json::nlohmann_json Eigen3::Eigen)
target_compile_options(grainpulse_core PRIVATE -ffp-contract=off)

