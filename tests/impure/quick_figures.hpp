// The `grainpulse figures --quick` output the figure-level test files share: one run per
// grainpulse build, in GP_FIGURES_QUICK_DIR, stamped with the binary's size and modification
// time and serialised by a lock file, so whichever case comes first runs it and every other
// case reads it.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

namespace gp::test {

struct QuickFigures {
  std::filesystem::path dir;
  int rc = -1;
  nlohmann::json j;
};

const QuickFigures& quick_figures();

}  // namespace gp::test
