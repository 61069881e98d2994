// Whether a command that the lean front (front.cpp) parsed may draw, so that
// grainpulse-pictures has to run it. Decided before anything is written or
// printed, from the same inputs the command reads. Input that cannot be read
// or parsed answers "no": the front then runs the command itself, which
// refuses it with the very message grainpulse-pictures would print.
#pragma once

#include "cli/run_command.hpp"
#include "cli/sweep_command.hpp"

namespace gp {

// --movie, --frames, or a scene (for --resume: the stored one) with render.movie or render.frames.
bool run_needs_pictures(const RunOptions& opt);

// Under an MPI launcher (the front has no MPI), or when any run of the sweep file draws.
bool sweep_needs_pictures(const SweepOptions& opt);

}  // namespace gp
