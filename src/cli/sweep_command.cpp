#include "cli/sweep_command.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/progress.hpp"
#include "cli/run_command.hpp"
#include "scene/scene.hpp"
#include "sinks/atomic_file.hpp"
#include "sweep/progress_line.hpp"
#include "sweep/ranks.hpp"
#include "sweep/schedule.hpp"
#include "sweep/sweep_dir.hpp"
#include "sweep/sweep_file.hpp"
#include "sweep/sweep_table.hpp"

namespace gp {

namespace fs = std::filesystem;
using namespace gp::sweep;

CLI::App* add_sweep_command(CLI::App& app, SweepOptions& o) {
  auto* c = app.add_subcommand(
      "sweep",
      "run a scene over the values of its [sweep] table (lists, {log = [lo, hi], count = k}, {range = [a, b]}): "
      "DIR/runs/<id>/ per run, DIR/sweep.csv + DIR/sweep.h5 one row per run; resumable; under mpirun across ranks");
  c->add_option("file", o.file, "sweep file: a scene plus a [sweep] table");
  c->add_option("--out", o.out_dir, "sweep folder (rerunning the same command continues it)")->capture_default_str();
  c->add_option("--jobs", o.jobs, "runs at a time in this process (per rank under mpirun)")
      ->capture_default_str()
      ->check(CLI::Range(1, 4096));
  c->add_option("--shard", o.shard,
                "run shard k of N (k = 0 … N−1) only; default from SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT when set");
  c->add_option("--merge", o.merge_dir, "join the rows every shard left in DIR into DIR/sweep.csv and DIR/sweep.h5");
  c->add_flag("--quiet", o.quiet, "print only problems");
  c->add_flag("--list", o.list, "check the sweep file and print its runs (id, values, expected cost, shard); run nothing");
  return c;
}

namespace {

using Clock = std::chrono::steady_clock;

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// One run, through `grainpulse run`'s own code path: the scene part with the run's values as --set
// overrides, outputs in DIR/runs/<id>. Runs on any thread of any rank.
SweepRow execute_run(const SweepFile& sw, const SweepDir& dir, const SweepPoint& p) {
  const fs::path rd = dir.run_dir(p);
  std::string refused;
  try {
    start_run_dir(dir, p);
    RunOptions ro;
    ro.scene_path = dir.base_scene().string();
    ro.overrides = p.overrides;
    ro.out_dir = rd.string();
    ro.quiet = true;
    run_command(ro);  // 0 completed, 3 failed, 128 + signal interrupted: summary.json says which
  } catch (const std::exception& e) {
    refused = e.what();  // refused before it ran (a column that cannot be built, an output problem)
  }
  if (!sw.keep_h5) {
    std::error_code ec;
    fs::remove(rd / "run.h5", ec);
  }
  if (refused.empty()) {
    try {
      return row_from_summary(p, nlohmann::json::parse(read_text(rd / "summary.json")));
    } catch (const std::exception& e) {
      refused = fmt::format("{}: unreadable: {}", (rd / "summary.json").string(), e.what());
    }
  }
  std::fprintf(stderr, "grainpulse: sweep run %s (%s) refused: %s\n", p.id.c_str(), point_label(sw, p).c_str(), refused.c_str());
  try {
    write_file_atomically(rd / "error.txt", refused + "\n");
  } catch (const std::exception&) {
  }
  SweepRow row = pending_row(p);
  row.status = "failed";
  return row;
}

std::string axes_text(const SweepFile& sw) {
  std::string out;
  for (const auto& ax : sw.axes)
    out += fmt::format("{}{} × {}", out.empty() ? "" : (sw.mode == SweepMode::Zip ? " with " : ", "), ax.key, ax.values.size());
  return out;
}

void print_warnings(const SweepFile& sw, const std::vector<std::size_t>& members) {
  std::size_t shown = 0, more = 0;
  for (std::size_t i : members) {
    const auto& p = sw.runs[i];
    if (p.warnings.empty()) continue;
    if (shown++ < 3) {
      for (const auto& w : p.warnings)
        std::fprintf(stderr, "grainpulse: warning: sweep run %s (%s): %s\n", p.id.c_str(), point_label(sw, p).c_str(), w.c_str());
    } else {
      ++more;
    }
  }
  if (more > 0) std::fprintf(stderr, "grainpulse: warning: %zu more runs have warnings (their summary.json lists them)\n", more);
}

// --list: what the sweep would run, in the order it would hand the runs out.
void list_runs(const SweepFile& sw, const std::optional<Shard>& shard, const std::vector<std::size_t>& members) {
  std::printf("%s: %zu runs (%s)%s, mode %s, keep_h5 %s; in the order they are handed out (dearest expected first):\n",
              sw.path.c_str(), sw.runs.size(), axes_text(sw).c_str(),
              shard ? fmt::format(", shard {} of {}: {} runs", shard->index, shard->count, members.size()).c_str() : "",
              sw.mode == SweepMode::Zip ? "zip" : "product", sw.keep_h5 ? "true" : "false");
  for (std::size_t i : dearest_first(sw, members))
    std::printf("  %s  %-60s  expected %.3g grain-steps\n", sw.runs[i].id.c_str(), point_label(sw, sw.runs[i]).c_str(),
                sw.runs[i].expected_cost);
  print_warnings(sw, members);
}

// Rank 0's view of a sweep in progress: rows, progress line, tables, the timeline.
class Coordinator {
 public:
  Coordinator(const SweepFile& sw, const SweepDir& dir, const std::optional<Shard>& shard, std::vector<std::size_t> members,
              const SweepOptions& opt)
      : sw_(sw), dir_(dir), shard_(shard), members_(std::move(members)), opt_(opt), rows_(sw.runs.size()),
        timeline_(sw.runs.size()) {
    for (std::size_t i : members_) rows_[i] = pending_row(sw.runs[i]);
  }

  // Runs done before (resume): their rows, and what is left, dearest first.
  std::vector<std::size_t> resume() {
    std::vector<std::size_t> todo;
    for (std::size_t i : members_) {
      if (auto row = finished_row(dir_, sw_.runs[i])) rows_[i] = *row, ++before_;
      else todo.push_back(i);
    }
    for (std::size_t i : todo) cost_to_run_ += sw_.runs[i].expected_cost;
    return dearest_first(sw_, todo);
  }

  void begin(int ranks, int jobs) {
    ranks_ = ranks, jobs_ = jobs;
    t0_ = Clock::now();
    // Under an MPI launcher stdout is a pseudo-terminal even when it ends in a batch log: log lines then.
    progress_.emplace(members_.size(), before_, cost_to_run_, stdout_is_terminal() && ranks == 1 && !launched_by_mpi_launcher(),
                      !opt_.quiet);
    write_tables();
  }

  SweepHooks hooks() {
    SweepHooks h;
    h.execute = [this](std::size_t i) { return execute_run(sw_, dir_, sw_.runs[i]); };
    h.not_run = [this](std::size_t i) { return pending_row(sw_.runs[i]); };
    h.on_start = [this](std::size_t i, const std::string& worker) {
      timeline_[i] = {worker, since(t0_), NAN};
      ran_any_ = true;
      progress_->started();
    };
    h.on_finish = [this](std::size_t i, const std::string& worker, const SweepRow& row) {
      timeline_[i].end = since(t0_);
      rows_[i] = row;
      if (row.status == "pending" || row.status == "interrupted") {  // stopped (or never started): to run again
        progress_->cancelled();
        return;
      }
      const bool failed = row.status == "failed";
      if (failed) failed_.push_back(sw_.runs[i].id);
      progress_->finished(failed, sw_.runs[i].expected_cost);
      if (failed && !opt_.quiet)
        std::fprintf(stderr, "grainpulse: sweep run %s (%s) failed on %s: see %s\n", sw_.runs[i].id.c_str(),
                     point_label(sw_, sw_.runs[i]).c_str(), worker.c_str(), (dir_.run_dir(sw_.runs[i]) / "summary.json").c_str());
      dirty_ = true;
    };
    h.tick = [this] {
      progress_->tick();
      // The tables follow the sweep (at most once a second): a killed sweep leaves them nearly current.
      if (dirty_ && since(last_write_) >= 1.0) write_tables();
    };
    h.stop_signal = [] { return stop_signal(); };
    h.request_stop = [](int sig) { request_stop(sig); };
    return h;
  }

  int finish(int sig) {
    const double wall = since(t0_);
    write_tables();
    if (ran_any_) write_timeline(wall);  // a sweep with nothing left to run keeps the timeline of the one that ran
    progress_->done();
    std::size_t completed = 0, interrupted = 0, pending = 0;
    for (std::size_t i : members_) {
      completed += rows_[i].status == "completed";
      interrupted += rows_[i].status == "interrupted";
      pending += rows_[i].status == "pending";
    }
    const std::string where = shard_ ? fmt::format("shard {} of {} ({} runs)", shard_->index, shard_->count, members_.size())
                                     : fmt::format("{} runs", members_.size());
    if (!opt_.quiet || sig != 0 || !failed_.empty()) {
      std::string failed_ids;
      for (std::size_t k = 0; k < failed_.size() && k < 10; ++k) failed_ids += (k ? ", " : " (") + failed_[k];
      if (!failed_.empty()) failed_ids += failed_.size() > 10 ? ", …)" : ")";
      std::printf("sweep: %s in %s: %zu completed (%zu before), %zu failed%s%s; %s wall on %d rank%s × %d job%s; idle at "
                  "the end %s of %s worker time\n  tables: %s, %s\n",
                  where.c_str(), dir_.root.c_str(), completed, before_, failed_.size(), failed_ids.c_str(),
                  sig ? fmt::format(", {} interrupted, {} not started", interrupted, pending).c_str() : "",
                  format_duration(wall).c_str(), ranks_, ranks_ > 1 ? "s" : "", jobs_, jobs_ > 1 ? "s" : "",
                  format_duration(idle_at_end_s_).c_str(), format_duration(wall * ranks_ * jobs_).c_str(),
                  table_path("csv").c_str(), table_path("h5").c_str());
      if (shard_ && sig == 0)
        std::printf("  when every shard is done: grainpulse sweep --merge %s\n", dir_.root.c_str());
    }
    std::fflush(stdout);
    if (sig != 0) {
      std::fprintf(stderr, "grainpulse: sweep interrupted by %s: completed runs are kept; the same command continues it\n",
                   strsignal(sig));
      return 128 + sig;
    }
    return failed_.empty() ? 0 : 3;
  }

 private:
  struct Span {
    std::string worker;
    double start = NAN, end = NAN;
  };

  fs::path table_path(const std::string& ext) const {
    return shard_ ? dir_.shard_table(shard_->index, shard_->count, ext) : dir_.table(ext);
  }

  void write_tables() {
    std::vector<SweepRow> rows;
    for (std::size_t i : members_) rows.push_back(rows_[i]);
    if (shard_) ensure_writable_dir(dir_.root / "shards");
    write_table_csv(table_path("csv"), sw_, rows);
    write_table_h5(table_path("h5"), sw_, rows);
    last_write_ = Clock::now();
    dirty_ = false;
  }

  // When each run was handed out and came back (rank 0's clock), and how long each worker sat idle
  // at the end: what the performance model in docs/performance.md is fitted to.
  void write_timeline(double wall) {
    nlohmann::json runs = nlohmann::json::array();
    std::map<std::string, std::pair<double, double>> workers;  // busy, last end
    for (std::size_t i : members_) {
      const Span& s = timeline_[i];
      if (s.worker.empty()) continue;
      runs.push_back({{"id", sw_.runs[i].id}, {"worker", s.worker}, {"start_s", s.start},
                      {"end_s", std::isfinite(s.end) ? nlohmann::json(s.end) : nlohmann::json(nullptr)},
                      {"expected_cost", sw_.runs[i].expected_cost}, {"status", rows_[i].status},
                      {"wall_s", std::isfinite(rows_[i].wall_s) ? nlohmann::json(rows_[i].wall_s) : nlohmann::json(nullptr)}});
      auto& w = workers[s.worker];
      if (std::isfinite(s.end)) w.first += s.end - s.start, w.second = std::max(w.second, s.end);
    }
    nlohmann::json wj = nlohmann::json::object();
    idle_at_end_s_ = 0;
    for (const auto& [name, w] : workers) {
      wj[name] = {{"busy_s", w.first}, {"last_end_s", w.second}, {"idle_at_end_s", wall - w.second}};
      idle_at_end_s_ += wall - w.second;
    }
    nlohmann::json j{{"ranks", ranks_}, {"jobs", jobs_}, {"wall_s", wall}, {"runs_total", members_.size()},
                     {"runs_before", before_}, {"idle_at_end_s", idle_at_end_s_}, {"workers", wj}, {"runs", runs}};
    const fs::path path = shard_ ? dir_.shard_table(shard_->index, shard_->count, "timeline.json") : dir_.root / "timeline.json";
    write_file_atomically(path, j.dump(1) + "\n");
  }

  const SweepFile& sw_;
  const SweepDir& dir_;
  std::optional<Shard> shard_;
  std::vector<std::size_t> members_;
  const SweepOptions& opt_;
  std::vector<SweepRow> rows_;
  std::vector<Span> timeline_;
  std::vector<std::string> failed_;
  std::size_t before_ = 0;
  double cost_to_run_ = 0, idle_at_end_s_ = 0;
  int ranks_ = 1, jobs_ = 1;
  Clock::time_point t0_ = Clock::now(), last_write_ = Clock::now();
  bool dirty_ = false, ran_any_ = false;
  std::optional<ProgressLine> progress_;
};

// Rank 0's verdict on something only it can check, on every rank: "" = fine, else the reason
// (prefixed "2" for bad input, "1" for an output problem).
std::string agree(const Ranks& ranks, const std::function<void()>& check) {
  std::string verdict;
  if (ranks.rank == 0) {
    try {
      check();
    } catch (const SceneError& e) {
      verdict = std::string("S") + e.what();
    } catch (const SweepDirError& e) {
      verdict = std::string("2") + e.what();
    } catch (const std::exception& e) {
      verdict = std::string("1") + e.what();
    }
  }
  return broadcast_string(ranks, verdict);
}

int refuse(const Ranks& ranks, const std::string& verdict) {
  if (ranks.rank == 0) {
    if (verdict[0] == 'S') std::fprintf(stderr, "grainpulse: bad sweep file: %s\n", verdict.c_str() + 1);
    else std::fprintf(stderr, "grainpulse: %s\n", verdict.c_str() + 1);
  }
  return verdict[0] == '1' ? 1 : 2;
}

int run_sweep(const SweepOptions& opt, const Ranks& ranks) {
  if (opt.file.empty()) throw BadInput("sweep: give a sweep file (grainpulse sweep FILE --out DIR) or --merge DIR");
  std::string text;
  if (auto verdict = agree(ranks, [&] { text = read_sweep_text(opt.file); }); !verdict.empty()) return refuse(ranks, verdict);
  text = broadcast_string(ranks, text);
  const SweepFile sw = parse_sweep(text, opt.file);  // the same on every rank: each refuses it alike
  const std::optional<Shard> shard = select_shard(opt.shard, slurm_environment());
  std::vector<std::size_t> members;
  if (shard) members = shard_members(sw, *shard);
  else
    for (std::size_t i = 0; i < sw.runs.size(); ++i) members.push_back(i);

  if (opt.list) {
    if (ranks.rank == 0) list_runs(sw, shard, members);
    return 0;
  }

  const SweepDir dir{opt.out_dir};
  std::optional<Coordinator> coordinator;
  std::vector<std::size_t> order;
  SweepLock lock;  // held by rank 0 until the sweep ends
  const std::string verdict = agree(ranks, [&] {
    lock = prepare_sweep_dir(dir, sw, shard ? shard->index : -1, shard ? shard->count : 1);
    coordinator.emplace(sw, dir, shard, members, opt);
    order = coordinator->resume();
  });
  if (!verdict.empty()) return refuse(ranks, verdict);

  if (ranks.rank == 0) {
    if (!opt.quiet) {
      print_warnings(sw, members);
      std::printf("sweep: %s: %zu runs (%s)%s in %s; %zu done before, %zu to run on %d rank%s × %d job%s\n", sw.path.c_str(),
                  sw.runs.size(), axes_text(sw).c_str(),
                  shard ? fmt::format(", shard {} of {} ({} runs, from {})", shard->index, shard->count, members.size(), shard->source).c_str()
                        : "",
                  dir.root.c_str(), members.size() - order.size(), order.size(), ranks.size, ranks.size > 1 ? "s" : "", opt.jobs,
                  opt.jobs > 1 ? "s" : "");
      std::fflush(stdout);
    }
    coordinator->begin(ranks.size, opt.jobs);
  }
  SweepHooks hooks;
  if (coordinator) {
    hooks = coordinator->hooks();
  } else {  // ranks other than 0 only run what they are given
    hooks.execute = [&](std::size_t i) { return execute_run(sw, dir, sw.runs[i]); };
    hooks.not_run = [&](std::size_t i) { return pending_row(sw.runs[i]); };
    hooks.stop_signal = [] { return stop_signal(); };
    hooks.request_stop = [](int sig) { request_stop(sig); };
  }
  const int sig = run_ranks(ranks, order, opt.jobs, hooks);
  if (coordinator) return coordinator->finish(sig);
  return sig ? 128 + sig : 0;
}

int merge_sweep(const SweepOptions& opt, const Ranks& ranks) {
  if (!opt.file.empty() || !opt.shard.empty())
    throw BadInput("--merge DIR joins the rows already in DIR: give no sweep file and no --shard");
  if (ranks.rank != 0) return 0;
  const SweepDir dir{opt.merge_dir};
  std::string text;
  try {
    text = read_manifest(dir);
  } catch (const SweepDirError& e) {
    std::fprintf(stderr, "grainpulse: %s\n", e.what());
    return 2;
  }
  SweepLock lock;
  try {
    lock = SweepLock::acquire(dir, -1, 1);  // no shard or sweep may be writing runs meanwhile
  } catch (const SweepDirError& e) {
    std::fprintf(stderr, "grainpulse: %s\n", e.what());
    return 2;
  }
  const SweepFile sw = parse_sweep(text, dir.manifest().string());
  std::vector<SweepRow> rows;
  std::vector<std::string> missing;
  std::size_t completed = 0, failed = 0;
  for (const auto& p : sw.runs) {
    auto row = finished_row(dir, p, /*failed_too=*/true);
    if (!row) missing.push_back(p.id);
    else completed += row->status == "completed", failed += row->status == "failed";
    rows.push_back(row ? *row : pending_row(p));
  }
  write_table_csv(dir.table("csv"), sw, rows);
  write_table_h5(dir.table("h5"), sw, rows);
  if (!opt.quiet || !missing.empty())
    std::printf("sweep --merge: %zu runs in %s: %zu completed, %zu failed, %zu without a result\n  tables: %s, %s\n",
                sw.runs.size(), dir.root.c_str(), completed, failed, missing.size(), dir.table("csv").c_str(),
                dir.table("h5").c_str());
  if (missing.empty()) return 0;
  std::string ids;
  for (std::size_t k = 0; k < missing.size() && k < 10; ++k) ids += (k ? ", " : "") + missing[k];
  std::fprintf(stderr,
               "grainpulse: sweep --merge: runs %s%s have no result in %s/runs (a shard not run, or interrupted); "
               "run their shard again, or the whole sweep: grainpulse sweep %s --out %s\n",
               ids.c_str(), missing.size() > 10 ? ", …" : "", dir.root.c_str(), dir.manifest().c_str(), dir.root.c_str());
  return 1;
}

}  // namespace

int sweep_command(const SweepOptions& opt) {
  if (const std::string why = mpi_launch_refusal("sweep"); !why.empty()) {
    std::fprintf(stderr, "grainpulse: %s\n", why.c_str());
    return 2;
  }
  const Ranks ranks = start_ranks();
  int code = 0;
  try {
    code = opt.merge_dir.empty() ? run_sweep(opt, ranks) : merge_sweep(opt, ranks);
  } catch (const SceneError& e) {  // every rank parses the same text, so every rank lands here
    if (ranks.rank == 0) std::fprintf(stderr, "grainpulse: bad sweep file: %s\n", e.what());
    code = 2;
  } catch (const BadInput& e) {
    if (ranks.rank == 0) std::fprintf(stderr, "grainpulse: %s\n", e.what());
    code = 2;
  } catch (const std::invalid_argument& e) {  // --shard, Slurm's variables
    if (ranks.rank == 0) std::fprintf(stderr, "grainpulse: %s\n", e.what());
    code = 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "grainpulse: %s%s\n", ranks.size > 1 ? fmt::format("rank {}: ", ranks.rank).c_str() : "", e.what());
    if (ranks.size > 1) abort_ranks(ranks, 1);
    code = 1;
  }
  finish_ranks(ranks);
  return code;
}

}  // namespace gp
