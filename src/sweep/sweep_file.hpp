// A sweep file: a scene file (every scene key as usual) plus a [sweep] table
// whose keys are scene keys and whose values say which values each takes:
//
//   [sweep]
//   mode = "product"                     # or "zip": the i-th values of every key together
//   keep_h5 = true                       # false: keep only each run's summary.json
//   physics.n = [2.5, 3, 6]              # a list of values
//   impulse.velocity = { log = [0.01, 1], count = 5 }   # log-spaced, both ends included
//   defects.seed = { range = [1, 8] }    # integers first … last (optional step = s)
//
// The file is expanded into runs and every run's scene is parsed by the scene
// parser (the file's scene part with the run's values as overrides) before
// anything runs, so a bad sweep file is refused up front with file:line and key.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace gp::sweep {

enum class SweepMode { Product, Zip };

struct SweepAxis {
  std::string key;                  // a scene key, e.g. "physics.n"
  std::size_t line = 0;             // line of the [sweep] entry
  std::vector<std::string> values;  // TOML literals: "2.5", "\"gear3\"", "[640, 360]"
};

// One run of the sweep.
struct SweepPoint {
  std::size_t index = 0;               // position in the expansion (product: last key fastest)
  std::string id;                      // zero-padded index: the run's folder DIR/runs/<id>
  std::vector<std::string> values;     // one TOML literal per axis
  std::vector<std::string> overrides;  // "key=literal", exactly what `grainpulse run --set` takes
  std::string scene_toml;              // the complete canonical scene (scene_to_toml): what the run is
  std::string scene_hash;              // gp::scene_hash (of scene_toml): a completed run is skipped only if it matches
  double expected_cost = 0;            // expected grain-steps (sweep/run_cost.hpp): dearest runs go first
  std::vector<std::string> warnings;   // the scene parser's warnings for this run
};

struct SweepFile {
  std::string path;        // as given, for messages
  std::string text;        // the file as written
  std::string scene_text;  // the scene part: the [sweep] table's lines blanked, so line numbers stay
  std::string signature;   // the text without comments and blank lines ("the same sweep file")
  SweepMode mode = SweepMode::Product;
  bool keep_h5 = true;
  std::vector<SweepAxis> axes;  // in the order the file gives them
  std::vector<SweepPoint> runs;
};

// Parses and expands a sweep file, parsing every run's scene. Throws gp::SceneError
// naming the file, line and key.
SweepFile parse_sweep(const std::string& text, const std::string& path);
SweepFile load_sweep(const std::string& path);
std::string read_sweep_text(const std::string& path);  // throws SceneError when unreadable

// "physics.n = 2.5, impulse.velocity = 0.01": the run's point, for messages.
std::string point_label(const SweepFile& sweep, const SweepPoint& run);

// Most runs a sweep file may expand to.
inline constexpr std::size_t kMaxSweepRuns = 1000000;

}  // namespace gp::sweep
