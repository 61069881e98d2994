find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 main shared by every test executable (compiling it is the slow part).
add_library(gp_catch_main STATIC catch_main.cpp)
target_link_libraries(gp_catch_main PUBLIC Catch2::Catch2)

# Each module's tests live in tests/<module>/ with their own CMakeLists.txt.
foreach(sub core numerics render ui impure stepper reliability fuzz lammps sweep)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
