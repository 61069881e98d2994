// The Catch2 main shared by every test executable: Catch's own, plus the exit
// code of a skip (tests/skip.hpp). A run in which an assertion failed exits
// non-zero but never with 77, so a failure cannot be mistaken for a skip.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "skip.hpp"

int main(int argc, char* argv[]) {
  Catch::Session session;
  if (const int bad_args = session.applyCommandLine(argc, argv); bad_args != 0) return bad_args;
  const auto& c = session.configData();
  const bool listing = c.listTests || c.listTestNamesOnly || c.listTags || c.listReporters;
  const int rc = session.run();
  // Listing returns the number of tests listed (catch_discover_tests relies on it); help returns 0.
  if (listing || c.showHelp || c.libIdentify) return rc;
  if (rc != 0) return rc == gp::test::kSkipExitCode ? rc + 1 : rc;
  const auto& skipped = gp::test::skipped_tests();
  if (skipped.empty()) return 0;
  std::cout << skipped.size() << " test case(s) skipped, not passed:\n";
  for (const auto& s : skipped) std::cout << "  " << s.name << ": " << s.reason << "\n";
  std::cout << std::flush;
  return gp::test::kSkipExitCode;
}
