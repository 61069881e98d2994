// The sweep's table: one row per run, written as DIR/sweep.csv and DIR/sweep.h5.
//
// A row is a pure function of the run's summary.json (and the sweep file), so
// it is the same whichever rank, job slot or shard ran it; only wall_s, what
// the run cost, differs between machines. Both files are written under a
// temporary name and renamed into place, so a table that exists is complete
// and valid even when the sweep is killed.
#pragma once

#include <array>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/sweep_file.hpp"

namespace gp::sweep {

// c/c0 columns: the depths summary.json's c_table reports (sinks/summary.hpp).
inline constexpr std::array<double, 5> kRatioDepths = {100, 300, 1000, 3000, 10000};

struct SweepRow {
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  std::string id;
  std::vector<std::string> values;  // the swept keys' values (TOML literals)
  std::string status = "pending";   // completed | failed | interrupted | pending (not run yet)
  double slope = kNone, slope_err = kNone;
  std::array<double, 5> c_ratio{kNone, kNone, kNone, kNone, kNone};  // c/c0 at kRatioDepths (NaN: not reached)
  double energy_drift_rel_max = kNone;
  double wall_s = kNone;
  std::string state_hash;  // FNV-1a of the final state: equal = bit-identical runs
  std::string scene_hash;  // of the run's complete scene
};

// A pending row for a run that has no result (yet).
SweepRow pending_row(const SweepPoint& p);
// The row summary.json gives (status, slope, c_table, ...).
SweepRow row_from_summary(const SweepPoint& p, const nlohmann::json& summary);

// Rows travel between ranks as JSON.
nlohmann::json row_to_json(const SweepRow& r);
SweepRow row_from_json(const nlohmann::json& j);

std::vector<std::string> table_columns(const SweepFile& sweep);

// The CSV text (header + rows; numbers in their shortest exact form, unknown numbers empty).
std::string table_csv(const SweepFile& sweep, const std::vector<SweepRow>& rows);
// Atomic writes. Throw std::runtime_error naming the path.
void write_table_csv(const std::filesystem::path& path, const SweepFile& sweep, const std::vector<SweepRow>& rows);
// sweep.h5: group /rows with one 1-D dataset per column (numbers as float64, text as UTF-8 strings;
// a swept key whose values are all numbers is float64), attributes naming the columns, the sweep file
// and how many rows are complete.
void write_table_h5(const std::filesystem::path& path, const SweepFile& sweep, const std::vector<SweepRow>& rows);

}  // namespace gp::sweep
