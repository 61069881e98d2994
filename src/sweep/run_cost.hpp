// What a run is expected to cost, before it runs: the sweep hands the dearest
// runs out first (so no long run starts last and holds the sweep up) and
// weighs the ETA by it.
//
// The estimate is in grain-steps: the steps to take the front to
// run.until_depth at the analytic sound speed c0(z), times the grains the
// active region holds as the front goes down (the region grows with the
// disturbance), times force evaluations per step. It uses only the scene
// (no column is built), so it costs microseconds per run; it ignores shocks
// (faster than c0) and defects' slowing, which only matters for ordering runs
// of very different kinds.
#pragma once

#include "scene/scene.hpp"

namespace gp::sweep {

double expected_grain_steps(const Scene& scene);

// The stepping part alone, for the front's way from depth z_from to z_to, in units of
// grain-time (grains integrated × simulation time; divide by dt for grain-steps): what the run
// has done and has ahead of it, so a progress bar's ETA follows the cost, not the depth.
double front_travel_cost(const Scene& scene, double z_from, double z_to);

}  // namespace gp::sweep
