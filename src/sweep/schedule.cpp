#include "sweep/schedule.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

namespace gp::sweep {

namespace {

long long parse_int(const std::string& s, const std::string& what) {
  std::size_t used = 0;
  long long x = 0;
  try {
    x = std::stoll(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size()) throw std::invalid_argument(fmt::format("{}: not an integer ('{}')", what, s));
  return x;
}

// Costs compared coarsely (eighths of a factor 2): the split must not change with the last bits of
// pow() on another node's build, or two shards would disagree about who runs what.
double cost_bucket(double cost) { return std::round(std::log2(std::max(cost, 1.0)) * 8.0); }

}  // namespace

std::map<std::string, std::string> slurm_environment() {
  std::map<std::string, std::string> env;
  for (const char* k : {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_COUNT", "SLURM_ARRAY_TASK_MIN", "SLURM_ARRAY_TASK_STEP"})
    if (const char* v = std::getenv(k)) env[k] = v;
  return env;
}

std::optional<Shard> select_shard(const std::string& option, const std::map<std::string, std::string>& env) {
  Shard s;
  if (!option.empty()) {
    const auto slash = option.find('/');
    if (slash == std::string::npos)
      throw std::invalid_argument(fmt::format("--shard {}: expected k/N (shard k of N, k = 0 … N−1)", option));
    const long long k = parse_int(option.substr(0, slash), "--shard " + option), n = parse_int(option.substr(slash + 1), "--shard " + option);
    if (n < 1 || k < 0 || k >= n)
      throw std::invalid_argument(fmt::format("--shard {}: needs N ≥ 1 and 0 ≤ k < N", option));
    s.index = int(k), s.count = int(n), s.source = "--shard " + option;
    return s;
  }
  const auto id = env.find("SLURM_ARRAY_TASK_ID");
  if (id == env.end()) return std::nullopt;
  const auto count = env.find("SLURM_ARRAY_TASK_COUNT");
  if (count == env.end())
    throw std::invalid_argument("SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not: give --shard k/N");
  const long long task = parse_int(id->second, "SLURM_ARRAY_TASK_ID"), n = parse_int(count->second, "SLURM_ARRAY_TASK_COUNT");
  const long long lo = env.count("SLURM_ARRAY_TASK_MIN") ? parse_int(env.at("SLURM_ARRAY_TASK_MIN"), "SLURM_ARRAY_TASK_MIN") : 0;
  const long long step = env.count("SLURM_ARRAY_TASK_STEP") ? parse_int(env.at("SLURM_ARRAY_TASK_STEP"), "SLURM_ARRAY_TASK_STEP") : 1;
  // --array=0-15:4 gives tasks 0, 4, 8, 12: shard (id − min) / step.
  if (step < 1 || (task - lo) % step != 0 || n < 1 || (task - lo) / step < 0 || (task - lo) / step >= n)
    throw std::invalid_argument(fmt::format("SLURM_ARRAY_TASK_ID={} does not fit an array of {} tasks from {} in steps of {}; "
                                            "use a plain --array=0-{} or give --shard k/N",
                                            task, n, lo, step, n - 1));
  s.index = int((task - lo) / step), s.count = int(n);
  s.source = fmt::format("SLURM_ARRAY_TASK_ID={} of SLURM_ARRAY_TASK_COUNT={}", task, n);
  return s;
}

std::vector<std::size_t> dearest_first(const SweepFile& sweep, std::vector<std::size_t> runs) {
  std::stable_sort(runs.begin(), runs.end(), [&](std::size_t a, std::size_t b) {
    const double ca = cost_bucket(sweep.runs[a].expected_cost), cb = cost_bucket(sweep.runs[b].expected_cost);
    return ca != cb ? ca > cb : a < b;
  });
  return runs;
}

std::vector<std::size_t> shard_members(const SweepFile& sweep, const Shard& shard) {
  std::vector<std::size_t> all(sweep.runs.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  std::vector<double> load(std::size_t(shard.count), 0.0);
  std::vector<std::size_t> mine;
  for (std::size_t i : dearest_first(sweep, all)) {
    // Loads are sums of exact powers of 2^(1/8) buckets, so every shard adds them up the same way.
    const std::size_t least = std::size_t(std::min_element(load.begin(), load.end()) - load.begin());
    load[least] += std::exp2(cost_bucket(sweep.runs[i].expected_cost) / 8.0);
    if (int(least) == shard.index) mine.push_back(i);
  }
  std::sort(mine.begin(), mine.end());
  return mine;
}

}  // namespace gp::sweep
