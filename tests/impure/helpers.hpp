// Small helpers shared by the impure-column tests.
#pragma once

#include <string>
#include <vector>

#include "run/simulation.hpp"
#include "scene/scene.hpp"

namespace gp::test {

inline Scene scene_with(std::vector<std::string> overrides) {
  return parse_scene(default_scene_text(), "<test>", overrides);
}

// A W = 8 2D column of `rows` rows, n = 5/2, a = 1e4, weak kick, to 90 % depth.
inline std::vector<std::string> column_2d(int rows, double fit_from, double fit_to) {
  return {"column.dimension=2", "column.width=8", "column.grains=" + std::to_string(rows),
          "run.until_depth=" + std::to_string(int(0.9 * rows)), "analysis.fit_from=" + std::to_string(fit_from),
          "analysis.fit_to=" + std::to_string(fit_to), "integrator.tolerance=1e-2"};
}

inline void run_to_end(Simulation& sim) {
  while (!sim.finished()) sim.advance(1 << 20);
}

inline std::vector<std::string> plus(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace gp::test
