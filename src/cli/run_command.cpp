#include "cli/run_command.hpp"
#include "kinds/column_kind.hpp"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <unistd.h>

#include <fmt/format.h>

#include "cli/preflight.hpp"
#include "cli/progress.hpp"
#include "cli/resume.hpp"
#include "run/checkpoint.hpp"
#include "run/wall_clock.hpp"
#include "sinks/checkpoint_io.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"
#include "scene/text.hpp"
#include "sinks/atomic_file.hpp"
#include "sinks/frame_sink.hpp"
#include "sinks/h5md_writer.hpp"
#include "sinks/summary.hpp"
#include "study/error_estimate.hpp"
#include "sweep/run_cost.hpp"

#ifdef GRAINPULSE_HAVE_RENDER
#include "frame_pipeline.hpp"
#include "frame_sinks.hpp"
#endif

namespace gp {

namespace fs = std::filesystem;

namespace {
std::atomic<int> g_stop_signal{0};
std::atomic<int> g_requested_stop{0};  // request_stop(): a stop asked for without a signal here

// First signal: ask the loop to stop at the next step boundary and save.
// Second signal: the user insists — leave at once (run.h5 is not written, so
// nothing half-written appears; the hidden temporary keeps the last checkpoint).
extern "C" void on_stop_signal(int sig) {
  if (g_stop_signal.exchange(sig) != 0) {
    static const char msg[] = "\ngrainpulse: second signal, leaving without saving\n";
    ssize_t ignored = ::write(STDERR_FILENO, msg, sizeof msg - 1);
    (void)ignored;
    ::_exit(128 + sig);
  }
}

void install(int sig) {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(sig, &sa, nullptr);
}
}  // namespace

void install_stop_handlers() {
  install(SIGINT);
  install(SIGTERM);
  // A closed ssh session sends SIGHUP: save like SIGTERM, unless the user ran
  // us under nohup (SIGHUP ignored), which must stay ignored.
  struct sigaction old {};
  if (sigaction(SIGHUP, nullptr, &old) == 0 && old.sa_handler != SIG_IGN) install(SIGHUP);
  // Past a file-size limit (ulimit -f) a write fails with EFBIG, which we report
  // by name, instead of the default SIGXFSZ killing us without a word.
  std::signal(SIGXFSZ, SIG_IGN);
}
bool stop_requested() { return g_stop_signal.load() != 0 || g_requested_stop.load() != 0; }
int stop_signal() {
  const int sig = g_stop_signal.load();
  return sig != 0 ? sig : g_requested_stop.load();
}
void request_stop(int sig) {
  int none = 0;
  g_requested_stop.compare_exchange_strong(none, sig);
}

namespace {

// The scene the frame sinks see: a resumed run's movie and PNG frames go to new
// names, so the interrupted run's (finished, playable) movie is kept.
[[maybe_unused]] Scene scene_for_frame_sinks(Scene s, std::int64_t resumed_from_step) {
  if (resumed_from_step < 0) return s;
  const std::string tag = fmt::format("resumed-{}", resumed_from_step);
  if (!s.render.movie.empty()) {
    fs::path m(s.render.movie);
    s.render.movie = (m.parent_path() / (m.stem().string() + "." + tag + m.extension().string())).string();
  }
  if (!s.render.frames.empty()) s.render.frames = (fs::path(s.render.frames) / tag).string();
  return s;
}

// Steps per advance() call: as many as take ~0.2 s, so a stop request is honoured
// promptly whatever the column size, and a 1e6-grain chain's passes still span
// their 32 steps (stepper: step_many). Chunking never changes results.
class ChunkSizer {
 public:
  std::int64_t next() const { return steps_; }
  void took(std::int64_t steps, double seconds) {
    if (steps < steps_ || seconds <= 0) return;
    const double want = double(steps) * 0.2 / seconds;
    steps_ = std::clamp<std::int64_t>(std::int64_t(want), 1, 2000);
  }

 private:
  std::int64_t steps_ = 16;
};

// What a run starts from: a scene (fresh run) or a checkpoint (--resume).
struct RunStart {
  Scene scene;
  fs::path out;
  std::optional<ResumePoint> resume;
  std::int64_t resumed_from() const { return resume ? resume->checkpoint.checkpoint.state.step : -1; }
};

// Everything that can be refused is refused here, before any work.
RunStart prepare(const RunOptions& opt) {
  RunStart r;
  if (!opt.resume_dir.empty()) {
    if (!opt.scene_path.empty() || !opt.overrides.empty() || !opt.movie.empty() || !opt.frames.empty())
      throw std::runtime_error("--resume continues the stored scene unchanged: drop the scene file, --set, --movie and --frames");
    r.out = opt.resume_dir;
    r.resume = find_resume_point(r.out);
    r.scene = r.resume->scene;
  } else {
    // --movie and --frames are render.movie and render.frames: relative to --out like every output
    // path (sinks/output_path.hpp), resolved by the frame sinks.
    std::vector<std::string> overrides = opt.overrides;
    if (!opt.movie.empty()) overrides.push_back("render.movie=" + toml_string(opt.movie));
    if (!opt.frames.empty()) overrides.push_back("render.frames=" + toml_string(opt.frames));
    r.scene = load_scene(opt.scene_path, overrides);  // throws SceneError
    r.out = opt.out_dir;
  }
  ensure_writable_dir(r.out);
  if (!opt.quiet)
    for (const auto& w : r.scene.warnings) std::fprintf(stderr, "grainpulse: warning: %s\n", w.c_str());
  if (opt.error_estimate && r.resume)
    throw std::runtime_error("--error-estimate needs the whole run in one go: it cannot be combined with --resume");
  const fs::path stale = checkpoint_file_for(r.out / "run.h5");
  std::error_code ec;
  if (!r.resume && fs::exists(stale, ec)) {
    // A fresh run replaces whatever ran here before, its checkpoint included.
    std::fprintf(stderr, "grainpulse: note: replacing %s, left by an earlier run that did not finish "
                         "(`grainpulse run --resume %s` would have continued it)\n", stale.c_str(), r.out.c_str());
    fs::remove(stale, ec);
  }
  return r;
}

// When frames are drawn (and snapshots stored): render.frame_count, if set, wins over render.every.
struct FramePlan {
  double interval = 0;       // simulation time between frames
  std::int64_t count = 0;    // render.frame_count (0: as many as the interval gives)
  std::int64_t before_last = INT64_MAX;  // frames the step loop draws; the final state is the count-th
};

FramePlan plan_frames(const Scene& scene, const Simulation& sim, bool quiet) {
  const RenderDef& r = scene.render;
  const double duration = sim.expected_duration();
  FramePlan p;
  if (r.frame_count > 0) {
    // Evenly over the expected duration; the loop draws count − 1 of them and the end of the run the last.
    p.count = r.frame_count;
    p.before_last = p.count - 1;
    p.interval = p.count > 1 ? duration / double(p.count - 1) : std::numeric_limits<double>::infinity();
    return p;
  }
  // A whole number of steps apart, at least one (the step loop's frames).
  const double dt = sim.time_step().dt, asked = r.every > 0 ? r.every : duration / 300.0;
  p.interval = double(std::max<std::int64_t>(1, std::llround(asked / dt))) * dt;
  const double expected = duration / p.interval + 1;
  // Snapshots stored at the frame interval count too ([store] without an every of its own).
  const bool drawn = !r.movie.empty() || !r.frames.empty() || (scene.store.snapshots && scene.store.every == 0);
  if (drawn && expected > double(kManyFrames) && !quiet)
    std::fprintf(stderr, "grainpulse: warning: %s: render.every: %.0f frames expected (over %ld: long to draw, large to "
                         "store); honoured as given\n",
                 scene.source_name.c_str(), expected, kManyFrames);
  return p;
}

#ifdef GRAINPULSE_HAVE_RENDER
// Snapshots waiting for the drawing thread. Frames are evenly spaced in time
// but stepping is cheap while the pulse is shallow (the active region is
// small) and dear when it is deep, so a deep queue lets the stepper run ahead
// early and the drawing catch up later. Bounded by memory: ~128 MB of
// snapshots (≈ 200 bytes a grain with its contacts), 3 … 64 of them.
std::size_t frame_queue_capacity(const Scene& s) {
  const double grains = double(s.column.grains) * column_kind(s.column.dimension).grains_per_layer(s.column);
  return std::size_t(std::clamp(128e6 / (200.0 * std::max(1.0, grains)), 3.0, 64.0));
}

// What the frame pipeline writes, for a message about its failure.
std::string picture_outputs(const Scene& s) {
  std::string what;
  if (!s.render.movie.empty()) what = "the movie " + s.render.movie;
  if (!s.render.frames.empty()) what += (what.empty() ? "" : " and ") + std::string("the PNG frames in ") + s.render.frames;
  return what;
}

// Frames are drawn and encoded on worker threads, overlapping the stepping.
std::unique_ptr<render::FramePipeline> frame_pipeline(const RunStart& r) {
  if (r.scene.render.movie.empty() && r.scene.render.frames.empty()) return nullptr;
  const RenderDef render = scene_for_frame_sinks(r.scene, r.resumed_from()).render;
  return std::make_unique<render::FramePipeline>(
      [render, out = r.out, run = render::run_scales_from_impact(r.scene, column_kind(r.scene.column.dimension).grains_per_layer(r.scene.column))] {
        render::SinkOptions o;
        o.base_dir = out;  // scene paths are relative to --out
        o.run = run;       // render.colour_range = "run"
        return render::make_frame_sinks(render, o);
      },
      frame_queue_capacity(r.scene));
}
#else
std::nullptr_t frame_pipeline(const RunStart& r) {
  if (!r.scene.render.movie.empty() || !r.scene.render.frames.empty())
    throw std::runtime_error("this build has no renderer (render.movie / render.frames need it)");
  return nullptr;
}
#endif

}  // namespace

int run_command(const RunOptions& opt) {
  const auto t0 = WallClock::now();

  RunStart start = prepare(opt);
  const Scene& scene = start.scene;
  const fs::path& out = start.out;
  Simulation sim(scene);
  if (start.resume) sim.restore(start.resume->checkpoint.checkpoint);
  // The stepping time the checkpoint carries (the run's rates count it); this process's own is apart.
  const double step_s_before_resume = start.resume ? sim.stats().wall_step_s : 0.0;
  // --error-estimate: arrival probes on every step of this run, compared after it with a dt/2 rerun.
  const std::vector<double> probe_depths = opt.error_estimate ? error_estimate_depths(scene) : std::vector<double>{};
  std::unique_ptr<ArrivalProbes> probes;
  if (opt.error_estimate) {
    probes = std::make_unique<ArrivalProbes>(sim.model(), probe_depths, 1, sim.time_step().dt);
    sim.set_step_observer([&](const ColumnState& st) { probes->observe(st); });
  }

  const double dt = sim.time_step().dt;
  const FramePlan frames = plan_frames(scene, sim, opt.quiet);
  const double frame_dt = frames.interval;
  const std::int64_t frame_steps = std::max<std::int64_t>(1, std::llround(std::min(frame_dt / dt, 9e18)));
  const std::int64_t checkpoint_steps =
      scene.run.checkpoint_every > 0 ? std::max<std::int64_t>(1, std::llround(scene.run.checkpoint_every / dt)) : 0;
  // Snapshots for run.h5 at their own interval ([store]): store.every, else the frame interval.
  const double snapshot_dt = scene.store.every > 0 ? scene.store.every : frame_dt;
  const std::int64_t snapshot_steps = scene.store.snapshots ? std::max<std::int64_t>(1, std::llround(snapshot_dt / dt)) : 0;
  const std::int64_t expected_frames = scene.store.snapshots ? std::int64_t(sim.expected_duration() / snapshot_dt) + 2 : 0;
  require_free_space(out, min_run_file_bytes(sim, expected_frames));

  // Each output fails alone (issue 20): a full disk under run.h5, or a movie that cannot be
  // encoded, stops that output only; the run goes on, the others complete, and summary.json —
  // written before run.h5 is closed, and standing alone — names what failed and why.
  std::optional<H5mdWriter> h5;
  h5.emplace(out / "run.h5");
  [[maybe_unused]] auto pictures = frame_pipeline(start);  // sinks are created (and may refuse) before the first step
  const fs::path checkpoint_file = checkpoint_file_for(out / "run.h5");
  nlohmann::json output_errors = nlohmann::json::array();
  auto failed = [&](const std::string& output, const std::exception& e) {
    output_errors.push_back({{"output", output}, {"error", e.what()}});
    std::fprintf(stderr, "grainpulse: %s failed: %s\n", output.c_str(), e.what());
  };
  auto to_h5 = [&](auto&& write) {
    if (!h5) return;
    try {
      write(*h5);
    } catch (const std::exception& e) {
      failed("run.h5", e);
      h5.reset();  // discards the temporary file: no half-written run.h5
    }
  };
  bool checkpoints_ok = checkpoint_steps > 0, checkpoint_written = false;
  std::string status = "completed";
  nlohmann::json summary;
  to_h5([&](H5mdWriter& w) { w.write_static(sim); });
  if (start.resume && start.resume->frames) {
    // The frames the interrupted run stored are part of this run's results.
    for (std::int64_t i = 0; i < start.resume->checkpoint.snapshot_frames; ++i) {
      double time = 0;
      std::int64_t step = 0;
      std::vector<double> position, velocity;
      start.resume->frames->read_snapshot(std::size_t(i), time, step, position, velocity);
      to_h5([&](H5mdWriter& w) { w.append_snapshot_frame(step, time, position, velocity); });
    }
    start.resume->frames.reset();
  }
  if (start.resume && start.resume->frames_lost > 0)
    std::fprintf(stderr, "grainpulse: warning: the %lld snapshot frames before step %lld died with the earlier run's file; "
                         "run.h5 will start its snapshots there\n",
                 (long long)start.resume->frames_lost, (long long)start.resumed_from());

  auto store_snapshot = [&] {
    if (scene.store.snapshots) to_h5([&](H5mdWriter& w) { w.append_snapshot(sim); });
  };
  std::int64_t frames_emitted = 0, last_frame_step = -1;
  auto emit_frame = [&] {
    ++frames_emitted;
    last_frame_step = sim.state().step;
#ifdef GRAINPULSE_HAVE_RENDER
    if (pictures) try {
        pictures->submit(sim.snapshot(frames_need_forces(scene.render)));
      } catch (const std::exception& e) {
        failed(picture_outputs(scene), e);
        pictures.reset();
      }
#endif
  };
  auto steps_to_next = [&](std::int64_t every) { return every > 0 ? every - sim.state().step % every : INT64_MAX; };

  // The bar and its ETA follow the cost model (sweep/run_cost.hpp): grain-time done and ahead as the
  // front goes down and the active region grows with it.
  const bool show_bar = !opt.quiet && stdout_is_terminal();
  const double total_cost = show_bar ? sweep::front_travel_cost(scene, 0.0, scene.run.until_depth) : 0.0;
  auto cost_fraction = [&] { return total_cost > 0 ? sweep::front_travel_cost(scene, 0.0, sim.front_depth()) / total_cost : 0.0; };
  ProgressBar bar(show_bar, show_bar ? cost_fraction() : 0.0);
  if (!start.resume) {  // a resumed run's earlier frames were copied above
    emit_frame();
    store_snapshot();
  }
  ChunkSizer chunk;
  try {
    while (!sim.finished()) {
      if (stop_requested()) {
        sim.mark_interrupted();
        break;
      }
      const std::int64_t n = std::min(
          {steps_to_next(frame_steps), steps_to_next(snapshot_steps), steps_to_next(checkpoint_steps), chunk.next()});
      const auto c0 = WallClock::now();
      const std::int64_t taken = sim.advance(n);
      chunk.took(taken, seconds_since(c0));
      if (taken == 0) continue;  // the run ended exactly at a boundary already handled
      if (sim.state().step % frame_steps == 0 && frames_emitted < frames.before_last) emit_frame();
      if (snapshot_steps > 0 && sim.state().step % snapshot_steps == 0) store_snapshot();
      if (checkpoints_ok && sim.state().step % checkpoint_steps == 0 && !sim.finished()) {
        // Snapshot frames so far reach the disk before the checkpoint that counts them. A
        // checkpoint that cannot be written leaves the one before it (written atomically) in place.
        to_h5([&](H5mdWriter& w) { w.flush(); });
        try {
          write_checkpoint_file(checkpoint_file, scene, sim.checkpoint(), h5 ? h5->snapshot_frames() : 0);
          checkpoint_written = true;
        } catch (const std::exception& e) {
          failed("the periodic checkpoint " + checkpoint_file.string(), e);
          checkpoints_ok = false;
        }
      }
      if (show_bar)
        bar.update(cost_fraction(),
                   fmt::format("depth {:.0f}/{:.0f}  t = {:.2f}", sim.front_depth(), scene.run.until_depth, sim.state().time));
    }
  } catch (const NumericalFailure&) {
    status = "failed";
  }
  bar.done();
  // render.frame_count: the final state is the last frame, however long the run took.
  if (frames.count > 0 && frames_emitted < frames.count && last_frame_step != sim.state().step && status != "failed")
    emit_frame();
  if (frames.count > 0 && frames_emitted < frames.count && !opt.quiet && sim.status() != RunStatus::Interrupted && status == "completed")
    std::fprintf(stderr, "grainpulse: warning: render.frame_count: %lld frames of %lld (the run ended %.3g of its expected "
                         "time early)\n",
                 (long long)frames_emitted, (long long)frames.count, 1 - sim.state().time / sim.expected_duration());
  if (sim.status() == RunStatus::Interrupted) status = "interrupted";
  std::vector<FrameSinkReport> reports;
#ifdef GRAINPULSE_HAVE_RENDER
  if (pictures) try {
      pictures->finish();  // the movie is completed and playable, interrupted or not
      reports = pictures->reports();
      for (const auto& r : reports)
        if (!r.error.empty()) failed(r.kind == "mp4" ? "the movie " + r.path : "the PNG frames in " + r.path, std::runtime_error(r.error));
    } catch (const std::exception& e) {
      failed(picture_outputs(scene), e);
      pictures.reset();
    }
#endif
  const double wall = seconds_since(t0);
  summary = make_summary(sim, status, wall, reports);
#ifdef GRAINPULSE_HAVE_RENDER
  if (pictures)  // what the pictures cost the run beyond their own threads
    summary["frames_delay"] = {{"stepper_waited_s", pictures->submit_wait_s()}, {"finishing_s", pictures->finish_wait_s()}};
#endif
  if (opt.error_estimate && status == "completed") {
    try {
      summary["error_estimate"] = step_doubling_estimate(sim, probe_depths, probes->peak_times(), stop_requested);
      if (summary["error_estimate"].is_null()) status = "interrupted", summary["status"] = status;
    } catch (const NumericalFailure& e) {
      summary["error_estimate"] = {{"failed", e.what()}};
    }
  }
  summary["state_hash"] = fmt::format("{:016x}", state_hash(sim.state()));
  if (start.resume) {
    summary["resumed_from_step"] = start.resumed_from();
    summary["wall_step_s_before_resume"] = step_s_before_resume;
    if (start.resume->frames_lost > 0) summary["snapshot_frames_lost"] = start.resume->frames_lost;
  }
  if (status == "interrupted") {
    summary["interrupted_by"] = strsignal(stop_signal());
    summary["resume_with"] = fmt::format("grainpulse run --resume {}", out.string());
  }
  // summary.json first: it holds the run's numbers whatever happens to run.h5 next.
  auto write_summary = [&] {
    summary["output_errors"] = output_errors;
    write_file_atomically(out / "summary.json", summary.dump(2) + "\n");
  };
  write_summary();
  if (h5) {
    try {
      h5->close(sim, status, summary.dump());
    } catch (const std::exception& e) {
      failed("run.h5", e);
      h5.reset();
      write_summary();
    }
  }
  const bool run_h5_written = h5.has_value();
  if (run_h5_written) {
    std::error_code ec;
    fs::remove(checkpoint_file, ec);  // run.h5 is in place: it supersedes any periodic checkpoint
  }
  if (start.resume) finish_resume(*start.resume);
  if (!opt.quiet) std::fputs(human_summary(summary).c_str(), stdout);
  if (!output_errors.empty()) {
    std::string which;
    for (const auto& e : output_errors) which += (which.empty() ? "" : ", ") + e["output"].get<std::string>();
    std::string resume;
    if (!run_h5_written && checkpoint_written && fs::exists(checkpoint_file))
      resume = fmt::format("\n  the last checkpoint is kept in {}; once the cause is fixed: grainpulse run --resume {}",
                           checkpoint_file.string(), out.string());
    std::fprintf(stderr, "grainpulse: %s failed (see output_errors in %s); the other outputs are complete%s\n", which.c_str(),
                 (out / "summary.json").c_str(), resume.c_str());
  }
  if (status == "failed") {
    std::fprintf(stderr, "grainpulse: run failed: %s\n", sim.failure_reason().c_str());
    return 3;
  }
  if (status == "interrupted") {
    std::fprintf(stderr, "grainpulse: interrupted at step %lld (t = %.6g); run.h5 holds a checkpoint: grainpulse run --resume %s\n",
                 (long long)sim.state().step, sim.state().time, out.c_str());
    return 128 + stop_signal();
  }
  return output_errors.empty() ? 0 : 1;
}

}  // namespace gp
