#include "sweep/sweep_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#define TOML11_PRESERVE_COMMENTS_BY_DEFAULT 0
#include <toml.hpp>

#include "scene/scene.hpp"
#include "scene/text.hpp"
#include "scene/utf8.hpp"
#include "sweep/run_cost.hpp"
#include "sweep/toml_lines.hpp"

namespace gp::sweep {

namespace {

const char* const kValueForms = "a list of values, { log = [lo, hi], count = k } or { range = [first, last] }";

[[noreturn]] void refuse(const std::string& path, std::size_t line, const std::string& key, const std::string& why) {
  if (line > 0) throw SceneError(fmt::format("{}:{}: key '{}': {}", path, line, key, why));
  throw SceneError(fmt::format("{}: key '{}': {}", path, key, why));
}

std::size_t line_of(const toml::value& v) {
  const auto l = v.location().line();
  return l > 0 ? std::size_t(l) : 0;
}

std::string show(const toml::value& v) {
  std::ostringstream ss;
  ss << v;
  return ss.str();
}

// Shortest text that reads back to the same double, always a TOML float ("3" would be an integer).
std::string float_literal(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::string s = fmt::format("{}", x);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

// The value as TOML text, for a `--set key=literal` override (which reads it back exactly).
std::string literal(const toml::value& v, const std::string& path, const std::string& key) {
  switch (v.type()) {
    case toml::value_t::boolean: return v.as_boolean() ? "true" : "false";
    case toml::value_t::integer: return fmt::format("{}", v.as_integer());
    case toml::value_t::floating: return float_literal(v.as_floating());
    case toml::value_t::string: return toml_string(v.as_string().str);
    case toml::value_t::array: {
      std::string out = "[";
      for (const auto& e : v.as_array()) out += (out.size() > 1 ? ", " : "") + literal(e, path, key);
      return out + "]";
    }
    default:
      refuse(path, line_of(v), key, fmt::format("a swept value must be a number, string, boolean or list (got '{}')", show(v)));
  }
}

const SceneKeyInfo* scene_key(const std::string& key) {
  for (const auto& k : scene_keys())
    if (k.key == key) return &k;
  return nullptr;
}

// The scene parser's own verdict on an unknown key (with its did-you-mean), placed at the sweep's line.
[[noreturn]] void refuse_unknown_key(const std::string& path, std::size_t line, const std::string& key) {
  for (const char* own : {"mode", "keep_h5"})
    if (key.find('.') == std::string::npos && edit_distance(key, own) <= 2)
      refuse(path, line, "sweep." + key, fmt::format("unknown [sweep] setting (did you mean 'sweep.{}'?)", own));
  std::string why = "unknown key";
  try {
    parse_scene(default_scene_text(), "<sweep>", {key + "=0"});
  } catch (const SceneError& e) {
    const std::string msg = e.what(), marker = fmt::format("key '{}': ", key);
    const auto at = msg.find(marker);
    if (at != std::string::npos) why = msg.substr(at + marker.size());
  }
  refuse(path, line, key, why + " ([sweep] keys are scene keys, plus sweep.mode and sweep.keep_h5)");
}

struct Entry {
  std::string key;
  const SceneKeyInfo* info;
  const toml::value* value;
  std::size_t line;
};

bool is_value_form(const toml::value& v) {
  if (!v.is_table()) return false;
  for (const char* k : {"log", "count", "range", "step"})
    if (v.as_table().count(k)) return true;
  return false;
}

void collect(const toml::value& table, const std::string& prefix, const std::string& path, SweepFile& sw,
             std::vector<Entry>& entries) {
  for (const auto& [name, v] : table.as_table()) {
    if (prefix.empty() && name == "mode") {
      const std::string mode = v.is_string() ? v.as_string().str : "";
      if (mode == "product") sw.mode = SweepMode::Product;
      else if (mode == "zip") sw.mode = SweepMode::Zip;
      else refuse(path, line_of(v), "sweep.mode", fmt::format("must be \"product\" or \"zip\" (got '{}')", show(v)));
      continue;
    }
    if (prefix.empty() && name == "keep_h5") {
      if (!v.is_boolean()) refuse(path, line_of(v), "sweep.keep_h5", fmt::format("must be true or false (got '{}')", show(v)));
      sw.keep_h5 = v.as_boolean();
      continue;
    }
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    if (const SceneKeyInfo* info = scene_key(key)) {
      entries.push_back({key, info, &v, line_of(v)});
    } else if (v.is_table() && !is_value_form(v)) {
      collect(v, key, path, sw, entries);
    } else {
      refuse_unknown_key(path, line_of(v), key);
    }
  }
}

bool numeric_key(const SceneKeyInfo& k) { return k.type == "number" || k.type == "integer" || k.type.rfind("number or", 0) == 0; }

double as_number(const toml::value& v, const std::string& path, const std::string& key, const char* what) {
  if (v.is_integer()) return double(v.as_integer());
  if (v.is_floating() && std::isfinite(v.as_floating())) return v.as_floating();
  refuse(path, line_of(v), key, fmt::format("{} must be a finite number (got '{}')", what, show(v)));
}

long long as_integer(const toml::value& v, const std::string& path, const std::string& key, const char* what) {
  if (v.is_integer()) return v.as_integer();
  refuse(path, line_of(v), key, fmt::format("{} must be an integer (got '{}')", what, show(v)));
}

std::vector<std::string> log_values(const Entry& e, const toml::table& t, const std::string& path) {
  if (!numeric_key(*e.info))
    refuse(path, e.line, e.key, fmt::format("log spacing needs a numeric key ('{}' is {})", e.key, e.info->type));
  for (const auto& [k, v] : t)
    if (k != "log" && k != "count")
      refuse(path, e.line, e.key, fmt::format("unknown '{}' next to log (write {{ log = [lo, hi], count = k }})", k));
  if (!t.count("count")) refuse(path, e.line, e.key, "log = [lo, hi] needs count = k (how many values)");
  const toml::value& range = t.at("log");
  if (!range.is_array() || range.as_array().size() != 2)
    refuse(path, e.line, e.key, fmt::format("log must be [lo, hi] (got '{}')", show(range)));
  const double lo = as_number(range.as_array()[0], path, e.key, "log's lo"), hi = as_number(range.as_array()[1], path, e.key, "log's hi");
  if (!(lo > 0 && hi > 0)) refuse(path, e.line, e.key, fmt::format("log spacing needs lo > 0 and hi > 0 (got [{}, {}])", lo, hi));
  const long long count = as_integer(t.at("count"), path, e.key, "count");
  if (count < 2 || count > (long long)kMaxSweepRuns)
    refuse(path, e.line, e.key, fmt::format("count must be in [2, {}] (got {})", kMaxSweepRuns, count));
  std::vector<std::string> out;
  const bool integer = e.info->type == "integer";
  for (long long i = 0; i < count; ++i) {
    // Both ends exactly as written; the values between geometrically spaced.
    const double x = i == 0 ? lo : i == count - 1 ? hi : lo * std::pow(hi / lo, double(i) / double(count - 1));
    if (integer) {
      const std::string s = fmt::format("{}", std::llround(x));
      if (!out.empty() && out.back() == s)
        refuse(path, e.line, e.key, fmt::format("{} log-spaced values in [{}, {}] repeat integers ({} twice): lower count "
                                                "or widen the range",
                                                count, lo, hi, s));
      out.push_back(s);
    } else {
      out.push_back(float_literal(x));
    }
  }
  return out;
}

std::vector<std::string> range_values(const Entry& e, const toml::table& t, const std::string& path) {
  if (!numeric_key(*e.info))
    refuse(path, e.line, e.key, fmt::format("range needs a numeric key ('{}' is {})", e.key, e.info->type));
  for (const auto& [k, v] : t)
    if (k != "range" && k != "step")
      refuse(path, e.line, e.key, fmt::format("unknown '{}' next to range (write {{ range = [first, last] }}, optionally step = s)", k));
  const toml::value& r = t.at("range");
  if (!r.is_array() || r.as_array().size() != 2)
    refuse(path, e.line, e.key, fmt::format("range must be [first, last] (got '{}')", show(r)));
  const long long first = as_integer(r.as_array()[0], path, e.key, "range's first"),
                  last = as_integer(r.as_array()[1], path, e.key, "range's last");
  const long long step = t.count("step") ? as_integer(t.at("step"), path, e.key, "step") : 1;
  if (step < 1) refuse(path, e.line, e.key, fmt::format("step must be ≥ 1 (got {})", step));
  if (last < first) refuse(path, e.line, e.key, fmt::format("range [first, last] needs first ≤ last (got [{}, {}])", first, last));
  if ((last - first) / step + 1 > (long long)kMaxSweepRuns)
    refuse(path, e.line, e.key, fmt::format("range [{}, {}] gives more than {} values", first, last, kMaxSweepRuns));
  std::vector<std::string> out;
  for (long long x = first; x <= last; x += step) out.push_back(fmt::format("{}", x));
  return out;
}

std::vector<std::string> axis_values(const Entry& e, const std::string& path) {
  const toml::value& v = *e.value;
  if (v.is_array()) {
    if (v.as_array().empty()) refuse(path, e.line, e.key, "lists no values");
    std::vector<std::string> out;
    for (const auto& x : v.as_array()) out.push_back(literal(x, path, e.key));
    return out;
  }
  if (v.is_table()) {
    const auto& t = v.as_table();
    if (t.count("log")) return log_values(e, t, path);
    if (t.count("range")) return range_values(e, t, path);
    refuse(path, e.line, e.key, fmt::format("must be {} (got '{}')", kValueForms, show(v)));
  }
  const auto dot = e.key.find('.');
  refuse(path, e.line, e.key,
         fmt::format("must be {} (got '{}'); a single value belongs in the scene part: [{}] {} = {}", kValueForms, show(v),
                     e.key.substr(0, dot), e.key.substr(dot + 1), show(v)));
}

// A run's scene error, placed where the sweep file causes it.
std::string locate_run_error(const std::string& msg, const SweepFile& sw, const SweepPoint& p) {
  // A swept value the key does not accept: "--set key=literal: key 'key': why".
  for (std::size_t a = 0; a < sw.axes.size(); ++a) {
    const std::string prefix = "--set " + p.overrides[a] + ": ";
    if (msg.rfind(prefix, 0) == 0) return fmt::format("{}:{}: {}", sw.path, sw.axes[a].line, msg.substr(prefix.size()));
  }
  // The scene part's own error (same for every run): it names its line already.
  const std::string file = sw.path + ":";
  if (msg.rfind(file, 0) == 0 && msg.size() > file.size() && std::isdigit(static_cast<unsigned char>(msg[file.size()])))
    return msg;
  // A combination this run's values make ("path: key 'K': why"): at K's [sweep] line if K is swept.
  const std::string keyed = sw.path + ": key '";
  const std::string where = fmt::format(" (sweep run {}: {})", p.id, point_label(sw, p));
  if (msg.rfind(keyed, 0) == 0) {
    const std::string key = msg.substr(keyed.size(), msg.find('\'', keyed.size()) - keyed.size());
    for (const auto& ax : sw.axes)
      if (ax.key == key) return fmt::format("{}:{}: {}{}", sw.path, ax.line, msg.substr(sw.path.size() + 2), where);
  }
  return msg + where;
}

}  // namespace

std::string point_label(const SweepFile& sweep, const SweepPoint& run) {
  std::string out;
  for (std::size_t a = 0; a < sweep.axes.size(); ++a)
    out += fmt::format("{}{} = {}", a ? ", " : "", sweep.axes[a].key, run.values[a]);
  return out;
}

SweepFile parse_sweep(const std::string& text, const std::string& path) {
  SweepFile sw;
  sw.path = path;
  sw.text = text;
  if (auto bad = find_invalid_utf8(text))
    throw SceneError(fmt::format("{}:{}: not valid UTF-8 (byte 0x{:02x} at column {}); TOML files must be UTF-8", path,
                                 bad->line, bad->byte, bad->column));
  toml::value root;
  try {
    std::istringstream ss(text);
    root = toml::parse(ss, path);
  } catch (const toml::syntax_error& e) {
    throw SceneError(fmt::format("{}:{}: malformed TOML:\n{}", path, e.location().line(), e.what()));
  } catch (const std::exception& e) {
    throw SceneError(fmt::format("{}: malformed TOML: {}", path, e.what()));
  }

  // The scene part keeps every line (blanked in the [sweep] table) so the scene parser's line numbers hold.
  const std::vector<TomlLine> lines = scan_toml_lines(text);
  bool has_section = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const bool swept = in_table(lines[i].table, "sweep");
    has_section |= swept;
    sw.scene_text += (i ? "\n" : "") + (swept ? std::string() : lines[i].text);
    if (!lines[i].significant.empty()) sw.signature += lines[i].significant + "\n";
  }
  if (!root.is_table() || !root.as_table().count("sweep"))
    throw SceneError(fmt::format("{}: no [sweep] table: a sweep file is a scene plus a [sweep] table of scene keys, each "
                                 "{} (e.g. physics.n = [2.5, 3, 6])",
                                 path, kValueForms));
  const toml::value& table = root.at("sweep");
  if (!table.is_table() || !has_section)
    throw SceneError(fmt::format("{}:{}: key 'sweep': the sweep must be a [sweep] table of its own (not an array of tables, "
                                 "a dotted key or an inline table)",
                                 path, line_of(table)));

  std::vector<Entry> entries;
  collect(table, "", path, sw, entries);
  if (entries.empty())
    throw SceneError(fmt::format("{}: key 'sweep': the [sweep] table names no scene key to sweep (e.g. physics.n = [2.5, 3, 6])", path));
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.line < b.line; });
  for (const auto& e : entries) sw.axes.push_back({e.key, e.line, axis_values(e, path)});

  // How many runs: the product of the list lengths, or (zip) their common length.
  std::size_t total = 1;
  if (sw.mode == SweepMode::Zip) {
    total = sw.axes.front().values.size();
    for (const auto& ax : sw.axes)
      if (ax.values.size() != total)
        refuse(path, ax.line, ax.key,
               fmt::format("sweep.mode = \"zip\" takes the i-th value of every key together, so every key needs the same "
                           "number of values: '{}' has {}, '{}' (line {}) has {}",
                           ax.key, ax.values.size(), sw.axes.front().key, sw.axes.front().line, total));
  } else {
    for (const auto& ax : sw.axes) {
      if (total > kMaxSweepRuns / ax.values.size())
        refuse(path, ax.line, ax.key, fmt::format("the product of the [sweep] lists exceeds {} runs", kMaxSweepRuns));
      total *= ax.values.size();
    }
  }

  // Every run's scene, parsed now: nothing runs unless all of them are good.
  const int width = std::max<int>(4, int(fmt::format("{}", total - 1).size()));
  std::string first_error;
  std::size_t refused = 0;
  sw.runs.reserve(total);
  for (std::size_t i = 0; i < total; ++i) {
    SweepPoint p;
    p.index = i;
    p.id = fmt::format("{:0{}}", i, width);
    std::size_t rest = i;
    p.values.resize(sw.axes.size());
    for (std::size_t a = sw.axes.size(); a-- > 0;) {
      const auto& vals = sw.axes[a].values;
      const std::size_t k = sw.mode == SweepMode::Zip ? i : rest % vals.size();
      rest /= vals.size();
      p.values[a] = vals[k];
    }
    for (std::size_t a = 0; a < sw.axes.size(); ++a) p.overrides.push_back(sw.axes[a].key + "=" + p.values[a]);
    try {
      const Scene scene = parse_scene(sw.scene_text, path, p.overrides);
      p.scene_toml = scene_to_toml(scene);
      p.scene_hash = scene_hash(scene);
      p.expected_cost = expected_grain_steps(scene);
      p.warnings = scene.warnings;
    } catch (const SceneError& e) {
      if (refused++ == 0) first_error = locate_run_error(e.what(), sw, p);
    }
    sw.runs.push_back(std::move(p));
  }
  if (refused > 0) {
    if (refused > 1) first_error += fmt::format("\n  ({} of the sweep's {} runs are refused; the first is shown)", refused, total);
    throw SceneError(first_error);
  }
  return sw;
}

std::string read_sweep_text(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw SceneError(fmt::format("{}: cannot read sweep file: it is a folder", path));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(fmt::format("{}: cannot read sweep file: {}", path, std::strerror(errno)));
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw SceneError(fmt::format("{}: read error", path));
  return ss.str();
}

SweepFile load_sweep(const std::string& path) { return parse_sweep(read_sweep_text(path), path); }

}  // namespace gp::sweep
