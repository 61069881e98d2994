find_package(Catch2 2 REQUIRED)
include(Catch)

# No silent passes (docs/reliability.md): a test that cannot run here is reported by ctest as
# "***Skipped" (not run), never as passed. One mechanism everywhere: the test prints
# `SKIPPED: <reason>` and exits with GP_SKIP_RETURN_CODE, which every test carries as its
# SKIP_RETURN_CODE. Catch2 tests call GP_SKIP(reason) (tests/skip.hpp); a test this build cannot
# even register is replaced by gp_skipped_test(NAME REASON).
set(GP_SKIP_RETURN_CODE 77)

# One Catch2 main shared by every test executable (compiling it is the slow part); it exits with
# GP_SKIP_RETURN_CODE when a test skipped and none failed, and never with it when one failed.
add_library(gp_catch_main STATIC catch_main.cpp)
target_link_libraries(gp_catch_main PUBLIC Catch2::Catch2)
target_include_directories(gp_catch_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})  # skip.hpp
target_compile_definitions(gp_catch_main PUBLIC GP_SKIP_RETURN_CODE=${GP_SKIP_RETURN_CODE})

# Every catch_discover_tests call, in any tests/<module>/, gives its tests SKIP_RETURN_CODE, and
# runs them with --warn NoAssertions: a test case (or leaf SECTION) that asserts nothing fails
# instead of passing. (Catch's own function stays reachable as _catch_discover_tests.)
function(gp_insert_after_keyword list_var keyword)
  list(FIND ${list_var} ${keyword} at)
  if(at EQUAL -1)
    list(APPEND ${list_var} ${keyword} ${ARGN})
  else()
    math(EXPR at "${at} + 1")
    list(INSERT ${list_var} ${at} ${ARGN})
  endif()
  set(${list_var} ${${list_var}} PARENT_SCOPE)
endfunction()
function(catch_discover_tests target)
  set(args ${ARGN})
  gp_insert_after_keyword(args PROPERTIES SKIP_RETURN_CODE ${GP_SKIP_RETURN_CODE})
  gp_insert_after_keyword(args EXTRA_ARGS --warn NoAssertions)
  _catch_discover_tests(${target} ${args})
endfunction()

# gp_skipped_test(NAME REASON): a test that this build cannot register (its target or tool is
# missing) appears as NAME, reported Skipped with REASON, instead of not at all.
add_executable(gp_skip skip_main.cpp)
target_compile_definitions(gp_skip PRIVATE GP_SKIP_RETURN_CODE=${GP_SKIP_RETURN_CODE})
function(gp_skipped_test name reason)
  add_test(NAME "${name}" COMMAND gp_skip "${reason}")
  set_tests_properties("${name}" PROPERTIES SKIP_RETURN_CODE ${GP_SKIP_RETURN_CODE} TIMEOUT 10)
endfunction()

# Each module's tests live in tests/<module>/ with their own CMakeLists.txt.
foreach(sub core numerics render ui impure stepper reliability fuzz lammps sweep front export buried)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
