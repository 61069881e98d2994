#include "figures/runs.hpp"

#include <atomic>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "analysis/shock.hpp"
#include "run/wall_clock.hpp"
#include "scene/scene.hpp"

namespace gp::figures {

RunOutcome run_spec(const RunSpec& spec) {
  RunOutcome out;
  out.name = spec.name;
  const auto t0 = WallClock::now();
  try {
    Scene scene = parse_scene(default_scene_text(), "<figures: " + spec.name + ">", spec.overrides);
    out.sim = std::make_unique<Simulation>(scene);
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

RunSet::RunSet(const std::vector<RunSpec>& specs, int jobs, const std::function<void(const std::string&)>& log) {
  const auto t0 = WallClock::now();
  std::vector<RunOutcome> results(specs.size());
  std::atomic<std::size_t> next{0};
  std::mutex log_mutex;
  auto worker = [&] {
    for (std::size_t i = next++; i < specs.size(); i = next++) {
      results[i] = run_spec(specs[i]);
      std::lock_guard<std::mutex> lock(log_mutex);
      if (log)
        log(results[i].sim ? fmt::format("  {:<34} {:6.1f} s", specs[i].name, results[i].wall_s)
                           : fmt::format("  {:<34} refused: {}", specs[i].name, results[i].error));
    }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < std::max(1, jobs); ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (runs_.count(specs[i].name)) throw std::logic_error("duplicate figure run " + specs[i].name);
    runs_.emplace(specs[i].name, std::move(results[i]));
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
