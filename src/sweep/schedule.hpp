// Which runs, in which order: the dearest expected runs first (a long run
// started last would hold the whole sweep up while every other worker idles),
// and, for `--shard k/N`, a fixed share of the sweep per shard.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sweep/sweep_file.hpp"

namespace gp::sweep {

struct Shard {
  int index = 0, count = 1;  // shard index in [0, count)
  std::string source;        // "--shard 2/8" or "SLURM_ARRAY_TASK_ID=2 of SLURM_ARRAY_TASK_COUNT=8"
};

// From `--shard k/N`, else from Slurm's job-array variables when set; nothing for a whole sweep.
// env: the variables (tests pass their own). Throws std::invalid_argument naming the option or variable.
std::optional<Shard> select_shard(const std::string& option, const std::map<std::string, std::string>& env);
std::map<std::string, std::string> slurm_environment();

// The runs of shard k of N: every shard gets about the same expected cost (the dearest run goes to
// the least-loaded shard, and so on). Depends only on the sweep file, so every shard computes the same split.
std::vector<std::size_t> shard_members(const SweepFile& sweep, const Shard& shard);

// The given runs, dearest expected first (ties by index).
std::vector<std::size_t> dearest_first(const SweepFile& sweep, std::vector<std::size_t> runs);

}  // namespace gp::sweep
