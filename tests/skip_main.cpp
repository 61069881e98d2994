// gp_skip REASON...: stands in for a test this build cannot run (gp_skipped_test, tests/CMakeLists.txt).
// Prints `SKIPPED: REASON` and exits with GP_SKIP_RETURN_CODE, which ctest reports as "***Skipped".
#include <cstdio>

int main(int argc, char* argv[]) {
  std::printf("SKIPPED:");
  for (int i = 1; i < argc; ++i) std::printf(" %s", argv[i]);
  std::printf("\n");
  return GP_SKIP_RETURN_CODE;
}
