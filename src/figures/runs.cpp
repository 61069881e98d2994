#include "figures/runs.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "analysis/shock.hpp"
#include "run/wall_clock.hpp"
#include "scene/scene.hpp"
#include "sinks/atomic_file.hpp"
#include "sinks/checkpoint_io.hpp"
#include "sweep/run_cost.hpp"
#include "sweep/runner.hpp"

namespace gp::figures {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

Scene spec_scene(const RunSpec& spec) {
  return parse_scene(default_scene_text(), "<figures: " + spec.name + ">", spec.overrides);
}

// JSON has no NaN: depths the probe never reached travel as null.
json numbers_to_json(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(std::isfinite(x) ? json(x) : json(nullptr));
  return a;
}
std::vector<double> numbers_from_json(const json& a) {
  std::vector<double> v;
  for (const auto& x : a) v.push_back(x.is_null() ? std::numeric_limits<double>::quiet_NaN() : x.get<double>());
  return v;
}

// The specs' indices, dearest expected run first (ties in catalogue order), so that no long run
// starts last while every other slot idles.
std::vector<std::size_t> dearest_first(const std::vector<RunSpec>& specs) {
  std::vector<double> cost(specs.size(), 0.0);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    try {
      cost[i] = sweep::expected_grain_steps(spec_scene(specs[i]));
    } catch (const std::exception&) {  // refused: it costs nothing, and run_spec says why
    }
  }
  std::vector<std::size_t> order(specs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  return order;
}

}  // namespace

RunOutcome run_spec(const RunSpec& spec) {
  RunOutcome out;
  out.name = spec.name;
  const auto t0 = WallClock::now();
  try {
    out.sim = std::make_unique<Simulation>(spec_scene(spec));
    Simulation& sim = *out.sim;
    if (spec.probe_force) {
      // Sample the contacts around the front every few steps: the peak force
      // at a contact lasts ~ (pulse width)/c, many steps.
      PeakForceProbe probe(sim.model());
      while (!sim.finished()) {
        sim.advance(4);
        const auto& tr = sim.front_track();
        probe.sample(sim.model(), sim.state(), tr.empty() ? sim.model().rows - 1 : tr.back().row);
      }
      out.static_force = probe.static_force();
      out.peak_force = probe.peak_force();
    } else {
      while (!sim.finished()) sim.advance(1 << 20);
    }
  } catch (const std::exception& e) {
    out.sim.reset();
    out.error = e.what();
  }
  out.wall_s = seconds_since(t0);
  return out;
}

void write_outcome_record(const fs::path& dir, const RunSpec& spec, const RunOutcome& o) {
  const fs::path d = dir / spec.name;
  std::error_code ec;
  fs::create_directories(d, ec);
  if (ec) throw std::runtime_error(fmt::format("{}: cannot create: {}", d.string(), ec.message()));
  if (o.sim) write_checkpoint_file(d / "checkpoint.h5", o.sim->scene(), o.sim->checkpoint(), 0);
  const json j{{"name", o.name},
               {"error", o.error},
               {"wall_s", o.wall_s},
               {"static_force", numbers_to_json(o.static_force)},
               {"peak_force", numbers_to_json(o.peak_force)}};
  write_file_atomically(d / "outcome.json", j.dump() + "\n");
}

RunOutcome read_outcome_record(const fs::path& dir, const RunSpec& spec) {
  const fs::path d = dir / spec.name, file = d / "outcome.json";
  json j;
  {
    std::ifstream in(file);
    if (!in) throw std::runtime_error(fmt::format("{}: no such file (the run left no result)", file.string()));
    std::stringstream ss;
    ss << in.rdbuf();
    try {
      j = json::parse(ss.str());
    } catch (const std::exception& e) {
      throw std::runtime_error(fmt::format("{}: not an outcome: {}", file.string(), e.what()));
    }
  }
  RunOutcome out;
  out.name = spec.name;
  out.error = j.value("error", "");
  out.wall_s = j.value("wall_s", 0.0);
  out.static_force = numbers_from_json(j.value("static_force", json::array()));
  out.peak_force = numbers_from_json(j.value("peak_force", json::array()));
  if (j.value("name", "") != spec.name)
    throw std::runtime_error(fmt::format("{}: holds run '{}', not '{}'", file.string(), j.value("name", ""), spec.name));
  if (!out.error.empty()) return out;
  const CheckpointFile ck = read_checkpoint_file(d / "checkpoint.h5");
  const Scene scene = spec_scene(spec);
  if (ck.scene_toml != scene_to_toml(scene))
    throw std::runtime_error(fmt::format("{}: was written for another scene than run {}", (d / "checkpoint.h5").string(), spec.name));
  // The column is rebuilt here and must be the one that ran: restore() checks the model's hash.
  out.sim = std::make_unique<Simulation>(scene);
  out.sim->restore(ck.checkpoint.checkpoint);
  out.sim->advance(0);  // the run's end condition holds: it ends here as it ended there
  if (out.sim->status() != RunStatus::Completed)
    throw std::runtime_error(fmt::format("{}: the restored run {} has not reached its end", (d / "checkpoint.h5").string(), spec.name));
  return out;
}

RunSet::RunSet(const std::vector<RunSpec>& specs, int jobs, const std::function<void(const std::string&)>& log)
    : RunSet(specs, RunEngine{sweep::Ranks{}, jobs, {}}, log) {}

RunSet::RunSet(const std::vector<RunSpec>& specs, const RunEngine& engine, const std::function<void(const std::string&)>& log) {
  const auto t0 = WallClock::now();
  const bool coordinator = engine.ranks.rank == 0;
  for (std::size_t i = 0; i < specs.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (specs[k].name == specs[i].name) throw std::logic_error("duplicate figure run " + specs[i].name);
  if (coordinator && engine.ranks.size > 1) {
    // Another figures command's leftovers must not pass for this one's runs; the ranks write here only
    // once rank 0 hands them runs, which is after this.
    std::error_code ec;
    fs::remove_all(engine.transfer_dir, ec);
  }

  // Rank 0 keeps the runs it does; the other ranks hand theirs back through transfer_dir.
  std::vector<RunOutcome> results(specs.size());
  sweep::SweepHooks hooks;
  hooks.execute = [&](std::size_t i) {
    RunOutcome o = run_spec(specs[i]);
    sweep::SweepRow row;
    row.id = specs[i].name;
    row.status = o.sim ? "completed" : "failed";
    row.wall_s = o.wall_s;
    if (coordinator) {
      results[i] = std::move(o);  // each index is run once, by one slot
    } else {
      try {
        write_outcome_record(engine.transfer_dir, specs[i], o);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "grainpulse: rank %d: figure run %s cannot be handed back: %s\n", engine.ranks.rank,
                     specs[i].name.c_str(), e.what());
        row.status = "failed";
      }
    }
    return row;
  };
  hooks.not_run = [&](std::size_t i) {
    sweep::SweepRow row;
    row.id = specs[i].name;
    return row;
  };
  std::vector<std::string> worker(specs.size());
  hooks.on_start = [](std::size_t, const std::string&) {};
  hooks.on_finish = [&](std::size_t i, const std::string& w, const sweep::SweepRow& row) {
    worker[i] = w;
    if (!log) return;
    const std::string where = engine.ranks.size > 1 ? "  (" + w + ")" : "";
    if (row.status == "completed") log(fmt::format("  {:<34} {:6.1f} s{}", specs[i].name, row.wall_s, where));
    else if (coordinator && !results[i].error.empty()) log(fmt::format("  {:<34} refused: {}", specs[i].name, results[i].error));
    else log(fmt::format("  {:<34} refused{} (its reason follows)", specs[i].name, where));
  };
  hooks.tick = [] {};
  // figures has no stop handlers: a signal ends the command (and mpirun every rank); figures.json is
  // written only at the end, atomically, so nothing half-made is left.
  hooks.stop_signal = [] { return 0; };
  hooks.request_stop = [](int) {};
  sweep::run_ranks(engine.ranks, coordinator ? dearest_first(specs) : std::vector<std::size_t>{}, engine.jobs, hooks);
  if (!coordinator) return;

  // The other ranks' runs, read back on `jobs` threads: each rebuilds its column (a void column's
  // relaxation is most of that), which would otherwise be serial work on rank 0 alone.
  const auto t_back = WallClock::now();
  std::vector<std::size_t> remote;
  for (std::size_t i = 0; i < specs.size(); ++i)
    if (results[i].name.empty()) remote.push_back(i);
  std::atomic<std::size_t> next{0};
  auto read_back = [&] {
    for (std::size_t k = next++; k < remote.size(); k = next++) {
      const std::size_t i = remote[k];
      try {
        results[i] = read_outcome_record(engine.transfer_dir, specs[i]);
      } catch (const std::exception& e) {
        results[i] = RunOutcome{};
        results[i].name = specs[i].name;
        results[i].error = fmt::format("ran on {} but could not be read back: {}", worker[i], e.what());
      }
    }
  };
  {
    std::vector<std::thread> pool;
    for (int j = 1; j < std::min<int>(engine.jobs, int(remote.size())); ++j) pool.emplace_back(read_back);
    read_back();
    for (auto& t : pool) t.join();
  }
  if (!remote.empty()) handback_s_ = seconds_since(t_back);
  for (std::size_t i : remote)
    if (log && !results[i].sim) log(fmt::format("  {:<34} refused: {}", specs[i].name, results[i].error));
  for (std::size_t i = 0; i < specs.size(); ++i) {
    results[i].worker = worker[i];
    runs_.emplace(specs[i].name, std::move(results[i]));
  }
  if (engine.ranks.size > 1) {
    std::error_code ec;
    fs::remove_all(engine.transfer_dir, ec);
  }
  wall_s_ = seconds_since(t0);
}

const RunOutcome& RunSet::at(const std::string& name) const {
  auto it = runs_.find(name);
  if (it == runs_.end()) throw std::logic_error("no figure run named " + name);
  return it->second;
}

const Simulation& RunSet::sim(const std::string& name) const {
  const auto& r = at(name);
  if (!r.sim) throw std::runtime_error(fmt::format("run {} failed: {}", name, r.error));
  return *r.sim;
}

}  // namespace gp::figures
