// Sounding a column for what lies inside it (`grainpulse sound`): the scene's column with its [[inclusion]]s
// and the same column without them (the reference), kicked alike and listened to at the surface until the
// echo of the deepest inclusion has come back; the echo found twice (analysis/echo.hpp: in the difference of
// the two surface signals, and in the raw signal alone) and its round-trip time turned into a depth, with the
// c(z) the reference run measured (its front's arrival times) and with the kind's closed-form c0(z).
//
// The reference shares the inclusion run's dt and sampling (an automatic dt depends on the lightest grain),
// so the difference is exact: zero until something the inclusions did reaches the surface.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/echo.hpp"
#include "observers/sensors.hpp"
#include "scene/scene.hpp"

namespace gp {

class Simulation;

// The listening time is this many round trips (at c0) to the deepest inclusion's top: the echo and its
// ringing are in; and the front must not reach the bottom by then (its reflection would come back too).
inline constexpr double kListenRoundTrips = 1.2;

struct SoundingMethod {
  echo::Pick pick;
  double depth_estimate = 0, depth_estimate_c0 = 0;  // NaN: not detected, or beyond the reference's timed depths
};

struct SoundedInclusion {
  InclusionDef def;
  int depth_top = 0, depth_bottom = 0;  // its grains' depths: the top is the face that echoes first
  int grains = 0;
  double expected_time = 0;             // 2 T0(depth_top): where the listening windows are split
  SoundingMethod difference, raw;
};

struct RunCost {
  double wall_s = 0;
  long long grain_steps = 0;
};

struct Sounding {
  Scene scene, reference;                // as run (sensors, end time and dt set)
  double listen_until = 0;               // simulation time the runs end at
  std::string listen_reason;
  double dt = 0;
  SensorTrace surface, surface_reference;
  std::vector<double> trend;             // the raw method's trend of the surface velocity
  std::vector<double> one_way_measured;  // reference front's arrival time by integer depth (NaN: not reached)
  std::vector<double> one_way_c0;        // ∫ dz / c0(z) by integer depth
  std::vector<SoundedInclusion> inclusions;
  SoundingMethod column_difference, column_raw;  // over the whole listening window (what a pristine column shows)
  RunCost with, without;
  std::string relaxation;                // the inclusion run's relaxation summary ("" when exact)
};

// Runs both columns and finds the echoes. max_time > 0 caps the listening time (0: kListenRoundTrips to the
// deepest inclusion; a column without inclusions listens to kListenRoundTrips round trips to a third of its
// depth). finished, if given, sees each run when it ends (the inclusion run first): `sound` writes run.h5.
// Throws SceneError naming column.grains when the column is too short to listen that long.
Sounding run_sounding(const Scene& scene, double max_time = 0,
                      const std::function<void(const Simulation&, bool reference)>& finished = {});

// DIR/sounding.json's content.
nlohmann::json sounding_json(const Sounding& s);

}  // namespace gp
