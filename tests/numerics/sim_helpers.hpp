// Helpers for the numerics tests: small scenes and direct stepper runs.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "builder/ground_state.hpp"
#include "helpers.hpp"
#include "observers/energy.hpp"
#include "run/simulation.hpp"
#include "stepper/stepper.hpp"

namespace gp::test {

// Runs a Simulation to completion; returns the failure message ("" if it completed).
inline std::string run_to_end(Simulation& sim) {
  try {
    while (!sim.finished()) sim.advance(1 << 20);
  } catch (const NumericalFailure& e) {
    return e.what();
  }
  return "";
}

// The message of the NumericalFailure thrown while building or running the scene ("" if none).
inline std::string failure_of(const std::vector<std::string>& overrides) {
  try {
    Simulation sim(scene_with(overrides));
    return run_to_end(sim);
  } catch (const NumericalFailure& e) {
    return e.what();
  }
}

}  // namespace gp::test
