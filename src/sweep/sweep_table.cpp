#include "sweep/sweep_table.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include <fmt/format.h>
#include <hdf5.h>

#define TOML11_PRESERVE_COMMENTS_BY_DEFAULT 0
#include <toml.hpp>

#include "sinks/atomic_file.hpp"
#include "sinks/h5_util.hpp"

namespace gp::sweep {

namespace fs = std::filesystem;

namespace {

double number_or_none(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || !j[key].is_number()) return SweepRow::kNone;
  return j[key].get<double>();
}

std::string ratio_column(double depth) { return fmt::format("c_over_c0_{:.0f}", depth); }

// A swept value as a table cell: strings without their TOML quotes, anything else as written.
std::string cell_text(const std::string& literal) {
  if (literal.empty() || literal.front() != '"') return literal;
  try {
    std::istringstream ss("v = " + literal);
    const auto t = toml::parse(ss, "<value>");
    return toml::find<std::string>(t, "v");
  } catch (const std::exception&) {
    return literal;
  }
}

bool is_number(const std::string& literal, double* out = nullptr) {
  if (literal.empty()) return false;
  char* end = nullptr;
  const double x = std::strtod(literal.c_str(), &end);
  if (end != literal.c_str() + literal.size()) return false;
  if (out) *out = x;
  return true;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_number(double x) { return std::isfinite(x) ? fmt::format("{}", x) : std::string(); }

std::vector<double> numbers_of(const std::vector<SweepRow>& rows, double (*get)(const SweepRow&)) {
  std::vector<double> v;
  for (const auto& r : rows) v.push_back(get(r));
  return v;
}

// ---- HDF5 -------------------------------------------------------------------

void write_doubles(hid_t group, const std::string& name, const std::vector<double>& v) {
  const hsize_t n = v.size();
  h5::Id space(H5Screate_simple(1, &n, nullptr));
  h5::Id ds(h5::checked(H5Dcreate2(group, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                        "create dataset " + name));
  if (n > 0) h5::check(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "write " + name);
}

void write_strings(hid_t group, const std::string& name, const std::vector<std::string>& v) {
  h5::Id type(H5Tcopy(H5T_C_S1));
  h5::check(H5Tset_size(type, H5T_VARIABLE), "string type");
  h5::check(H5Tset_cset(type, H5T_CSET_UTF8), "string type");
  const hsize_t n = v.size();
  h5::Id space(H5Screate_simple(1, &n, nullptr));
  h5::Id ds(h5::checked(H5Dcreate2(group, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                        "create dataset " + name));
  std::vector<const char*> ptrs;
  for (const auto& s : v) ptrs.push_back(s.c_str());
  if (n > 0) h5::check(H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()), "write " + name);
}

}  // namespace

SweepRow pending_row(const SweepPoint& p) {
  SweepRow r;
  r.id = p.id;
  r.values = p.values;
  r.scene_hash = p.scene_hash;
  return r;
}

SweepRow row_from_summary(const SweepPoint& p, const nlohmann::json& s) {
  SweepRow r = pending_row(p);
  r.status = s.value("status", std::string("failed"));
  r.slope = number_or_none(s, "slope");
  r.slope_err = number_or_none(s, "slope_err");
  if (s.contains("c_table") && s["c_table"].is_array())
    for (const auto& e : s["c_table"])
      for (std::size_t k = 0; k < kRatioDepths.size(); ++k)
        if (e.contains("depth") && e["depth"].is_number() && e["depth"].get<double>() == kRatioDepths[k])
          r.c_ratio[k] = number_or_none(e, "ratio");
  r.energy_drift_rel_max = number_or_none(s, "energy_drift_rel_max");
  r.wall_s = number_or_none(s, "wall_s");
  r.state_hash = s.value("state_hash", std::string());
  return r;
}

nlohmann::json row_to_json(const SweepRow& r) {
  auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  nlohmann::json ratios = nlohmann::json::array();
  for (double x : r.c_ratio) ratios.push_back(num(x));
  return {{"id", r.id}, {"values", r.values}, {"status", r.status}, {"slope", num(r.slope)}, {"slope_err", num(r.slope_err)},
          {"c_ratio", ratios}, {"energy_drift_rel_max", num(r.energy_drift_rel_max)}, {"wall_s", num(r.wall_s)},
          {"state_hash", r.state_hash}, {"scene_hash", r.scene_hash}};
}

SweepRow row_from_json(const nlohmann::json& j) {
  auto num = [](const nlohmann::json& x) { return x.is_number() ? x.get<double>() : SweepRow::kNone; };
  SweepRow r;
  r.id = j.at("id").get<std::string>();
  r.values = j.at("values").get<std::vector<std::string>>();
  r.status = j.at("status").get<std::string>();
  r.slope = num(j.at("slope"));
  r.slope_err = num(j.at("slope_err"));
  for (std::size_t k = 0; k < r.c_ratio.size() && k < j.at("c_ratio").size(); ++k) r.c_ratio[k] = num(j.at("c_ratio")[k]);
  r.energy_drift_rel_max = num(j.at("energy_drift_rel_max"));
  r.wall_s = num(j.at("wall_s"));
  r.state_hash = j.at("state_hash").get<std::string>();
  r.scene_hash = j.at("scene_hash").get<std::string>();
  return r;
}

std::vector<std::string> table_columns(const SweepFile& sweep) {
  std::vector<std::string> c = {"id"};
  for (const auto& ax : sweep.axes) c.push_back(ax.key);
  for (const char* k : {"status", "slope", "slope_err"}) c.push_back(k);
  for (double d : kRatioDepths) c.push_back(ratio_column(d));
  for (const char* k : {"energy_drift_rel_max", "wall_s", "state_hash", "scene_hash"}) c.push_back(k);
  return c;
}

namespace {
void append_csv_line(std::string& out, const std::vector<std::string>& fields) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) out += ',';
    out += csv_field(fields[i]);
  }
  out += '\n';
}
}  // namespace

std::string table_csv(const SweepFile& sweep, const std::vector<SweepRow>& rows) {
  std::string out;
  append_csv_line(out, table_columns(sweep));
  for (const auto& r : rows) {
    std::vector<std::string> f = {r.id};
    for (const auto& v : r.values) f.push_back(cell_text(v));
    f.push_back(r.status);
    f.push_back(csv_number(r.slope));
    f.push_back(csv_number(r.slope_err));
    for (double x : r.c_ratio) f.push_back(csv_number(x));
    f.push_back(csv_number(r.energy_drift_rel_max));
    f.push_back(csv_number(r.wall_s));
    f.push_back(r.state_hash);
    f.push_back(r.scene_hash);
    append_csv_line(out, f);
  }
  return out;
}

void write_table_csv(const fs::path& path, const SweepFile& sweep, const std::vector<SweepRow>& rows) {
  write_file_atomically(path, table_csv(sweep, rows));
}

void write_table_h5(const fs::path& path, const SweepFile& sweep, const std::vector<SweepRow>& rows) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by our exceptions
  const fs::path tmp = temp_path_for(path);
  hid_t file = -1;
  try {
    file = h5::create_file(tmp);
    if (file < 0) h5::fail("cannot create HDF5 file");
    std::size_t completed = 0;
    for (const auto& r : rows) completed += r.status == "completed";
    const auto cols = table_columns(sweep);
    std::string col_list;
    for (const auto& c : cols) col_list += (col_list.empty() ? "" : ",") + c;
    h5::write_string_attr(file, "creator", "grainpulse sweep");
    h5::write_string_attr(file, "sweep_file", sweep.text);
    h5::write_string_attr(file, "sweep_path", sweep.path);
    h5::write_string_attr(file, "mode", sweep.mode == SweepMode::Zip ? "zip" : "product");
    h5::write_string_attr(file, "columns", col_list);
    h5::write_attr<std::int64_t>(file, "rows", std::int64_t(rows.size()));
    h5::write_attr<std::int64_t>(file, "completed", std::int64_t(completed));
    h5::Id g(h5::checked(H5Gcreate2(file, "rows", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create group rows"));
    h5::write_string_attr(g, "columns", col_list);

    std::vector<std::string> text;
    for (const auto& r : rows) text.push_back(r.id);
    write_strings(g, "id", text);
    for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
      bool numeric = true;
      std::vector<double> nums;
      text.clear();
      for (const auto& r : rows) {
        double x = 0;
        numeric = numeric && is_number(r.values[a], &x);
        nums.push_back(x);
        text.push_back(cell_text(r.values[a]));
      }
      if (numeric) write_doubles(g, sweep.axes[a].key, nums);
      else write_strings(g, sweep.axes[a].key, text);
    }
    text.clear();
    for (const auto& r : rows) text.push_back(r.status);
    write_strings(g, "status", text);
    write_doubles(g, "slope", numbers_of(rows, [](const SweepRow& r) { return r.slope; }));
    write_doubles(g, "slope_err", numbers_of(rows, [](const SweepRow& r) { return r.slope_err; }));
    for (std::size_t k = 0; k < kRatioDepths.size(); ++k) {
      std::vector<double> v;
      for (const auto& r : rows) v.push_back(r.c_ratio[k]);
      write_doubles(g, ratio_column(kRatioDepths[k]), v);
    }
    write_doubles(g, "energy_drift_rel_max", numbers_of(rows, [](const SweepRow& r) { return r.energy_drift_rel_max; }));
    write_doubles(g, "wall_s", numbers_of(rows, [](const SweepRow& r) { return r.wall_s; }));
    text.clear();
    for (const auto& r : rows) text.push_back(r.state_hash);
    write_strings(g, "state_hash", text);
    text.clear();
    for (const auto& r : rows) text.push_back(r.scene_hash);
    write_strings(g, "scene_hash", text);
    g.reset();
    const hid_t f = file;
    file = -1;
    if (H5Fclose(f) < 0) h5::fail("close");
  } catch (const std::runtime_error& e) {
    if (file >= 0) H5Fclose(file);
    std::error_code ec;
    fs::remove(tmp, ec);
    throw std::runtime_error(fmt::format("{}: {}", path.string(), e.what()));
  }
  commit_temp(tmp, path);
}

}  // namespace gp::sweep
