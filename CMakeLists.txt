cmake_minimum_required(VERSION 3.25)
project(grainpulse VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(GRAINPULSE_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
option(GRAINPULSE_NATIVE "Tune for this CPU (-march=native)" OFF)
option(GRAINPULSE_BENCH "Build Google Benchmark targets" ON)
option(GRAINPULSE_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(GRAINPULSE_WINDOW "Build grainpulse-window (GLFW + libGL), where they exist" ON)

set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(GRAINPULSE_NATIVE)
  add_compile_options(-march=native)
endif()
if(GRAINPULSE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenMP)
# Sweeps across MPI ranks (`mpirun -n P grainpulse sweep ...`): on when Debian's OpenMPI is installed.
# Not by default in sanitizer builds: LeakSanitizer reports Open MPI's own allocations left at
# MPI_Finalize, and those builds test everything else (sweeps run locally there).
find_package(MPI COMPONENTS CXX QUIET)
set(GRAINPULSE_MPI_DEFAULT ${MPI_CXX_FOUND})
if(GRAINPULSE_SANITIZE)
  set(GRAINPULSE_MPI_DEFAULT OFF)
endif()
option(GRAINPULSE_MPI "Build the MPI transport of grainpulse sweep (needs MPI, e.g. libopenmpi-dev)" ${GRAINPULSE_MPI_DEFAULT})
if(GRAINPULSE_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "GRAINPULSE_MPI=ON but no MPI was found (Debian: apt-get install libopenmpi-dev openmpi-bin)")
endif()
message(STATUS "grainpulse sweep over MPI ranks (GRAINPULSE_MPI): ${GRAINPULSE_MPI}")

enable_testing()

add_subdirectory(src)        # simulation core library
add_subdirectory(render)     # headless renderer (reads snapshots)
add_subdirectory(ui)         # ImGui explorer panel
add_subdirectory(src/cli)    # the grainpulse program, links whatever of the above exists
add_subdirectory(tests)
if(GRAINPULSE_BENCH)
  add_subdirectory(bench)
endif()
