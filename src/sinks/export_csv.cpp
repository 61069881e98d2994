#include "sinks/export_csv.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "sinks/units.hpp"

namespace gp {

namespace {

// A column is a dataset of run.h5, or (dataset empty) the row index, which is a depth.
struct CsvColumn {
  const char* name;
  std::string dataset;
};
struct CsvTable {
  const char* file;
  std::vector<CsvColumn> columns;
};

std::vector<CsvColumn> time_series(const std::string& group, const std::vector<const char*>& names) {
  std::vector<CsvColumn> cols{{"time", group + "/" + names[0] + "/time"}, {"step", group + "/" + names[0] + "/step"}};
  for (const char* n : names) cols.push_back({n, group + "/" + n + "/value"});
  return cols;
}

const std::vector<CsvTable>& tables() {
  static const std::vector<CsvTable> t = {
      {"c_of_z.csv",
       {{"depth", "/observables/c_of_z/depth"},
        {"c", "/observables/c_of_z/c"},
        {"c0", "/observables/c_of_z/c0"},
        {"arrival", "/observables/c_of_z/arrival"}}},
      {"pulse_front.csv", time_series("/observables/pulse_front", {"depth", "row", "speed", "leading_edge"})},
      {"energy.csv",
       time_series("/observables/energy", {"kinetic", "contact", "gravitational", "total", "sideways_kinetic"})},
      {"arrival_time.csv", {{"depth", ""}, {"arrival", "/observables/arrival_time"}}},
  };
  return t;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> observables_csv(const RunFile& run) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const CsvTable& table : tables()) {
    std::vector<std::string> header;
    std::vector<std::vector<double>> data;
    std::size_t rows = 0;
    bool index_column = false;
    for (const CsvColumn& c : table.columns) {
      if (c.dataset.empty()) {
        header.push_back(fmt::format("{} [{}]", c.name, units::kDepth));
        data.emplace_back();
        index_column = true;
        continue;
      }
      if (!run.has(c.dataset)) continue;  // an older run without it
      const std::string unit = run.unit_of(c.dataset);
      header.push_back(unit.empty() ? std::string(c.name) : fmt::format("{} [{}]", c.name, unit));
      data.push_back(run.read_doubles(c.dataset));
      rows = std::max(rows, data.back().size());
    }
    if (data.size() == (index_column ? 1u : 0u)) continue;  // nothing of this observable stored
    for (const auto& d : data)
      if (!d.empty() && d.size() != rows)
        throw RunFileError(fmt::format("{}: the columns of {} have different lengths", run.path().string(), table.file));
    std::string text;
    for (std::size_t j = 0; j < header.size(); ++j) text += (j ? "," : "") + header[j];
    text += "\n";
    for (std::size_t i = 0; i < rows; ++i) {
      for (std::size_t j = 0; j < data.size(); ++j)
        text += (j ? "," : "") + (data[j].empty() ? fmt::format("{}", i) : fmt::format("{:.17g}", data[j][i]));
      text += "\n";
    }
    out.emplace_back(table.file, std::move(text));
  }
  return out;
}

}  // namespace gp
