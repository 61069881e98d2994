# `grainpulse sweep`: sweep files, scheduling (local threads, MPI ranks, shards), the sweep table.
# Compiled once; grainpulse_sweep adds the MPI transport (when the build has it), and
# grainpulse_sweep_local the one-process one that the lean `grainpulse` front links
# (src/cli/front.cpp: under an MPI launcher it hands the sweep to grainpulse-pictures).
add_library(grainpulse_sweep_objects OBJECT
  toml_lines.cpp
  sweep_file.cpp
  run_cost.cpp
  sweep_table.cpp
  sweep_dir.cpp
  schedule.cpp
  progress_line.cpp
  local_runner.cpp
  launcher_env.cpp
)
target_include_directories(grainpulse_sweep_objects PUBLIC ${PROJECT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)
target_link_libraries(grainpulse_sweep_objects PUBLIC grainpulse_core Threads::Threads)
add_library(grainpulse_sweep STATIC)
target_link_libraries(grainpulse_sweep PUBLIC grainpulse_sweep_objects)
add_library(grainpulse_sweep_local STATIC no_mpi_ranks.cpp)
target_link_libraries(grainpulse_sweep_local PUBLIC grainpulse_sweep_objects)
# The MPI transport only where MPI is (GRAINPULSE_MPI); otherwise one process, --jobs threads.
if(GRAINPULSE_MPI)
  target_sources(grainpulse_sweep PRIVATE mpi_ranks.cpp)
  target_link_libraries(grainpulse_sweep PUBLIC MPI::MPI_CXX)
else()
  target_sources(grainpulse_sweep PRIVATE no_mpi_ranks.cpp)
endif()
