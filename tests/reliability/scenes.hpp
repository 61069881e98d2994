// Scenes the reliability tests run through the binary: small enough for
// seconds per run, long enough that a signal sent soon after the start
// arrives mid-run.
#pragma once

#include <string>
#include <vector>

namespace gp::test {

inline std::vector<std::string> with_sets(std::vector<std::string> args, const std::vector<std::string>& sets) {
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  return args;
}

// Both checkpoint periodically: the tests wait for the first checkpoint file,
// which proves the child is stepping, before they send a signal.

// 1D Hertz chain, Verlet: ~86 000 steps, t ≈ 95, checkpoints every 5.
inline const std::vector<std::string> kChain1D = {"column.grains=6000", "run.until_depth=5500", "analysis.fit_to=5000",
                                                  "run.checkpoint_every=5"};

// 2D lattice, Gear3 (so Gear's b is in the checkpoint), with snapshots (copied on
// resume): t ≈ 10, checkpoints every 1.
inline const std::vector<std::string> kLattice2D = {
    "column.dimension=2", "column.width=8",       "column.grains=400",      "run.until_depth=350",
    "analysis.fit_from=20", "analysis.fit_to=300", "integrator.method=gear3", "render.snapshots=true",
    "render.every=0.5", "run.checkpoint_every=1"};

}  // namespace gp::test
