#include "cli/export_command.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

#include <fmt/format.h>

#include "sinks/atomic_file.hpp"
#include "sinks/export_csv.hpp"
#include "sinks/export_formats.hpp"
#include "sinks/run_file.hpp"
#include "sinks/stored_run.hpp"

namespace gp {

namespace fs = std::filesystem;

namespace {

const char* const kFormats = "extxyz, lammps-dump, vtk, csv";

// A file written frame by frame under its temporary name and moved into place when complete, so a
// failed or interrupted export leaves no half-written file (sinks/atomic_file.hpp).
class AtomicOutput {
 public:
  explicit AtomicOutput(fs::path path) : path_(std::move(path)), tmp_(temp_path_for(path_)) {
    file_ = std::fopen(tmp_.c_str(), "wb");
    if (!file_) throw std::runtime_error(fmt::format("{}: cannot write: {}", path_.string(), std::strerror(errno)));
  }
  ~AtomicOutput() {
    if (file_) std::fclose(file_), std::remove(tmp_.c_str());
  }
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  void write(const std::string& text) {
    if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) fail();
  }
  void commit() {
    if (std::fflush(file_) != 0 || ::fsync(fileno(file_)) != 0) fail();
    const int closed = std::fclose(file_);
    file_ = nullptr;
    if (closed != 0) {
      std::remove(tmp_.c_str());
      throw std::runtime_error(fmt::format("{}: write failed: {}", path_.string(), std::strerror(errno)));
    }
    commit_temp(tmp_, path_);
  }

 private:
  [[noreturn]] void fail() { throw std::runtime_error(fmt::format("{}: write failed: {}", path_.string(), std::strerror(errno))); }
  fs::path path_, tmp_;
  std::FILE* file_ = nullptr;
};

int export_observables(const ExportOptions& opt) {
  if (!opt.times.empty()) throw std::invalid_argument("--times selects snapshots; --format csv writes the observables, which have no --times");
  RunFile run(opt.run_file);
  ensure_writable_dir(opt.out_dir);
  const auto files = observables_csv(run);
  for (const auto& [name, text] : files) write_file_atomically(fs::path(opt.out_dir) / name, text);
  if (!opt.quiet) std::printf("export: %zu observables (csv) → %s\n", files.size(), opt.out_dir.c_str());
  return 0;
}

}  // namespace

CLI::App* add_export_command(CLI::App& app, ExportOptions& opt) {
  auto* c = app.add_subcommand("export", "write a run's snapshots (extxyz, LAMMPS dump, VTK) or observables (CSV) for other tools");
  c->add_option("run_file", opt.run_file, "DIR/run.h5 of an earlier run")->required();
  c->add_option("--format", opt.format, fmt::format("one of {}", kFormats))->required();
  c->add_option("--times", opt.times, "snapshot times to export (the nearest stored one each; default all)");
  c->add_option("--out", opt.out_dir, "output folder")->required();
  c->add_flag("--quiet", opt.quiet, "print nothing on success");
  return c;
}

int export_command(const ExportOptions& opt) {
  if (opt.format == "csv") return export_observables(opt);
  if (opt.format != "extxyz" && opt.format != "lammps-dump" && opt.format != "vtk")
    throw std::invalid_argument(fmt::format("--format '{}': unknown; one of {}", opt.format, kFormats));
  StoredRun run(opt.run_file);
  if (run.snapshot_count() == 0)
    throw RunFileError(fmt::format("{}: no snapshots stored (the scene had store.snapshots = false); run it with --set "
                                   "store.snapshots=true, or export its observables with --format csv",
                                   opt.run_file));
  std::vector<double> stored_times = run.file().read_doubles("/particles/column/position/time");
  const std::vector<std::size_t> chosen = select_snapshots(stored_times, opt.times);
  ensure_writable_dir(opt.out_dir);
  const fs::path out(opt.out_dir);
  auto frame = [&](std::size_t k) {
    const ColumnSnapshot snap = run.read_snapshot(k, true);
    return make_export_frame(run.model(), run.state(), snap);
  };
  fs::path written;
  if (opt.format == "vtk") {
    // One file per frame, named by the snapshot's index in run.h5, as ParaView groups a series.
    for (std::size_t k : chosen) {
      const ExportFrame f = frame(k);
      write_file_atomically(out / fmt::format("grains_{:05d}.vtk", k), vtk_grains(f));
      write_file_atomically(out / fmt::format("force_chains_{:05d}.vtk", k), vtk_force_chains(f));
    }
    written = out / "grains_*.vtk, force_chains_*.vtk";
  } else {
    const bool xyz = opt.format == "extxyz";
    written = out / (xyz ? "snapshots.extxyz" : "snapshots.lammpstrj");
    AtomicOutput file(written);
    for (std::size_t k : chosen) file.write(xyz ? extxyz_frame(frame(k)) : lammps_dump_frame(frame(k)));
    file.commit();
  }
  if (!opt.quiet) std::printf("export: %zu snapshots (%s) → %s\n", chosen.size(), opt.format.c_str(), written.c_str());
  return 0;
}

}  // namespace gp
