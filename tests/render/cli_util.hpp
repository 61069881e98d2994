// Helpers shared by the end-to-end tests that run the grainpulse program (GP_BINARY).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>
#include <sys/wait.h>

namespace gp::test {

// Runs `grainpulse ARGS` through the shell; its exit code (-1 if it did not exit).
inline int run(const std::string& args) {
  int status = std::system((std::string(GP_BINARY) + " " + args).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::size_t png_count(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for (auto& e : std::filesystem::directory_iterator(dir)) n += e.path().extension() == ".png";
  return n;
}

}  // namespace gp::test
