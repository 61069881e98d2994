// Scene parsing: TOML text → validated Scene, with every error naming the
// file (and line), the key and the reason.
//
// Each key is declared once in the registry below with its type, default,
// docs and setter; parsing walks the TOML tree and dispatches leaves to it, so
// unknown keys, wrong types and out-of-range values are caught in one place.
#include "scene/scene.hpp"
#include "scene/text.hpp"
#include "scene/utf8.hpp"
#include "kinds/column_kind.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <type_traits>
#include <utility>
#include <cstring>
#include <cerrno>
#include <cctype>

#include <fmt/format.h>

#define TOML11_PRESERVE_COMMENTS_BY_DEFAULT 0
#include <toml.hpp>

namespace gp {

const char* method_name(Method m) {
  switch (m) {
    case Method::Verlet: return "verlet";
    case Method::Gear3: return "gear3";
    case Method::Yoshida4: return "yoshida4";
    case Method::DormandPrince: return "dopri5";
  }
  return "?";
}


namespace {

// Where a value came from, for messages: "scenes/x.toml:12" or "--set physics.n=1".
// Inside a list of tables, prefix names the entry ("inclusion[2]."), so an entry's key reads whole.
struct Origin {
  std::string where;
  std::string prefix;
};

[[noreturn]] void fail(const Origin& o, const std::string& key, const std::string& why) {
  throw SceneError(fmt::format("{}: key '{}{}': {}", o.where, o.prefix, key, why));
}

std::string show(const toml::value& v) {
  std::ostringstream ss;
  ss << v;
  return ss.str();
}

double as_number(const toml::value& v, const Origin& o, const std::string& key) {
  if (v.is_integer()) return double(v.as_integer());
  if (v.is_floating()) {
    double x = v.as_floating();
    if (!std::isfinite(x)) fail(o, key, fmt::format("must be a finite number (got {})", show(v)));
    return x;
  }
  fail(o, key, fmt::format("must be a number (got {} '{}')", toml::stringize(v.type()), show(v)));
}

long long as_int(const toml::value& v, const Origin& o, const std::string& key) {
  if (v.is_integer()) return v.as_integer();
  if (v.is_floating() && std::isfinite(v.as_floating()) && v.as_floating() == std::floor(v.as_floating()) &&
      std::fabs(v.as_floating()) < 9e15)
    return (long long)v.as_floating();
  fail(o, key, fmt::format("must be an integer (got {} '{}')", toml::stringize(v.type()), show(v)));
}

bool as_bool(const toml::value& v, const Origin& o, const std::string& key) {
  if (v.is_boolean()) return v.as_boolean();
  fail(o, key, fmt::format("must be true or false (got '{}')", show(v)));
}

std::string as_string(const toml::value& v, const Origin& o, const std::string& key) {
  if (v.is_string()) return v.as_string().str;
  fail(o, key, fmt::format("must be a string (got {} '{}')", toml::stringize(v.type()), show(v)));
}

std::vector<double> as_number_array(const toml::value& v, const Origin& o, const std::string& key) {
  if (!v.is_array()) fail(o, key, fmt::format("must be an array of numbers (got '{}')", show(v)));
  std::vector<double> out;
  for (const auto& e : v.as_array()) out.push_back(as_number(e, o, key));
  return out;
}

void require(bool ok, const Origin& o, const std::string& key, const std::string& why) {
  if (!ok) fail(o, key, why);
}

// One scene key, declared once: its name, type and doc, how a value is checked and stored (set),
// and how the stored value is written back as a TOML literal (get). The registry's defaults, the
// TOML of a scene (run.h5, checkpoints, sweeps) and `grainpulse keys` / `grainpulse scene` are
// all produced from these.
// T is what the key lives in: the Scene, or one entry of a list of tables (InclusionDef, SensorDef).
template <class T>
struct KeyDefOf {
  SceneKeyInfo info;
  std::function<void(T&, const toml::value&, const Origin&)> set;
  std::function<std::string(const T&)> get;
};
using KeyDef = KeyDefOf<Scene>;

// The field accessors below return a reference into the scene (entry) for set(); get() only reads
// through them, hence the const_cast in one place.
template <class T, class F>
decltype(auto) field_of(const F& field, const T& s) { return field(const_cast<T&>(s)); }

std::string number_literal(double x) { return fmt::format("{}", x); }
std::string list_literal(const std::vector<double>& xs) {
  std::string out = "[";
  for (std::size_t i = 0; i < xs.size(); ++i) out += (i ? ", " : "") + number_literal(xs[i]);
  return out + "]";
}

// Typed setter builders: each validates its range and names the rule broken.
using NumRule = std::function<std::string(double)>;  // "" = fine, else the reason

NumRule positive() {
  return [](double x) { return x > 0 ? "" : std::string("must be > 0"); };
}
NumRule non_negative() {
  return [](double x) { return x >= 0 ? "" : std::string("must be ≥ 0"); };
}
NumRule in_range(double lo, double hi) {
  return [lo, hi](double x) {
    return (x >= lo && x <= hi) ? std::string() : fmt::format("must be in [{}, {}]", lo, hi);
  };
}

template <class T = Scene, class F>
KeyDefOf<T> num(std::string key, std::string doc, NumRule rule, F field) {
  KeyDefOf<T> k{{key, "number", "", doc}, nullptr, nullptr};
  k.set = [key, rule, field](T& s, const toml::value& v, const Origin& o) {
    double x = as_number(v, o, key);
    if (rule) {
      std::string why = rule(x);
      if (!why.empty()) fail(o, key, fmt::format("{} (got {})", why, show(v)));
    }
    field(s) = x;
  };
  k.get = [field](const T& s) { return number_literal(field_of(field, s)); };
  return k;
}

template <class T = Scene, class F>
KeyDefOf<T> integer(std::string key, std::string doc, long long lo, long long hi, F field) {
  using Int = std::remove_reference_t<decltype(field(std::declval<T&>()))>;
  KeyDefOf<T> k{{key, "integer", "", doc}, nullptr, nullptr};
  k.set = [key, lo, hi, field](T& s, const toml::value& v, const Origin& o) {
    long long x = as_int(v, o, key);
    if (x < lo || x > hi) fail(o, key, fmt::format("must be in [{}, {}] (got {})", lo, hi, x));
    field(s) = Int(x);
  };
  k.get = [field](const T& s) { return fmt::format("{}", field_of(field, s)); };
  return k;
}

template <class T = Scene, class F>
KeyDefOf<T> boolean(std::string key, std::string doc, F field) {
  KeyDefOf<T> k{{key, "boolean", "", doc}, nullptr, nullptr};
  k.set = [key, field](T& s, const toml::value& v, const Origin& o) { field(s) = as_bool(v, o, key); };
  k.get = [field](const T& s) { return std::string(field_of(field, s) ? "true" : "false"); };
  return k;
}

// A number that may be left to a named default ("middle"): field is a std::optional<double>.
template <class T, class F>
KeyDefOf<T> number_or(std::string key, std::string doc, std::string word, NumRule rule, F field) {
  KeyDefOf<T> k{{key, "number or \"" + word + "\"", "", doc}, nullptr, nullptr};
  k.set = [key, word, rule, field](T& s, const toml::value& v, const Origin& o) {
    if (v.is_string()) {
      require(v.as_string().str == word, o, key, fmt::format("must be a number or \"{}\" (got '{}')", word, show(v)));
      field(s).reset();
      return;
    }
    const double x = as_number(v, o, key);
    if (std::string why = rule ? rule(x) : ""; !why.empty()) fail(o, key, fmt::format("{} (got {})", why, show(v)));
    field(s) = x;
  };
  k.get = [word, field](const T& s) {
    const std::optional<double>& x = field_of(field, s);
    return x ? number_literal(*x) : toml_string(word);
  };
  return k;
}

template <class F>
KeyDef string_key(std::string key, std::string doc, F field) {
  KeyDef k{{key, "string", "", doc}, nullptr, nullptr};
  k.set = [key, field](Scene& s, const toml::value& v, const Origin& o) { field(s) = as_string(v, o, key); };
  k.get = [field](const Scene& s) { return toml_string(field_of(field, s)); };
  return k;
}

template <class E, class F>
KeyDef choice(std::string key, std::string doc, std::vector<std::pair<std::string, E>> options, F field) {
  std::string names;
  for (auto& [n, e] : options) names += (names.empty() ? "" : "|") + n;
  KeyDef k{{key, "string (" + names + ")", "", doc}, nullptr, nullptr};
  k.set = [key, options, names, field](Scene& s, const toml::value& v, const Origin& o) {
    std::string x = as_string(v, o, key);
    for (auto& [n, e] : options)
      if (n == x) {
        field(s) = e;
        return;
      }
    fail(o, key, fmt::format("must be one of {} (got '{}')", names, x));
  };
  k.get = [key, options, field](const Scene& s) {
    for (auto& [n, e] : options)
      if (e == field_of(field, s)) return toml_string(n);
    throw std::logic_error(key + ": the scene holds a value no option names");
  };
  return k;
}

template <class F>
KeyDef number_list(std::string key, std::string doc, F field) {
  KeyDef k{{key, "array of numbers", "", doc}, nullptr, nullptr};
  k.set = [key, field](Scene& s, const toml::value& v, const Origin& o) {
    auto xs = as_number_array(v, o, key);
    for (double x : xs) require(x >= 0, o, key, fmt::format("entries must be ≥ 0 (got {})", x));
    field(s) = xs;
  };
  k.get = [field](const Scene& s) { return list_literal(field_of(field, s)); };
  return k;
}

// An old name kept so earlier scenes still run: it sets target's field, with a warning naming the
// new key. It has no get(): stored scenes and `grainpulse scene` carry the new key only.
KeyDef alias(const std::string& old_key, const KeyDef& target) {
  KeyDef k{{old_key, target.info.type, "", fmt::format("old name of {} (accepted, with a warning)", target.info.key)},
           nullptr, nullptr};
  k.set = [old_key, new_key = target.info.key, set = target.set](Scene& s, const toml::value& v, const Origin& o) {
    set(s, v, o);
    s.warnings.push_back(fmt::format("{}: {} is now {}; the old name still works", o.where, old_key, new_key));
  };
  return k;
}

// A key that is one of a few words or a pair of numbers ("run" | "frame" | [lo, hi]; "follow" |
// [top, bottom]): the forms are checked here, the pair's own rules by on_pair.
template <class Word, class Pair, class Get>
KeyDef word_or_pair(std::string key, std::vector<std::string> words, std::string pair, std::string doc, Word on_word,
                    Pair on_pair, Get get) {
  std::string names, quoted;
  for (std::size_t i = 0; i < words.size(); ++i) {
    names += (i ? "|" : "") + words[i];
    quoted += (i ? ", \"" : "\"") + words[i] + "\"";
  }
  const std::string forms = quoted + " or " + pair;
  KeyDef k{{key, "string (" + names + ") or " + pair, "", doc}, nullptr, get};
  k.set = [=](Scene& s, const toml::value& v, const Origin& o) {
    if (v.is_string()) {
      const std::string x = v.as_string().str;
      require(std::find(words.begin(), words.end(), x) != words.end(), o, key,
              fmt::format("must be {} (got '{}')", forms, x));
      return on_word(s, x);
    }
    if (!v.is_array()) fail(o, key, fmt::format("must be {} (got {} '{}')", forms, toml::stringize(v.type()), show(v)));
    const auto xs = as_number_array(v, o, key);
    require(xs.size() == 2, o, key, fmt::format("must be {} (got {})", pair, list_literal(xs)));
    on_pair(s, xs, o);
  };
  return k;
}

const std::vector<KeyDef>& registry() {
  static const std::vector<KeyDef> keys = [] {
    std::vector<KeyDef> k;
    // column
    {
      std::string doc;  // "1: 1D chain; 2: 2D triangular lattice" — from the kinds' registry
      for (const ColumnKind* kind : column_kinds())
        doc += fmt::format("{}{}: {}", doc.empty() ? "" : "; ", kind->dimension, kind->name);
      k.push_back(integer("column.dimension", doc, column_kinds().front()->dimension, column_kinds().back()->dimension,
                          [](Scene& s) -> int& { return s.column.dimension; }));
    }
    k.push_back(integer("column.grains", "1D: grains in the chain; 2D: rows H; 3D: layers H (each includes the fixed bottom)",
                        3, 2000000, [](Scene& s) -> int& { return s.column.grains; }));
    k.push_back(integer("column.width", "2D/3D: grains per row along x, W (≥ 3, periodic in x)", 1, 4096,
                        [](Scene& s) -> int& { return s.column.width; }));
    k.push_back(integer("column.breadth", "3D: rows of grains along y per layer, B (even, ≥ 4, periodic in y; the box is W r_c × B (√3/2) r_c)", 1, 4096,
                        [](Scene& s) -> int& { return s.column.breadth; }));
    k.push_back(choice<Stacking>("column.stacking", "3D: how the triangular layers stack (fcc = ABC, hcp = ABAB)",
                                 {{"fcc", Stacking::Fcc}, {"hcp", Stacking::Hcp}},
                                 [](Scene& s) -> Stacking& { return s.column.stacking; }));
    // physics
    k.push_back(num("physics.n", "exponent of V(δ) = a δ^n, 2 ≤ n ≤ 64 (2.5 Hertz spheres, 3 cones)",
                    [](double x) { return (x >= 2 && x <= 64) ? "" : std::string("must be in [2, 64]"); },
                    [](Scene& s) -> double& { return s.physics.n; }));
    k.push_back(num("physics.a", "prefactor a of V(δ) = a δ^n (> 0); must keep the bottom overlap (m g N/(a n))^(1/(n−1)) below r_c/2", positive(),
                    [](Scene& s) -> double& { return s.physics.a; }));
    k.push_back(num("physics.g", "gravity (≥ 0)", non_negative(), [](Scene& s) -> double& { return s.physics.g; }));
    k.push_back(num("physics.mass", "mass of a pristine grain (> 0)", positive(),
                    [](Scene& s) -> double& { return s.physics.mass; }));
    // impulse
    k.push_back(num("impulse.velocity", "downward speed of the top grain/row at t = 0 (weak ≪ 0.1, strong ≥ 0.1)",
                    [](double x) { return (x > 0 && x <= 1e3) ? "" : std::string("must be in (0, 1000]"); },
                    [](Scene& s) -> double& { return s.impulse.velocity; }));
    k.push_back(num("impulse.sideways_noise", "2D: random sideways displacement in [−x, x] given to every free grain at t = 0 (probes the lattice's "
                    "marginal stability; seed defects.seed)",
                    in_range(0, 1e-3), [](Scene& s) -> double& { return s.impulse.sideways_noise; }));
    // integrator
    k.push_back(choice<Method>("integrator.method", "velocity Verlet (symplectic, 2nd order), the paper's Gear predictor–corrector, "
                               "Yoshida's 4th-order symplectic composition, or adaptive Dormand–Prince 5(4) (1D/2D)",
                               {{"verlet", Method::Verlet},
                                {"gear3", Method::Gear3},
                                {"yoshida4", Method::Yoshida4},
                                {"dopri5", Method::DormandPrince}},
                               [](Scene& s) -> Method& { return s.integrator.method; }));
    {
      KeyDef d{{"integrator.dt", "number or \"auto\"", "",
                "time step; \"auto\" = the largest dt at which the fastest mode's error per radian is ≤ integrator.tolerance, "
                "from the stiffest contact (static and inside the impulse)"},
               nullptr, nullptr};
      d.get = [](const Scene& s) { return s.integrator.dt ? number_literal(*s.integrator.dt) : toml_string("auto"); };
      d.set = [](Scene& s, const toml::value& v, const Origin& o) {
        const std::string key = "integrator.dt";
        if (v.is_string()) {
          require(v.as_string().str == "auto", o, key, fmt::format("must be a number > 0 or \"auto\" (got '{}')", show(v)));
          s.integrator.dt.reset();
          return;
        }
        double x = as_number(v, o, key);
        require(x > 0, o, key, fmt::format("must be > 0 or \"auto\" (got {})", x));
        s.integrator.dt = x;
      };
      k.push_back(d);
    }
    k.push_back(num("integrator.tolerance", "auto dt: bound on the fastest mode's error per radian, |λ − e^(iωdt)|/(ωdt) (Verlet: (ω_max dt)²/24); "
                    "dopri5: local error per substep / v_impact",
                    in_range(1e-12, 0.1),
                    [](Scene& s) -> double& { return s.integrator.tolerance; }));
    k.push_back(choice<bool>("integrator.gear_start", "gear3 start: \"jerk\" computes b = da/dt at t = 0; \"zero\" starts from b = 0 (textbook, "
                             "which leaves an O(dt²) error after the kick)",
                             {{"jerk", false}, {"zero", true}},
                             [](Scene& s) -> bool& { return s.integrator.gear_zero_start; }));
    // run
    {
      KeyDef d{{"run.until_depth", "number or \"auto\"", "",
                fmt::format("stop when the pulse front reaches this depth (grains/rows/layers); \"auto\" = {:g} × column.grains "
                            "(rounded down), so a column you shorten or deepen keeps a reachable end; a depth beyond the column is refused",
                            kAutoUntilDepthFraction)},
               nullptr, nullptr};
      d.get = [](const Scene& s) { return s.run.until_depth_auto ? toml_string("auto") : number_literal(s.run.until_depth); };
      d.set = [](Scene& s, const toml::value& v, const Origin& o) {
        const std::string key = "run.until_depth";
        if (v.is_string()) {
          require(v.as_string().str == "auto", o, key, fmt::format("must be a number > 0 or \"auto\" (got '{}')", show(v)));
          s.run.until_depth_auto = true;
          return;
        }
        double x = as_number(v, o, key);
        require(x > 0, o, key, fmt::format("must be > 0 or \"auto\" (got {})", x));
        s.run.until_depth = x;
        s.run.until_depth_auto = false;
      };
      k.push_back(d);
    }
    k.push_back(num("run.max_time", "stop at this simulation time", positive(),
                    [](Scene& s) -> double& { return s.run.max_time; }));
    k.push_back(integer("run.sample_every", "front sampling interval in steps; 0 = auto (the front moves ≤ 0.2 rows per sample)", 0, 1000000,
                        [](Scene& s) -> int& { return s.run.sample_every; }));
    k.push_back(boolean("run.active_region", "integrate only the region the disturbance has reached (bitwise identical result)",
                        [](Scene& s) -> bool& { return s.run.active_region; }));
    k.push_back(num("run.energy_every", "time between energy samples (0 = auto, ~400 per run)", non_negative(),
                    [](Scene& s) -> double& { return s.run.energy_every; }));
    k.push_back(num("run.checkpoint_every", "time between checkpoints in run.h5 (0 = none)", non_negative(),
                    [](Scene& s) -> double& { return s.run.checkpoint_every; }));
    k.push_back(integer("run.threads", "threads per step (bit-identical results for any count; small columns stay on one)",
                        1, 256, [](Scene& s) -> int& { return s.run.threads; }));
    // analysis
    k.push_back(num("analysis.fit_from", "lower depth of the log–log fit of c(z)", positive(),
                    [](Scene& s) -> double& { return s.analysis.fit_from; }));
    k.push_back(num("analysis.fit_to", "upper depth of the log–log fit of c(z)", positive(),
                    [](Scene& s) -> double& { return s.analysis.fit_to; }));
    k.push_back(num("analysis.window", "c(z) = median secant slope of front depth vs time inside z·(1 ± window)",
                    in_range(0.005, 0.5), [](Scene& s) -> double& { return s.analysis.window; }));
    k.push_back(integer("analysis.track_window", "the front is searched this many rows ahead of the last front and at most 16 behind it, so grains left rattling "
                        "behind the pulse (near voids, at the surface) cannot capture it (0 = whole column)",
                        0, 1000000, [](Scene& s) -> int& { return s.analysis.track_window; }));
    k.push_back(number_list("analysis.spectra_depths", "record the vertical velocity of the grain (1D) or row/layer (2D/3D) at these depths for power spectra, e.g. [100, 200, 400]; "
                            "summary.json `spectra` gives per depth ω0 and 2ω0 (1D pristine), the frequencies holding 90 / 99 % of the "
                            "pulse's power and its fraction above 2ω0, and the same for the wake after it; nothing is recorded when empty",
                            [](Scene& s) -> std::vector<double>& { return s.analysis.spectra_depths; }));
    k.push_back(number_list("analysis.ke_profile_times", "store kinetic energy per grain vs depth (mean over each row/layer) at these times (Fig. 2): summary.json "
                            "`ke_profiles[].ke_by_depth`, index = depth",
                            [](Scene& s) -> std::vector<double>& { return s.analysis.ke_profile_times; }));
    // render
    k.push_back(string_key("render.movie", "movie to write: .mp4, .mkv or .mov, H.264 (\"\" = none; relative paths: in the output folder)",
                           [](Scene& s) -> std::string& { return s.render.movie; }));
    k.push_back(string_key("render.frames", "folder for PNG frames (\"\" = none; relative paths: in the output folder)",
                           [](Scene& s) -> std::string& { return s.render.frames; }));
    k.push_back(num("render.fps", "movie frame rate", in_range(1, 240), [](Scene& s) -> double& { return s.render.fps; }));
    {
      KeyDef d{{"render.size", "[width, height]", "", "frame size in pixels"}, nullptr, nullptr};
      d.get = [](const Scene& s) { return fmt::format("[{}, {}]", s.render.width, s.render.height); };
      d.set = [](Scene& s, const toml::value& v, const Origin& o) {
        const std::string key = "render.size";
        auto xs = as_number_array(v, o, key);
        require(xs.size() == 2, o, key, fmt::format("must be [width, height] (got '{}')", show(v)));
        for (double x : xs)
          require(x >= 16 && x <= 8192 && x == std::floor(x), o, key,
                  fmt::format("width and height must be integers in [16, 8192] (got '{}')", show(v)));
        s.render.width = int(xs[0]);
        s.render.height = int(xs[1]);
      };
      k.push_back(d);
    }
    {
      std::vector<std::pair<std::string, Colouring>> colourings;
      for (const auto& c : kColourings) colourings.emplace_back(c.key, c.mode);
      k.push_back(choice<Colouring>("render.colour", "what colours the picture",
                                    colourings, [](Scene& s) -> Colouring& { return s.render.colour; }));
    }
    k.push_back(word_or_pair(
        "render.colour_range", {"run", "frame"}, "[lo, hi]",
        "colour scale: \"run\" one for the whole run (kinetic: topped by the injected energy), \"frame\" each frame "
        "its own, [lo, hi] fixed",
        [](Scene& s, const std::string& x) {
          s.render.colour_range = {x == "run" ? ColourRangeKind::Run : ColourRangeKind::Frame, 0, 0};
        },
        [](Scene& s, const std::vector<double>& xs, const Origin& o) {
          require(xs[0] < xs[1], o, "render.colour_range", fmt::format("needs lo < hi (got {})", list_literal(xs)));
          s.render.colour_range = {ColourRangeKind::Fixed, xs[0], xs[1]};
        },
        [](const Scene& s) {
          const ColourRange& r = s.render.colour_range;
          if (r.kind == ColourRangeKind::Fixed) return list_literal({r.lo, r.hi});
          return toml_string(r.kind == ColourRangeKind::Run ? "run" : "frame");
        }));
    {
      std::vector<std::pair<std::string, std::optional<ColourMapId>>> maps = {{"auto", std::nullopt}};
      for (const auto& m : kColourMaps) maps.emplace_back(m.key, m.map);
      k.push_back(choice<std::optional<ColourMapId>>(
          "render.colour_map",
          "colour map; \"auto\" is the colouring's own (kinetic viridis, force_total inferno, force_dynamic diverging)",
          maps, [](Scene& s) -> std::optional<ColourMapId>& { return s.render.colour_map; }));
    }
    k.push_back(num("render.every", "simulation time between frames (0 = auto, 300 frames per run; render.frame_count wins)",
                    non_negative(), [](Scene& s) -> double& { return s.render.every; }));
    k.push_back(integer("render.frame_count",
                        "exactly this many frames, evenly spaced from the first state to the last (0 = off: render.every "
                        "decides); wins over render.every",
                        0, 10000000, [](Scene& s) -> int& { return s.render.frame_count; }));
    k.push_back(integer("render.window_rows", "rows shown by the camera that follows the front", 4, 100000,
                        [](Scene& s) -> int& { return s.render.window_rows; }));
    k.push_back(word_or_pair(
        "render.camera", {"follow"}, "[top, bottom]",
        "the window's rows: \"follow\" window_rows rows following the front, [top, bottom] exactly those depths (rows "
        "below the surface, inclusive), fixed",
        [](Scene& s, const std::string&) { s.render.camera = {}; },
        [](Scene& s, const std::vector<double>& xs, const Origin& o) {
          const std::string key = "render.camera";
          for (double x : xs)
            require(x >= 0 && x == std::floor(x) && x <= 2e6, o, key,
                    fmt::format("depths must be whole rows ≥ 0 (got {})", list_literal(xs)));
          require(xs[0] < xs[1], o, key, fmt::format("needs top < bottom, the surface being depth 0 (got {})", list_literal(xs)));
          s.render.camera = {false, int(xs[0]), int(xs[1])};
        },
        [](const Scene& s) {
          const CameraDef& c = s.render.camera;
          return c.follow ? toml_string("follow") : fmt::format("[{}, {}]", c.top, c.bottom);
        }));
    k.push_back(num("render.zoom", "the close-up shows the window's rows / zoom, around the front (0 = auto: 1/5, 8…40 rows)",
                    [](double x) { return (x == 0 || (x >= 1.5 && x <= 1000)) ? "" : std::string("must be 0 (auto) or in [1.5, 1000]"); },
                    [](Scene& s) -> double& { return s.render.zoom; }));
    {
      std::string names, docs;
      for (const auto& p : kPanels) {
        names += (names.empty() ? "" : "|") + std::string(p.key);
        docs += fmt::format("{}{}: {}", docs.empty() ? "" : "; ", p.key, p.what);
      }
      KeyDef d{{"render.panels", "array of strings (" + names + ")", "",
                "what a frame shows, left to right in this order whatever the list's (\"window\" always): " + docs},
               nullptr, nullptr};
      d.get = [](const Scene& s) {
        std::string out;
        for (const auto& p : kPanels)
          if (s.render.panels.has(p.panel)) out += (out.empty() ? "" : ", ") + toml_string(p.key);
        return "[" + out + "]";
      };
      d.set = [names](Scene& s, const toml::value& v, const Origin& o) {
        const std::string key = "render.panels";
        if (!v.is_array()) fail(o, key, fmt::format("must be an array of panel names, {} (got '{}')", names, show(v)));
        PanelSet set;
        for (const auto& e : v.as_array()) {
          const std::string x = as_string(e, o, key);
          const PanelInfo* found = nullptr;
          for (const auto& p : kPanels)
            if (x == p.key) found = &p;
          if (!found) fail(o, key, fmt::format("'{}' is not a panel (panels: {})", x, names));
          require(!set.has(found->panel), o, key, fmt::format("'{}' is listed twice", x));
          set = set.with(found->panel);
        }
        require(set.has(Panel::Window), o, key,
                fmt::format("must include \"window\": the other panels mark its rows (got '{}')", show(v)));
        s.render.panels = set;
      };
      k.push_back(d);
    }
    {
      std::vector<std::pair<std::string, std::string>> presets;
      for (const char* p : {"ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow", "slower", "veryslow"})
        presets.emplace_back(p, p);
      k.push_back(choice<std::string>("render.x264_preset", "movie encoder speed: ultrafast draws level with the stepper; slower presets make smaller files",
                                      presets, [](Scene& s) -> std::string& { return s.render.x264_preset; }));
    }
    k.push_back(integer("render.crf", "movie quality (x264 constant rate factor): 0 lossless … 51 worst", 0, 51,
                        [](Scene& s) -> int& { return s.render.crf; }));
    // store: what run.h5 keeps besides the observables
    const KeyDef snapshots = boolean("store.snapshots", "store position/velocity snapshots in run.h5 (what `grainpulse render` and `export` read; "
                                     "render.snapshots, its old name, is still accepted)",
                                     [](Scene& s) -> bool& { return s.store.snapshots; });
    k.push_back(snapshots);
    k.push_back(num("store.every", "simulation time between snapshots (0 = the frame interval: render.every, or auto ~300 per run)",
                    non_negative(), [](Scene& s) -> double& { return s.store.every; }));
    k.push_back(boolean("store.contact_forces", "with each snapshot, every contact's force (needs store.snapshots)",
                        [](Scene& s) -> bool& { return s.store.contact_forces; }));
    k.push_back(boolean("store.kinetic_energy", "with each snapshot, every grain's kinetic energy (needs store.snapshots)",
                        [](Scene& s) -> bool& { return s.store.kinetic_energy; }));
    k.push_back(boolean("store.sensors", "the [[sensor]] traces in run.h5 (/observables/sensor_k; when the scene has sensors)",
                        [](Scene& s) -> bool& { return s.store.sensors; }));
    k.push_back(alias("render.snapshots", snapshots));  // its name until [store] came
    // defects
    k.push_back(num("defects.void_fraction", "2D/3D: fraction ε ≤ 0.125 of the free grains removed, one per block of 1/(εW) rows at a random site; at most one "
                    "void per 8 grains of a row, never two touching, none in the top 3 rows; the column is then relaxed with a decaying "
                    "damping F = −b(t) v, and refused with the relaxation report when it cannot hold the voids", in_range(0, 0.125),
                    [](Scene& s) -> double& { return s.defects.void_fraction; }));
    k.push_back(integer("defects.void_every_rows", "2D/3D: one void every i rows (layers) instead of void_fraction (ε = 1/(iW)); 0 = off; ε above 0.125 is refused", 0,
                        1000000, [](Scene& s) -> int& { return s.defects.void_every_rows; }));
    k.push_back(integer("defects.seed", "random seed for the void sites and the mass defects (same seed, same column everywhere)", 0, (1LL << 62),
                        [](Scene& s) -> std::uint64_t& { return s.defects.seed; }));
    k.push_back(num("defects.mass_fraction", "fraction of the free grains replaced by grains of the same size and mass mass_ratio·m (1D: exact ground "
                    "state; 2D/3D: relaxed); the run reports m̄ and c0 uses it (Eq. 18)", in_range(0, 1),
                    [](Scene& s) -> double& { return s.defects.mass_fraction; }));
    k.push_back(num("defects.mass_ratio", "mass of a defect grain over the pristine mass (any ratio, bimodal)", in_range(1e-6, 1e6),
                    [](Scene& s) -> double& { return s.defects.mass_ratio; }));
    // Every default is what Scene{} holds: scene.hpp's member initialisers are the one place defaults live.
    const Scene defaults;
    for (auto& key : k)
      if (key.get) key.info.default_value = key.get(defaults);
    return k;
  }();
  return keys;
}

// ---- Lists of tables ([[inclusion]], [[sensor]]): each entry's keys declared once (KeyDefOf<entry>), the
// list itself once below. Messages and --set count entries from 1, as they stand in the file:
// "scene.toml: key 'inclusion[2].depth': …", --set inclusion[2].depth=300 (index = count + 1 adds one).
struct ListDef {
  std::string name, doc;
  std::vector<SceneKeyInfo> infos;  // key "depth", default that of a fresh entry
  std::function<std::size_t(const Scene&)> size;
  std::function<void(Scene&)> append;
  // false: no such key in an entry.
  std::function<bool(Scene&, std::size_t, const std::string&, const toml::value&, const Origin&)> set;
  std::function<std::string(const Scene&, std::size_t, bool with_docs)> entry_toml;
};

template <class T>
ListDef make_list(std::string name, std::string doc, std::vector<T> Scene::*member, std::vector<KeyDefOf<T>> keys) {
  const T fresh{};
  for (auto& k : keys) k.info.default_value = k.get(fresh);
  ListDef l;
  l.name = name, l.doc = doc;
  for (const auto& k : keys) l.infos.push_back(k.info);
  l.size = [member](const Scene& s) { return (s.*member).size(); };
  l.append = [member](Scene& s) { (s.*member).emplace_back(); };
  l.set = [member, keys](Scene& s, std::size_t i, const std::string& key, const toml::value& v, const Origin& o) {
    for (const auto& k : keys)
      if (k.info.key == key) return k.set((s.*member)[i], v, o), true;
    return false;
  };
  l.entry_toml = [member, keys](const Scene& s, std::size_t i, bool with_docs) {
    std::string t;
    for (const auto& k : keys) {
      if (with_docs) t += fmt::format("# {} ({}; default {})\n", k.info.doc, k.info.type, k.info.default_value);
      t += fmt::format("{} = {}\n", k.info.key, k.get((s.*member)[i]));
    }
    return t;
  };
  return l;
}

NumRule at_least(double lo) {
  return [lo](double x) { return x >= lo ? std::string() : fmt::format("must be ≥ {}", lo); };
}

const std::vector<ListDef>& lists() {
  static const std::vector<ListDef> all = [] {
    std::vector<ListDef> v;
    using I = InclusionDef;
    v.push_back(make_list<I>(
        "inclusion", "a buried object: the grains within radius of its centre, heavier, lighter or removed", &Scene::inclusions,
        {num<I>("depth", "its centre, in grains/rows/layers below the surface (its top clear of the top 3)", at_least(0),
                [](I& e) -> double& { return e.depth; }),
         integer<I>("radius", "in grains: 1D the grains depth ± radius, 2D/3D those within radius r_c (0 = one grain)", 0,
                    100000, [](I& e) -> int& { return e.radius; }),
         number_or<I>("x", "2D/3D: its centre across the column, in r_c from the box's edge", "middle", at_least(0),
                      [](I& e) -> std::optional<double>& { return e.x; }),
         number_or<I>("y", "3D: its centre along y, in r_c from the box's edge", "middle", at_least(0),
                      [](I& e) -> std::optional<double>& { return e.y; }),
         num<I>("mass_ratio", "mass of its grains / physics.mass", in_range(1e-6, 1e6),
                [](I& e) -> double& { return e.mass_ratio; }),
         num<I>("stiffness_ratio", "multiplier on physics.a inside it (only 1 so far: needs per-contact prefactors in the step kernels)",
                in_range(1e-6, 1e6), [](I& e) -> double& { return e.stiffness_ratio; }),
         boolean<I>("void", "2D/3D: a cavity, its grains removed (mass_ratio then unused)",
                    [](I& e) -> bool& { return e.is_void; })}));
    using S = SensorDef;
    v.push_back(make_list<S>(
        "sensor", "a sensor: mean vertical velocity and dynamic contact force of width grains of one row, in run.h5",
        &Scene::sensors,
        {num<S>("depth", "its row, in grains/rows/layers below the surface (0 = the top)", at_least(0),
                [](S& e) -> double& { return e.depth; }),
         number_or<S>("x", "2D/3D: its centre across the column, in r_c from the box's edge", "middle", at_least(0),
                      [](S& e) -> std::optional<double>& { return e.x; }),
         number_or<S>("y", "3D: its centre along y, in r_c from the box's edge", "middle", at_least(0),
                      [](S& e) -> std::optional<double>& { return e.y; }),
         integer<S>("width", "grains averaged, nearest the centre (0 = the whole row)", 0, 1 << 24,
                    [](S& e) -> int& { return e.width; })}));
    return v;
  }();
  return all;
}

const ListDef* find_list(const std::string& name) {
  for (const auto& l : lists())
    if (l.name == name) return &l;
  return nullptr;
}

// One value for entry i (0-based) of a list; unknown keys get the entry's "did you mean".
void set_list_key(Scene& s, const ListDef& l, std::size_t i, const std::string& key, const toml::value& v, Origin o) {
  o.prefix = fmt::format("{}[{}].", l.name, i + 1);
  if (l.set(s, i, key, v, o)) return;
  std::string best;
  std::size_t best_d = 1000;
  for (const auto& k : l.infos)
    if (std::size_t d = edit_distance(key, k.key); d < best_d) best_d = d, best = k.key;
  fail(o, key, fmt::format("unknown key{}; an [[{}]] takes {}", best_d <= 3 ? fmt::format(" (did you mean '{}'?)", best) : "",
                           l.name, [&] {
                             std::string names;
                             for (const auto& k : l.infos) names += (names.empty() ? "" : ", ") + k.key;
                             return names;
                           }()));
}

const KeyDef* find_key(const std::string& key) {
  for (const auto& k : registry())
    if (k.info.key == key) return &k;
  return nullptr;
}

std::string did_you_mean(const std::string& key) {
  std::string best;
  std::size_t best_d = 1000;
  for (const auto& k : registry()) {
    std::size_t d = edit_distance(key, k.info.key);
    // Also match on the last component ("n" → "physics.n").
    auto dot = k.info.key.rfind('.');
    if (dot != std::string::npos && key == k.info.key.substr(dot + 1)) d = 1;
    if (d < best_d) best_d = d, best = k.info.key;
  }
  return best_d <= std::max<std::size_t>(3, key.size() / 3) ? fmt::format(" (did you mean '{}'?)", best) : "";
}

std::string origin_of(const std::string& file, const toml::value& v) {
  auto loc = v.location();
  if (loc.line() > 0) return fmt::format("{}:{}", file, loc.line());
  return file;
}

void apply_table(Scene& s, const toml::value& table, const std::string& prefix, const std::string& file) {
  for (const auto& [name, v] : table.as_table()) {
    std::string key = prefix.empty() ? name : prefix + "." + name;
    if (const ListDef* l = prefix.empty() ? find_list(name) : nullptr) {
      Origin o{origin_of(file, v)};
      if (!v.is_array()) fail(o, key, fmt::format("must be a list of tables: write each entry as [[{}]]", name));
      for (const auto& entry : v.as_array()) {
        Origin at{origin_of(file, entry)};
        if (!entry.is_table()) fail(at, key, fmt::format("each entry must be a table: write it as [[{}]]", name));
        const std::size_t i = l->size(s);
        l->append(s);
        for (const auto& [field, x] : entry.as_table()) set_list_key(s, *l, i, field, x, Origin{origin_of(file, x)});
      }
      continue;
    }
    if (v.is_table()) {
      apply_table(s, v, key, file);
      continue;
    }
    const KeyDef* def = find_key(key);
    Origin o{origin_of(file, v)};
    if (!def) fail(o, key, "unknown key" + did_you_mean(key) + "; `grainpulse keys` lists them all");
    def->set(s, v, o);
  }
}

// Parses the right-hand side of --set as a TOML value; a bare word is a string.
toml::value parse_override_value(const std::string& text, const std::string& where) {
  std::istringstream ss("v = " + text);
  try {
    auto t = toml::parse(ss, where);
    return toml::find(t, "v");
  } catch (const std::exception&) {
    return toml::value(text);
  }
}

// Overlaps at or beyond this fraction of r_c are accepted with a warning (refused at 0.5).
constexpr double kOverlapWarning = 0.1;

// Voids are placed "semirandomly", one grain removed every i rows. A row holds
// at most one void per 8 of its grains (i ≥ 1 up to W = 15, i ≥ 1/2 from W = 16):
// no row more holed than at the study's densest case, ε = 1/8 at W = 8, so wide
// columns reach the same ε = 12.5 %. And the rows must be enough for one void.
void validate_void_density(const Scene& s, const Origin& o) {
  const auto& c = s.column;
  const int free_rows = c.grains - 1;  // the bottom row is fixed
  const int per_layer = column_kind(c.dimension).grains_per_layer(c);
  if (s.defects.void_fraction > 0) {
    const int per_row = std::max(1, per_layer / 8);
    const double most = double(per_row) / per_layer;
    require(s.defects.void_fraction <= most, o, "defects.void_fraction",
            fmt::format("{} is more than a column of {} grains per row holds: {} void{} per row at most (one per 8 "
                        "grains), ε ≤ {:.4g}",
                        s.defects.void_fraction, per_layer, per_row, per_row > 1 ? "s" : "", most));
    require(s.defects.void_fraction * per_layer * free_rows >= 1.0, o, "defects.void_fraction",
            fmt::format("{} of {} free grains is less than one void; raise it or column.grains", s.defects.void_fraction,
                        per_layer * free_rows));
  }
  if (s.defects.void_every_rows > 0) {
    require(s.defects.void_every_rows <= free_rows, o, "defects.void_every_rows",
            fmt::format("one void every {} rows places none in a column of {} free rows", s.defects.void_every_rows,
                        free_rows));
    // The same bound as defects.void_fraction: the study (and the relaxation) covers ε ≤ 12.5 %.
    const double eps = 1.0 / (double(s.defects.void_every_rows) * per_layer);
    require(eps <= 0.125, o, "defects.void_every_rows",
            fmt::format("one void every {} rows of a column of {} grains per row is ε = {:.4g}, above the 0.125 the "
                        "study covers; use at least {} rows",
                        s.defects.void_every_rows, per_layer, eps, int(std::ceil(8.0 / per_layer))));
  }
}

// The movie's container follows its extension (mp4_encoder.cpp asks libavformat for the muxer);
// only those whose muxer takes H.264 are accepted, and nothing else reaches the first step.
void validate_movie_container(const std::string& movie, const Origin& o) {
  std::string ext = std::filesystem::path(movie).extension().string(), accepted;
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  for (const char* e : kMovieExtensions) {
    if (ext == e) return;
    accepted += (accepted.empty() ? "" : ", ") + std::string(e);
  }
  fail(o, "render.movie",
       fmt::format("'{}': {} is not a movie container grainpulse writes (H.264 goes into {})", movie,
                   ext.empty() ? "no extension" : "'" + ext + "'", accepted));
}

// Camera rows inside the column; frame count against render.every; many frames warned.
void validate_frames(Scene& s, const Origin& o) {
  const RenderDef& r = s.render;
  if (!r.camera.follow)
    require(r.camera.bottom <= s.column.grains - 1, o, "render.camera",
            fmt::format("[{}, {}] reaches below the column's deepest row ({} = column.grains − 1)", r.camera.top,
                        r.camera.bottom, s.column.grains - 1));
  if (r.frame_count > 0 && r.every > 0)
    s.warnings.push_back(fmt::format("{}: render.every: ignored, render.frame_count = {} sets the frames", s.source_name,
                                     r.frame_count));
  if (r.frame_count > kManyFrames)
    s.warnings.push_back(fmt::format("{}: render.frame_count: {} frames is a lot (over {}: long to draw, large to store); "
                                     "honoured as given",
                                     s.source_name, r.frame_count, kManyFrames));
}

// What the scene alone decides about its inclusions and sensors; which grains an inclusion takes (and so
// whether two overlap, or one reaches the surface rows or the bottom) the builder checks on the column
// (builder/inclusions.hpp).
void validate_lists(const Scene& s, const ColumnKind& kind) {
  const ColumnDef& c = s.column;
  const double box_x = c.dimension >= 2 ? c.width : 1.0, box_y = c.dimension >= 3 ? c.breadth * std::sqrt(3.0) / 2.0 : 1.0;
  for (std::size_t i = 0; i < s.inclusions.size(); ++i) {
    const InclusionDef& e = s.inclusions[i];
    const Origin o{s.source_name, fmt::format("inclusion[{}].", i + 1)};
    require(kind.build_with_defects != nullptr, o, "depth",
            fmt::format("a {} is built pristine only so far: inclusions need its defect builder", kind.name));
    require(e.depth == std::floor(e.depth), o, "depth", fmt::format("must be a whole number of {}s (got {})", kind.layer, e.depth));
    require(e.depth - e.radius >= kInclusionFreeSurfaceRows, o, "depth",
            fmt::format("{} − radius {} = {} touches the surface rows: the top {} {}s stay pristine (they start the "
                        "incident pulse); bury it deeper",
                        e.depth, e.radius, e.depth - e.radius, kInclusionFreeSurfaceRows, kind.layer));
    require(e.depth + e.radius <= c.grains - 2, o, "depth",
            fmt::format("{} + radius {} reaches below the column's deepest free {} (depth {} = column.grains − 2)", e.depth,
                        e.radius, kind.layer, c.grains - 2));
    require(!e.x || *e.x < box_x, o, "x", fmt::format("{} is outside the column, which is {} r_c wide", e.x.value_or(0), box_x));
    require(!e.y || *e.y < box_y, o, "y", fmt::format("{} is outside the column, which is {:.4g} r_c long in y", e.y.value_or(0), box_y));
    require(!e.is_void || kind.holds_voids, o, "void",
            fmt::format("a {} holds no cavity (the grains above would fall); use a lattice (column.dimension ≥ 2)", kind.name));
    // One force law for every contact so far: the step kernels carry a and n once (model/force_law.hpp).
    require(e.stiffness_ratio == 1.0, o, "stiffness_ratio",
            fmt::format("only 1 so far (got {}): a stiffer or softer inclusion needs per-contact prefactors in the step "
                        "kernels, which grainpulse does not have yet; use mass_ratio (the impedance √(K m) changes "
                        "the same way through m)",
                        e.stiffness_ratio));
  }
  const int per_layer = kind.grains_per_layer(c);
  for (std::size_t i = 0; i < s.sensors.size(); ++i) {
    const SensorDef& e = s.sensors[i];
    const Origin o{s.source_name, fmt::format("sensor[{}].", i + 1)};
    require(e.depth == std::floor(e.depth) && e.depth <= c.grains - 1, o, "depth",
            fmt::format("must be a whole depth from 0 to column.grains − 1 = {} (got {})", c.grains - 1, e.depth));
    require(e.width <= per_layer, o, "width",
            fmt::format("{} is more grains than a {} holds ({})", e.width, kind.layer, per_layer));
    require(!e.x || *e.x < box_x, o, "x", fmt::format("{} is outside the column, which is {} r_c wide", e.x.value_or(0), box_x));
    require(!e.y || *e.y < box_y, o, "y", fmt::format("{} is outside the column, which is {:.4g} r_c long in y", e.y.value_or(0), box_y));
  }
}

void validate(Scene& s) {
  Origin o{s.source_name};
  auto& c = s.column;
  const ColumnKind* kind_ptr = nullptr;
  try {
    kind_ptr = &column_kind(c.dimension);
  } catch (const std::invalid_argument& e) {
    require(false, o, "column.dimension", fmt::format("{} is not a kind of column (known: {})", c.dimension, known_dimensions()));
  }
  const ColumnKind& kind = *kind_ptr;
  if (kind.check_shape)
    if (auto problem = kind.check_shape(c)) require(false, o, problem->key, problem->reason);
  if (!kind.build_with_defects && (s.defects.void_fraction > 0 || s.defects.void_every_rows > 0 || s.defects.mass_fraction > 0))
    require(false, o, s.defects.mass_fraction > 0 ? "defects.mass_fraction" : "defects.void_fraction",
            fmt::format("a {} is built pristine only so far: its defects need the damped relaxation, which "
                        "handles 1D and 2D columns",
                        kind.name));
  if (!kind.steps_with(s.integrator.method))
    require(false, o, "integrator.method",
            fmt::format("a {} steps with {} (got {})", kind.name, kind.methods, method_name(s.integrator.method)));
  if (!kind.drawn && (!s.render.movie.empty() || !s.render.frames.empty()))
    require(false, o, s.render.movie.empty() ? "render.frames" : "render.movie",
            fmt::format("a {} is not drawn yet; leave render.movie and render.frames empty (run.h5 holds its state)", kind.name));
  if (s.run.until_depth_auto) s.run.until_depth = std::floor(kAutoUntilDepthFraction * c.grains);
  require(s.run.until_depth <= c.grains - 1, o, "run.until_depth",
          fmt::format("is deeper than the column ({} > {} = column.grains − 1)", s.run.until_depth, c.grains - 1));
  require(s.analysis.fit_from < s.analysis.fit_to, o, "analysis.fit_from",
          fmt::format("must be below analysis.fit_to ({} ≥ {})", s.analysis.fit_from, s.analysis.fit_to));
  double dmax = compaction_limit_overlap(s);
  require(dmax < 0.5, o, "physics.a",
          fmt::format("compaction beyond r_c/2: the bottom contact's overlap would be {:.3g} ≥ 0.5{} "
                      "(δ_max = (m̄ g N / (a n))^(1/(n−1)), m̄ the mean grain mass); raise physics.a or lower column.grains{}",
                      dmax,
                      std::isinf(kind.max_load(s.physics.law()))
                          ? ""
                          : fmt::format(" ({}: the bonds below a grain carry a n δ^(n−1) cos θ each; inf = the layers "
                                        "flatten, no ground state)",
                                        kind.name),
                      s.defects.mass_fraction > 0 && s.defects.mass_ratio > 1 ? " (or defects.mass_ratio)" : ""));
  // Peak overlap of the first collision: ½ m v² = a δ^n against the (nearly free) grain below.
  double dimp = std::pow(s.physics.mass * s.impulse.velocity * s.impulse.velocity / (2 * s.physics.a), 1.0 / s.physics.n);
  require(dimp + dmax < 0.5, o, "impulse.velocity",
          fmt::format("the impact would push overlaps to ≈ {:.3g} ≥ r_c/2 (½ m v² = a δ^n); lower it or raise physics.a",
                      dimp + dmax));
  // Warning band below the refusal: the paper's condition is δ_max ≪ r_c/2. At r_c/2 next-nearest grains
  // would touch in 1D (centres 2(r_c − δ) apart) and the rows would flatten in 2D (sin θ = 1/(2 − 2δ/r_c) → 1);
  // well before that the power-law contact (Hertz: small strain) is outside its range.
  if (dmax >= kOverlapWarning)
    s.warnings.push_back(fmt::format(
        "{}: physics.a: static compaction δ_max = (m̄ g N/(a n))^(1/(n−1)) = {:.3g} r_c is not ≪ r_c/2 (warning from "
        "{} r_c, refused at 0.5 r_c); raise physics.a or lower column.grains to stay in the paper's regime",
        s.source_name, dmax, kOverlapWarning));
  else if (dimp + dmax >= kOverlapWarning)
    s.warnings.push_back(fmt::format(
        "{}: impulse.velocity: the impact compresses the surface contact to ≈ {:.3g} r_c (½ m v² = a δ^n), not ≪ r_c/2 "
        "(warning from {} r_c, refused at 0.5 r_c); lower impulse.velocity or raise physics.a",
        s.source_name, dimp + dmax, kOverlapWarning));
  if (s.impulse.sideways_noise > 0 && !kind.moves_sideways)
    s.warnings.push_back(fmt::format("{}: impulse.sideways_noise: a {}'s grains do not move sideways (ignored)",
                                     s.source_name, kind.name));
  if (!kind.holds_voids)
    require(s.defects.void_fraction == 0 && s.defects.void_every_rows == 0, o, "defects.void_fraction",
            fmt::format("a {} holds no voids (the grains above would fall); use a lattice (column.dimension ≥ 2)", kind.name));
  require(!(s.defects.void_fraction > 0 && s.defects.void_every_rows > 0), o, "defects.void_every_rows",
          "give either defects.void_fraction or defects.void_every_rows, not both");
  if (kind.holds_voids) validate_void_density(s, o);
  if (!s.render.movie.empty()) {
    require(s.render.width % 2 == 0 && s.render.height % 2 == 0, o, "render.size",
            fmt::format("a movie (H.264 yuv420p) needs even width and height (got {}x{})", s.render.width, s.render.height));
    validate_movie_container(s.render.movie, o);
  }
  validate_frames(s, o);
  if (s.render.colour_range.kind == ColourRangeKind::Fixed) {
    // What [lo, hi] can mean depends on the colouring's scale (render/draw_list.cpp's resolve_scales).
    const ColourRange& r = s.render.colour_range;
    const std::string range = fmt::format("[{}, {}]", r.lo, r.hi);
    if (s.render.colour == Colouring::Kinetic)
      require(r.lo > 0, o, "render.colour_range",
              fmt::format("kinetic energy has a log scale: lo must be > 0 (got {})", range));
    if (s.render.colour == Colouring::ForceTotal)
      require(r.lo == 0, o, "render.colour_range",
              fmt::format("the total force's scale starts at 0: give [0, hi] (got {})", range));
    if (s.render.colour == Colouring::ForceDynamic)
      require(r.lo == -r.hi, o, "render.colour_range",
              fmt::format("the dynamic force's scale is symmetric about 0: give [-hi, hi] (got {})", range));
  }
  for (const auto& [on, key] : {std::pair{s.store.contact_forces, "store.contact_forces"}, {s.store.kinetic_energy, "store.kinetic_energy"}})
    require(!on || s.store.snapshots, o, key, "is stored with each snapshot: set store.snapshots = true as well");
  if (s.integrator.dt)
    require(*s.integrator.dt < 1.0, o, "integrator.dt", fmt::format("is implausibly large ({})", *s.integrator.dt));
  validate_lists(s, kind);
}

}  // namespace

double compaction_limit_overlap(const Scene& s) {
  // Largest ground-state overlap: the bottom contact carries every grain above, mass defects included
  // at their expected share (the exact check on the built column is in Simulation). A load beyond what
  // the kind's bonds can carry (a lattice's rows flatten as they compress) has no ground state: +inf.
  const ColumnKind& kind = column_kind(s.column.dimension);
  const ContactLaw law = s.physics.law();
  const double mean_mass = s.physics.mass * (1.0 + s.defects.mass_fraction * (s.defects.mass_ratio - 1.0));
  const double weight = mean_mass * s.physics.g * double(s.column.grains - 1);
  if (!(weight <= kind.max_load(law))) return std::numeric_limits<double>::infinity();
  try {
    return kind.overlap_for_load(law, weight);
  } catch (const std::logic_error&) {  // domain_error (2D), invalid_argument (3D): at the peak to round-off
    return std::numeric_limits<double>::infinity();
  }
}

const std::string& default_scene_text() {
  static const std::string text = R"(# grainpulse default scene: the paper's 1D Hertzian column, weak impulse.
[column]
dimension = 1
grains = 10000

[physics]
n = 2.5
a = 1e4
g = 0.01
mass = 1.0

[impulse]
velocity = 0.01

[integrator]
method = "verlet"
dt = "auto"

[run]
until_depth = "auto"  # 0.9 × column.grains

[analysis]
fit_from = 100
fit_to = 8000
)";
  return text;
}

namespace {

// --set list[i].key=value: entry i (from 1) of a list; i = its size + 1 adds an entry. False: not a list key.
bool apply_list_override(Scene& s, const std::string& key, const std::string& value, const Origin& o) {
  const auto open = key.find('['), close = key.find("].");
  if (open == std::string::npos || close == std::string::npos || close < open) return false;
  const ListDef* l = find_list(key.substr(0, open));
  if (!l) fail(o, key, fmt::format("unknown list '{}' (lists: inclusion, sensor)", key.substr(0, open)));
  const std::string digits = key.substr(open + 1, close - open - 1);
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 6)
    fail(o, key, "the entry index must be a whole number from 1, e.g. inclusion[1].depth");
  const std::size_t index = std::stoul(digits), n = l->size(s);
  if (index < 1 || index > n + 1)
    fail(o, key, fmt::format("the scene has {} [[{}]] entr{}: give an index from 1 to {} ({} adds one)", n, l->name,
                             n == 1 ? "y" : "ies", n + 1, n + 1));
  if (index == n + 1) l->append(s);
  set_list_key(s, *l, index - 1, key.substr(close + 2), parse_override_value(value, "--set"), o);
  return true;
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& source_name, const std::vector<std::string>& overrides) {
  Scene s;
  s.source_name = source_name;
  if (auto bad = find_invalid_utf8(text))
    throw SceneError(fmt::format("{}:{}: not valid UTF-8 (byte 0x{:02x} at column {}); TOML files must be UTF-8",
                                 source_name, bad->line, bad->byte, bad->column));
  toml::value root;
  try {
    std::istringstream ss(text);
    root = toml::parse(ss, source_name);
  } catch (const toml::syntax_error& e) {
    throw SceneError(fmt::format("{}:{}: malformed TOML:\n{}", source_name, e.location().line(), e.what()));
  } catch (const std::exception& e) {
    throw SceneError(fmt::format("{}: malformed TOML: {}", source_name, e.what()));
  }
  if (!root.is_table()) throw SceneError(source_name + ": not a TOML table");
  apply_table(s, root, "", source_name);
  for (const auto& ov : overrides) {
    auto eq = ov.find('=');
    if (eq == std::string::npos || eq == 0)
      throw SceneError(fmt::format("--set '{}': expected key=value", ov));
    std::string key = ov.substr(0, eq), value = ov.substr(eq + 1);
    key.erase(0, key.find_first_not_of(" \t"));
    key.erase(key.find_last_not_of(" \t") + 1);
    if (find_invalid_utf8(ov)) throw SceneError(fmt::format("--set '{}': not valid UTF-8", ov));
    Origin o{fmt::format("--set {}", ov)};
    if (apply_list_override(s, key, value, o)) continue;
    const KeyDef* def = find_key(key);
    if (!def) fail(o, key, "unknown key" + did_you_mean(key) + "; `grainpulse keys` lists them all");
    def->set(s, parse_override_value(value, "--set"), o);
  }
  validate(s);
  s.source_text = text;
  return s;
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  if (path.empty()) return parse_scene(default_scene_text(), "<default scene>", overrides);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))  // an ifstream "opens" a folder and reads nothing
    throw SceneError(fmt::format("{}: cannot read scene file: it is a folder", path));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(fmt::format("{}: cannot read scene file: {}", path, std::strerror(errno)));
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw SceneError(fmt::format("{}: read error", path));
  return parse_scene(ss.str(), path, overrides);
}

const std::vector<SceneKeyInfo>& scene_keys() {
  static const std::vector<SceneKeyInfo> infos = [] {
    std::vector<SceneKeyInfo> v;
    for (const auto& k : registry())
      if (k.get) v.push_back(k.info);  // an alias is an old spelling, not a key of its own
    return v;
  }();
  return infos;
}

std::string scene_to_toml(const Scene& s, bool with_docs) {
  std::string t, table;
  for (const auto& k : registry()) {
    if (!k.get) continue;  // an alias: its target is written
    const auto dot = k.info.key.find('.');
    const std::string tbl = k.info.key.substr(0, dot), name = k.info.key.substr(dot + 1);
    if (tbl != table) t += fmt::format("{}[{}]\n", table.empty() ? "" : "\n", tbl), table = tbl;
    if (with_docs) t += fmt::format("# {} ({}; default {})\n", k.info.doc, k.info.type, k.info.default_value);
    t += fmt::format("{} = {}\n", name, k.get(s));
  }
  for (const auto& l : lists()) {
    // An empty list is written, with its docs, as one commented-out entry: `grainpulse scene` shows its keys.
    if (with_docs && l.size(s) == 0) {
      t += fmt::format("\n# {} (a list: repeat [[{}]] for more)\n# [[{}]]\n", l.doc, l.name, l.name);
      for (const auto& k : l.infos) t += fmt::format("# {} = {}    # {} ({})\n", k.key, k.default_value, k.doc, k.type);
    }
    for (std::size_t i = 0; i < l.size(s); ++i) t += fmt::format("\n[[{}]]\n{}", l.name, l.entry_toml(s, i, with_docs));
  }
  return t;
}

std::string scene_hash(const Scene& s) { return fnv1a_hex(scene_to_toml(s)); }

const std::vector<SceneKeyInfo>& scene_list_keys() {
  static const std::vector<SceneKeyInfo> infos = [] {
    std::vector<SceneKeyInfo> v;
    for (const auto& l : lists())
      for (auto k : l.infos) k.key = l.name + "[]." + k.key, v.push_back(k);
    return v;
  }();
  return infos;
}

}  // namespace gp
