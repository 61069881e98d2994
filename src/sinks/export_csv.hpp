// A run's observables as CSV, one file per observable, each opening with a header line that names
// its columns and their units as run.h5's `unit` attributes give them ("time [tau],depth [row],...").
//
//   c_of_z.csv        depth, c, c0, arrival          the local pulse speed against depth
//   pulse_front.csv   time, step, depth, row, speed, leading_edge   the front as sampled
//   energy.csv        time, step, kinetic, contact, gravitational, total, sideways_kinetic
//   arrival_time.csv  depth, arrival                 when the front first reached each depth
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sinks/h5md_reader.hpp"

namespace gp {

// (file name, its text) for each observable the run holds.
std::vector<std::pair<std::string, std::string>> observables_csv(const RunFile& run);

}  // namespace gp
