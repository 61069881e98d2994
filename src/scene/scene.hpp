// A scene: everything a run needs, with documented defaults and units.
//
// Units: grain mass m = 1, contact distance (grain diameter) r_c = 1, time in
// units where g = 0.01 is the paper's gravity. Depths count grains (1D) or
// rows (2D) below the surface; the top grain/row has depth 0.
//
// Scenes are TOML files whose dotted keys map one-to-one onto the fields
// below (see scene_keys() for the registry, types, ranges and docs).
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/force_law.hpp"
#include "scene/colouring.hpp"
#include "scene/panels.hpp"

namespace gp {

enum class Method { Verlet, Gear3, Yoshida4, DormandPrince };

const char* method_name(Method m);

// How 3D triangular layers stack: ABC (each layer shifted the same way as the last) or ABAB.
enum class Stacking { Fcc, Hcp };

struct ColumnDef {
  int dimension = 1;  // 1: vertical chain; 2: triangular lattice, periodic in x; 3: fcc/hcp layers, periodic in x and y
  int grains = 10000; // 1D: number of grains; 2D: number of rows H; 3D: number of layers H (each incl. the fixed bottom)
  int width = 8;      // 2D/3D: grains per row along x, W (≥ 3); ignored in 1D
  int breadth = 8;    // 3D: rows along y per layer, B (even, ≥ 4); ignored below 3D
  Stacking stacking = Stacking::Fcc;  // 3D: layer stacking
};

struct PhysicsDef {
  double n = 2.5;     // exponent of V(δ) = a δ^n, n ≥ 2 (5/2 Hertz spheres, 3 cones)
  double a = 1e4;     // prefactor of V (energy / length^n), > 0
  double g = 0.01;    // gravity (length / time²), ≥ 0
  double mass = 1.0;  // mass of a pristine grain, > 0
  ContactLaw law() const { return {n, a}; }
};

struct ImpulseDef {
  double velocity = 0.01;  // downward speed given to the top grain / top row at t = 0 (> 0)
  double sideways_noise = 0.0;  // 2D: random sideways displacement in [−x, x] of every free grain at t = 0 (symmetry probe)
};

struct IntegratorDef {
  Method method = Method::Verlet;
  std::optional<double> dt;  // time step; empty = "auto" (from the stiffest contact)
  double tolerance = 1e-3;   // auto dt: bound on the fastest mode's error per radian (see run/time_step.hpp)
  bool gear_zero_start = false;  // gear3: start with jerk b = 0 (textbook; 2nd order after a kick) instead of b = da/dt
};

// run.until_depth = "auto": this fraction of column.grains (rounded down), so the front stops
// short of the bottom, whose reflection would otherwise meet it.
inline constexpr double kAutoUntilDepthFraction = 0.9;

struct RunDef {
  // Stop when the pulse front reaches this depth (grains/rows). "auto" (the default) is
  // kAutoUntilDepthFraction of column.grains, resolved by parse_scene: a column a user
  // shortens or deepens keeps a reachable end.
  double until_depth = 9000;
  bool until_depth_auto = true;
  double max_time = 1e9;      // stop at this simulation time regardless
  int sample_every = 0;       // front sampling interval in steps; 0 = auto (≤ 0.2 grain of travel)
  bool active_region = true;  // integrate only grains the disturbance has reached (bitwise identical)
  double energy_every = 0.0;  // time between energy samples; 0 = auto (~400 samples per run)
  double checkpoint_every = 0.0;  // time between checkpoints in run.h5 (0 = none)
  int threads = 1;            // threads per step (results are bit-identical for any count)
};

struct AnalysisDef {
  double fit_from = 100;  // depth range of the log–log fit of c(z)
  double fit_to = 8000;
  double window = 0.05;   // c(z): least-squares slope of front position vs time over z·(1 ± window)
  int track_window = 256; // front search: rows ahead of the last front, at most 16 behind (0 = whole column)
  std::vector<double> spectra_depths;     // record these grains' velocities for power spectra
  std::vector<double> ke_profile_times;   // kinetic energy vs depth profiles at these times
};

// render.colour_range: which values the colour scale spans.
enum class ColourRangeKind { Frame, Run, Fixed };
struct ColourRange {
  ColourRangeKind kind = ColourRangeKind::Run;  // "frame": each frame its own; "run": one for the run; [lo, hi]
  double lo = 0, hi = 0;                        // Fixed: in the colouring's unit (energy, force)
};

// render.camera: the rows the window shows.
struct CameraDef {
  bool follow = true;           // "follow": window_rows rows, smoothly following the front
  int top = 0, bottom = 0;      // [top, bottom]: exactly these rows (depths, inclusive), fixed
};

// Movie containers whose libavformat muxer takes libx264's H.264 (the movie's extension picks one).
inline constexpr const char* kMovieExtensions[] = {".mp4", ".mkv", ".mov"};

// render.every and render.frame_count above this many frames draw a scene warning.
inline constexpr long kManyFrames = 3000;

// render.movie and render.frames, when relative, are relative to the output folder (the rule for
// every output path: sinks/output_path.hpp).
struct RenderDef {
  std::string movie;            // movie file, .mp4, .mkv or .mov ("" = no movie)
  std::string frames;           // folder for PNG frames ("" = none)
  double fps = 30;              // movie frame rate
  int width = 1280, height = 720;  // render.size = [width, height] (pixels, even for MP4)
  Colouring colour = Colouring::Kinetic;
  ColourRange colour_range;     // default "run": a movie's frames share one scale
  std::optional<ColourMapId> colour_map;  // empty ("auto"): the colouring's own map
  double every = 0.0;           // simulation time between frames (0 = auto: 300 frames per run)
  int frame_count = 0;          // exactly this many frames, first and last state included; wins over every (0 = off)
  int window_rows = 120;        // rows shown by the camera following the front
  CameraDef camera;             // "follow" or a fixed [top, bottom] depth range
  double zoom = 0;              // the close-up shows window rows / zoom (0 = auto: window/5, 8…40 rows)
  PanelSet panels = kDefaultPanels;
  std::string x264_preset = "ultrafast";  // encoder speed: ultrafast (fastest, largest file) … veryslow
  int crf = 20;                 // encoder quality: 0 lossless … 51 worst; lower = larger file
};

// What run.h5 keeps beyond the observables, apart from what is drawn ([store]). Nothing is stored
// that the scene does not ask for: snapshots are the bulk of a run file.
struct StoreDef {
  bool snapshots = false;       // position/velocity snapshots in /particles/column
  double every = 0.0;           // simulation time between snapshots (0 = the frame interval: render.every or auto)
  bool contact_forces = false;  // with each snapshot, every contact's force (/observables/contacts/force)
  bool kinetic_energy = false;  // with each snapshot, every grain's kinetic energy (/particles/column/kinetic_energy)
  bool sensors = true;          // sensor traces (when the scene has sensors)
};

// Whether frames drawn with these settings read contact forces (the snapshot then computes them).
inline bool frames_need_forces(const RenderDef& r) {
  return colouring_info(r.colour).needs_forces || r.panels.has(Panel::Profiles);
}

struct DefectsDef {
  double void_fraction = 0.0;   // 2D: fraction of grains removed ("semirandom", one per void_every_rows rows)
  int void_every_rows = 0;      // alternative to void_fraction: one void every i rows (0 = use fraction)
  std::uint64_t seed = 1;       // random seed for void sites and mass defects
  double mass_fraction = 0.0;   // fraction of grains replaced by grains of mass mass_ratio·m
  double mass_ratio = 1.0;      // mass of a defect grain in units of the pristine mass
};

// The top rows hold no inclusion (and no random void, builder/defects.cpp): the kicked row and the two
// below it start the incident pulse, which must be the same with and without the inclusions.
inline constexpr int kInclusionFreeSurfaceRows = 3;

// A buried object ([[inclusion]]): the grains within `radius` of its centre. 1D: grains depth − radius …
// depth + radius; 2D/3D: the grains whose ground-state centres lie within radius r_c of the centre
// (kinds/column_kind.hpp, grains_within). Entries count from 1 in messages and --set.
struct InclusionDef {
  double depth = 0;                // centre, in grains/rows/layers below the surface
  int radius = 0;                  // in grains (r_c); 0 = the single grain nearest the centre
  std::optional<double> x, y;      // 2D/3D: centre across the column (r_c from the box's edge); empty = the middle
  double mass_ratio = 1.0;         // mass of its grains / physics.mass
  double stiffness_ratio = 1.0;    // multiplier on physics.a inside it (only 1 so far: see scene.cpp)
  bool is_void = false;            // a cavity: its grains removed (2D/3D)
};

// A sensor ([[sensor]]): the mean vertical velocity and dynamic contact force (the vertical force of the
// bonds below its grains, less the ground state's) of `width` grains of the row at `depth` nearest x (, y).
struct SensorDef {
  double depth = 0;                // grains/rows/layers below the surface (0 = the top)
  std::optional<double> x, y;      // 2D/3D: centre across the column; empty = the middle
  int width = 0;                   // grains averaged; 0 = the whole row/layer
};

struct Scene {
  ColumnDef column;
  PhysicsDef physics;
  ImpulseDef impulse;
  IntegratorDef integrator;
  RunDef run;
  AnalysisDef analysis;
  RenderDef render;
  StoreDef store;
  DefectsDef defects;
  std::vector<InclusionDef> inclusions;  // [[inclusion]]
  std::vector<SensorDef> sensors;        // [[sensor]] (none: `grainpulse sound` places one at the surface)

  std::string source_name = "<default>";  // file name (for messages)
  std::vector<std::string> warnings;      // accepted but doubtful settings (printed, and listed in summary.json)
  std::string source_text;                // full TOML text after overrides (stored in run.h5)
};

// Thrown for any bad scene input; what() names the file, the key (or line) and the reason.
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The embedded default scene (1D, n = 5/2, a = 1e4, 10 000 grains, v = 0.01, to depth 9000).
const std::string& default_scene_text();

// Parses TOML text, applies "key=value" overrides, validates. Throws SceneError.
Scene parse_scene(const std::string& text, const std::string& source_name,
                  const std::vector<std::string>& overrides = {});
// Reads and parses a scene file (or the default when path is empty).
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// Registry of scene keys, for docs (`grainpulse keys`) and "did you mean".
struct SceneKeyInfo {
  std::string key, type, default_value, doc;
};
const std::vector<SceneKeyInfo>& scene_keys();
// The keys of the scene's lists of tables, as "inclusion[].depth", in declaration order.
const std::vector<SceneKeyInfo>& scene_list_keys();

// Re-serialises a scene to TOML (canonical, every key of the registry in its order), so stored scenes are
// complete; with_docs puts each key's doc, type and default above it (`grainpulse scene`).
std::string scene_to_toml(const Scene& s, bool with_docs = false);

// What the run is, in 16 hex digits: the FNV-1a hash of scene_to_toml(s), so scenes equal key by key
// hash equal however they were written (summary.json's scene_hash, a sweep's skip-if-done test).
std::string scene_hash(const Scene& s);

// The ground state's largest overlap, that of the bottom contact carrying every grain above (mass
// defects at their expected share), from the kind's closed forms; +inf when the bonds cannot carry
// that load (no ground state). Validation refuses it at r_c/2; run-cost estimates read it too.
double compaction_limit_overlap(const Scene& s);

}  // namespace gp
