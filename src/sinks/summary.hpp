// summary.json and the short human summary: what the run measured, how
// accurate it was, and what it cost, side by side.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sinks/frame_sink.hpp"

namespace gp {

class Simulation;

// Depths reported in c_table (when the front passed them).
inline const std::vector<double> kSpeedTableDepths = {100, 300, 1000, 3000, 10000};

nlohmann::json make_summary(const Simulation& sim, const std::string& status, double wall_s,
                            const std::vector<FrameSinkReport>& frames = {});
std::string human_summary(const nlohmann::json& summary);

}  // namespace gp
