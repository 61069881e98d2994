// render.colour_range: which values the colours span, and the colour bar naming it.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "colour_map.hpp"
#include "frame_renderer.hpp"
#include "frame_sinks.hpp"
#include "synthetic_snapshot.hpp"

using namespace gp::render;

namespace {

constexpr double kProbeEnergy = 1e-6;  // the known kinetic energy of the probe grain (m = 1)

// A pulse of the given peak speed at depth 60, with one grain behind it set to kProbeEnergy.
gp::ColumnSnapshot pulse_with_probe(double peak_speed, double time, int& probe) {
  SyntheticColumn spec;
  spec.rows = 300;
  spec.pulse_depth = 60;
  spec.pulse_speed = peak_speed;
  spec.time = time;
  gp::ColumnSnapshot s = synthetic_snapshot(spec);
  const int row = s.rows - 1 - 66;  // 6 rows behind the front, inside the main window
  probe = row * s.width + 3;
  s.vx[probe] = 0;
  s.vz[probe] = -std::sqrt(2 * kProbeEnergy);
  return s;
}

Rgba probe_colour(const DrawList& list, int grain) {
  for (const Disk& d : list.column.disks)
    if (d.grain == grain && !d.ghost) return d.fill;
  FAIL("the probe grain is not in the main view");
  return {};
}

struct TwoFrames {
  Rgba quiet, loud;  // the probe's colour beside a weak and beside a strong pulse
};

// Renders the two frames in turn, as a movie does (one renderer, tracked ranges and camera).
TwoFrames render_two(const gp::RenderDef& def, const RunScales& run) {
  FrameRenderer r(view_options(def, {}, run));
  int a = 0, b = 0;
  const gp::ColumnSnapshot quiet = pulse_with_probe(0.002, 1.0, a), loud = pulse_with_probe(0.05, 2.0, b);
  REQUIRE(a == b);
  TwoFrames out;
  r.render(quiet);
  out.quiet = probe_colour(r.draw_list(), a);
  r.render(loud);
  out.loud = probe_colour(r.draw_list(), b);
  return out;
}

gp::RenderDef small_kinetic(gp::ColourRange range) {
  gp::RenderDef def;
  def.width = 320;
  def.height = 180;
  def.window_rows = 40;
  def.colour_range = range;
  return def;
}

bool bar_says(const DrawList& list, const std::string& words) {
  for (const TextItem& t : list.overlay.texts)
    if (t.vertical && t.text.find(words) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("under a fixed range a grain of known kinetic energy has the map's colour for it in both frames",
          "[colour_range]") {
  const TwoFrames c = render_two(small_kinetic({gp::ColourRangeKind::Fixed, 1e-9, 1e-3}), {});
  const Rgba want = sample(gp::ColourMapId::Viridis, (std::log10(kProbeEnergy) + 9) / 6);  // 1e-6 in [1e-9, 1e-3]
  CHECK(c.quiet == want);
  CHECK(c.loud == want);
}

TEST_CASE("under the run's range a grain of known kinetic energy keeps its colour while the pulse grows",
          "[colour_range]") {
  RunScales run;
  run.max.ke_max = run.max.row_ke_max = 8 * 0.5 * 0.05 * 0.05;  // a top row of 8 grains kicked at v = 0.05
  run.extra_decades = 2;
  const TwoFrames c = render_two(small_kinetic({gp::ColourRangeKind::Run, 0, 0}), run);
  // [log10 E − 6 − 2, log10 E]: the frame's 6 decades and the bound's 2 (frame_sinks.hpp).
  const double top = std::log10(run.max.ke_max);
  CHECK(c.quiet == sample(gp::ColourMapId::Viridis, (std::log10(kProbeEnergy) - (top - 8)) / 8));
  CHECK(c.loud == c.quiet);
}

TEST_CASE("under per-frame ranges the same grain changes colour when the frame's peak changes", "[colour_range]") {
  const TwoFrames c = render_two(small_kinetic({gp::ColourRangeKind::Frame, 0, 0}), {});
  CHECK_FALSE(c.loud == c.quiet);  // the loud pulse's peak raised the top of the scale
}

TEST_CASE("the impact bound is the top row's injected kinetic energy, heavier defects included", "[colour_range]") {
  gp::Scene s;
  s.column.dimension = 2;
  s.column.width = 8;
  s.impulse.velocity = 0.05;
  CHECK(run_scales_from_impact(s, 8).max.ke_max == Approx(8 * 0.5 * 1.0 * 0.0025));
  s.defects.mass_fraction = 0.1;
  s.defects.mass_ratio = 3;
  CHECK(run_scales_from_impact(s, 8).max.ke_max == Approx(8 * 0.5 * 3.0 * 0.0025));
  s.column.dimension = 1;
  s.defects.mass_fraction = 0;
  CHECK(run_scales_from_impact(s, 1).max.row_ke_max == Approx(0.5 * 0.0025));
  s.column.dimension = 3;  // a 3D top layer of 8 × 6 grains takes the kick
  CHECK(run_scales_from_impact(s, 48).max.ke_max == Approx(48 * 0.5 * 0.0025));
}

TEST_CASE("the colour bar names the range in use, and 'each frame' where the run knows no bound", "[colour_range]") {
  RunScales run;
  run.max.ke_max = run.max.row_ke_max = 0.01;
  int probe = 0;
  const gp::ColumnSnapshot snap = pulse_with_probe(0.01, 1.0, probe);
  gp::RenderDef def;  // 1280×720: room for the full title
  def.colour_range = {gp::ColourRangeKind::Run, 0, 0};
  CHECK(bar_says(build_draw_list(snap, view_options(def, {}, run)), "range: whole run"));
  def.colour_range = {gp::ColourRangeKind::Fixed, 1e-8, 1e-2};
  CHECK(bar_says(build_draw_list(snap, view_options(def, {}, run)), "range: fixed"));
  def.colour_range = {gp::ColourRangeKind::Frame, 0, 0};
  CHECK(bar_says(build_draw_list(snap, view_options(def, {}, run)), "range: each frame"));
  def.colour = gp::Colouring::ForceTotal;  // no force bound before the run
  def.colour_range = {gp::ColourRangeKind::Run, 0, 0};
  CHECK(bar_says(build_draw_list(snap, view_options(def, {}, run)), "range: each frame"));
  def.width = 320;  // a short bar keeps the range's name
  def.height = 180;
  def.colour = gp::Colouring::Kinetic;
  CHECK(bar_says(build_draw_list(snap, view_options(def, {}, run)), "whole run"));
}
