#include "cli/run_command.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "cli/progress.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"
#include "sinks/atomic_file.hpp"
#include "sinks/frame_sink.hpp"
#include "sinks/h5md_writer.hpp"
#include "sinks/summary.hpp"

#ifdef GRAINPULSE_HAVE_RENDER
#include "frame_sinks.hpp"
#endif

namespace gp {

namespace {
std::atomic<int> g_stop_signal{0};
extern "C" void on_stop_signal(int sig) { g_stop_signal.store(sig); }
}  // namespace

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}
bool stop_requested() { return g_stop_signal.load() != 0; }
int stop_signal() { return g_stop_signal.load(); }

int run_command(const RunOptions& opt) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();

  std::vector<std::string> overrides = opt.overrides;
  // Command-line paths are relative to the working directory; scene paths to --out.
  namespace fs = std::filesystem;
  if (!opt.movie.empty()) overrides.push_back("render.movie=\"" + fs::absolute(opt.movie).string() + "\"");
  if (!opt.frames.empty()) overrides.push_back("render.frames=\"" + fs::absolute(opt.frames).string() + "\"");
  Scene scene = load_scene(opt.scene_path, overrides);  // throws SceneError before any work
  const fs::path out(opt.out_dir);
  ensure_writable_dir(out);

  Simulation sim(scene);
  H5mdWriter h5(out / "run.h5");
  h5.write_static(sim);

  std::vector<std::unique_ptr<FrameSink>> sinks;
#ifdef GRAINPULSE_HAVE_RENDER
  sinks = render::make_frame_sinks(scene.render, {.base_dir = out});
#else
  if (!scene.render.movie.empty() || !scene.render.frames.empty())
    throw std::runtime_error("this build has no renderer (render.movie / render.frames need it)");
#endif
  const bool want_frames = !sinks.empty() || scene.render.snapshots;
  const double frame_dt = scene.render.every > 0 ? scene.render.every : sim.expected_duration() / 300.0;
  const std::int64_t frame_steps = std::max<std::int64_t>(1, std::llround(frame_dt / sim.time_step().dt));

  auto emit_frame = [&] {
    if (!want_frames) return;
    h5.append_snapshot(sim);
    if (!sinks.empty()) {
      ColumnSnapshot snap = sim.snapshot();
      for (auto& s : sinks) s->on_frame(snap);
    }
  };

  ProgressBar bar(!opt.quiet && stdout_is_terminal());
  std::string status = "completed";
  emit_frame();
  try {
    while (!sim.finished()) {
      if (stop_requested()) {
        sim.mark_interrupted();
        break;
      }
      const std::int64_t until_frame = frame_steps - sim.state().step % frame_steps;
      sim.advance(std::min<std::int64_t>(until_frame, 2000));
      if (sim.state().step % frame_steps == 0) emit_frame();
      bar.update(sim.front_depth() / scene.run.until_depth,
                 fmt::format("depth {:.0f}/{:.0f}  t = {:.2f}", sim.front_depth(), scene.run.until_depth, sim.state().time));
    }
  } catch (const NumericalFailure& e) {
    status = "failed";
  }
  bar.done();
  if (sim.status() == RunStatus::Interrupted) status = "interrupted";
  std::vector<FrameSinkReport> reports;
  for (auto& s : sinks) {
    s->finish();
    reports.push_back(s->report());
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  nlohmann::json summary = make_summary(sim, status, wall, reports);
  h5.close(sim, status, summary.dump());
  write_file_atomically(out / "summary.json", summary.dump(2) + "\n");
  if (!opt.quiet) std::fputs(human_summary(summary).c_str(), stdout);
  if (status == "failed") {
    std::fprintf(stderr, "grainpulse: run failed: %s\n", sim.failure_reason().c_str());
    return 3;
  }
  if (status == "interrupted") return stop_signal() == SIGTERM ? 143 : 130;
  return 0;
}

}  // namespace gp
