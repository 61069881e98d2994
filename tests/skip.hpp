// Skipping a test visibly (docs/reliability.md, "No silent passes").
//
// A test that cannot run here (not root, no UI in this build, a golden image
// just rewritten, ...) says so and is reported as skipped, never as passed:
//
//   if (::geteuid() != 0) GP_SKIP("not root: cannot mount a small tmpfs");
//
// GP_SKIP prints `SKIPPED: <reason>` and leaves the TEST_CASE (it is a
// `return`, so use it in the test case's body, not in a helper function). The
// shared main (tests/catch_main.cpp) then exits with kSkipExitCode (77) unless
// an assertion failed, and every discovered test has SKIP_RETURN_CODE 77
// (tests/CMakeLists.txt), so ctest shows "***Skipped" and counts the test as
// not run. Run by hand, an executable whose selected tests skipped ends with a
// list of them and exit code 77.
#pragma once

#include <catch2/catch.hpp>

#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace gp::test {

constexpr int kSkipExitCode = GP_SKIP_RETURN_CODE;  // 77, set in tests/CMakeLists.txt (ctest's SKIP_RETURN_CODE)

struct SkippedTest {
  std::string name, reason;
};

inline std::vector<SkippedTest>& skipped_tests() {
  static std::vector<SkippedTest> skipped;
  return skipped;
}

inline void note_skip(const std::string& reason) {
  const std::string name = Catch::getResultCapture().getCurrentTestName();
  std::cout << "SKIPPED: " << reason << std::endl;
  skipped_tests().push_back({name, reason});
}

}  // namespace gp::test

// GP_SKIP(reason << streamed << values): report the running test as skipped and return from it.
// The SUCCEED keeps --warn NoAssertions (tests/CMakeLists.txt) from counting the skip as a failure.
#define GP_SKIP(reason)                             \
  do {                                              \
    std::ostringstream gp_skip_reason_;             \
    gp_skip_reason_ << reason;                      \
    ::gp::test::note_skip(gp_skip_reason_.str());   \
    SUCCEED("skipped: " << gp_skip_reason_.str());  \
    return;                                         \
  } while (false)
