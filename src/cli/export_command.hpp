// `grainpulse export RUN.h5 --format extxyz|lammps-dump|vtk|csv [--times T ...] --out DIR`: a stored
// run's data in the formats the field's tools open (sinks/export_formats.hpp, sinks/export_csv.hpp).
// Snapshot formats write the stored snapshots (all, or the nearest to each of --times); csv writes
// the observables. Draws nothing: the lean front runs it.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace gp {

struct ExportOptions {
  std::string run_file;
  std::string format;
  std::vector<double> times;  // empty: every stored snapshot
  std::string out_dir;
  bool quiet = false;
};

CLI::App* add_export_command(CLI::App& app, ExportOptions& opt);

// Writes the files; returns the exit code. Throws naming the file or flag and the reason.
int export_command(const ExportOptions& opt);

}  // namespace gp
