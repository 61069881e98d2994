# `grainpulse sweep`: sweep files, scheduling (local threads, MPI ranks, shards), the sweep table.
add_library(grainpulse_sweep STATIC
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
target_include_directories(grainpulse_sweep PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grainpulse_sweep PUBLIC grainpulse_core)
find_package(Threads REQUIRED)
target_link_libraries(grainpulse_sweep PUBLIC Threads::Threads)
# The MPI transport only where MPI is (GRAINPULSE_MPI); otherwise one process, --jobs threads.
if(GRAINPULSE_MPI)
  target_sources(grainpulse_sweep PRIVATE mpi_ranks.cpp)
  target_link_libraries(grainpulse_sweep PUBLIC MPI::MPI_CXX)
else()
  target_sources(grainpulse_sweep PRIVATE no_mpi_ranks.cpp)
endif()
