// Draw-list tests: what the picture contains, decided without any GL.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "colour_map.hpp"
#include "draw_list.hpp"
#include "synthetic_snapshot.hpp"
#include "test_util.hpp"

using namespace gp::render;
using gp::Colouring;
using gp::ColumnSnapshot;

namespace {

// Two grains of a vertical chain touching, with one contact of given forces.
ColumnSnapshot two_grain_chain(double force_total, double force_dynamic) {
  ColumnSnapshot s;
  s.dimension = 1;
  s.width = 1;
  s.rows = 2;
  s.x = {0, 0};
  s.z = {0.5, 1.5};
  s.vx = {0, 0};
  s.vz = {0, -0.01};
  s.mass = {1, 1};
  s.present = {1, 1};
  s.ca = {0};
  s.cb = {1};
  s.force_total = {force_total};
  s.force_dynamic = {force_dynamic};
  s.bond_dx = {0};
  s.bond_dz = {1};
  s.front_depth = 0;
  return s;
}

const Disk* disk_of(const DrawList& l, int grain) {
  for (const Disk& d : l.column.disks)
    if (d.grain == grain && !d.ghost) return &d;
  return nullptr;
}

std::string all_text(const DrawList& l) {
  std::string t;
  for (const auto& item : l.overlay.texts) t += item.text + "\n";
  return t;
}

}  // namespace

TEST_CASE("a contact with zero total force draws no segment", "[draw_list]") {
  ViewOptions v = test::bare_view(200, 200);
  v.colouring = Colouring::ForceTotal;
  CHECK(build_draw_list(two_grain_chain(0.0, -0.3), v).column.segments.empty());
  CHECK(build_draw_list(two_grain_chain(0.5, 0.0), v).column.segments.size() == 1);
}

TEST_CASE("a contact with zero dynamic force draws no segment", "[draw_list]") {
  ViewOptions v = test::bare_view(200, 200);
  v.colouring = Colouring::ForceDynamic;
  CHECK(build_draw_list(two_grain_chain(0.5, 0.0), v).column.segments.empty());
  // Round-off far below the contact's force counts as zero too.
  CHECK(build_draw_list(two_grain_chain(0.5, 1e-17), v).column.segments.empty());
  CHECK(build_draw_list(two_grain_chain(0.5, 0.1), v).column.segments.size() == 1);
}

TEST_CASE("a dynamic-force frame of a static column has no segments", "[draw_list]") {
  SyntheticColumn spec;
  spec.rows = 300;
  spec.pulse_depth = -1;  // static: every contact at its ground-state force
  const ColumnSnapshot s = synthetic_snapshot(spec);
  REQUIRE(!s.ca.empty());
  ViewOptions v;
  v.colouring = Colouring::ForceDynamic;
  const DrawList l = build_draw_list(s, v);
  CHECK(l.column.segments.empty());
  CHECK(l.detail.segments.empty());
  CHECK(!l.column.disks.empty());  // the grains are still drawn
  // …while the total-force frame of the same column shows the static force chains.
  v.colouring = Colouring::ForceTotal;
  CHECK(!build_draw_list(s, v).column.segments.empty());
}

TEST_CASE("grains are coloured by kinetic energy on a log scale", "[draw_list]") {
  ColumnSnapshot s = two_grain_chain(0, 0);
  s.vz = {0, std::sqrt(2 * 1e-4)};  // KE of grain 1 = 1e-4
  ViewOptions v = test::bare_view(200, 200);
  v.ke_log10 = {-6, -2};
  const DrawList l = build_draw_list(s, v);
  REQUIRE(disk_of(l, 1));
  CHECK(disk_of(l, 1)->fill == sample(ColourMapId::Viridis, 0.5));
  CHECK(disk_of(l, 0)->fill == sample(ColourMapId::Viridis, 0.0));  // at rest: bottom of the map
}

TEST_CASE("only the rows inside the window are drawn, even for 10 000 rows", "[draw_list]") {
  SyntheticColumn spec;
  spec.rows = 10000;
  spec.pulse_depth = 6000;
  const ColumnSnapshot s = synthetic_snapshot(spec);
  ViewOptions v;
  v.colouring = Colouring::ForceTotal;
  v.window_rows = 120;
  const DrawList l = build_draw_list(s, v);
  long real = 0;
  for (const Disk& d : l.column.disks) {
    if (d.ghost) continue;
    ++real;
    const int depth = s.rows - 1 - d.grain / s.width;
    CHECK(std::fabs(depth - 6000) <= 62);  // ±60 rows, plus a partial row each side
  }
  CHECK(real <= (120 + 4) * 8);
  CHECK(l.column.segments.size() <= (120 + 4) * (8 * 3 + 3));  // 3 contacts per grain, + periodic images
  // The overview is a profile: at most one rect per pixel row (plus grid and band).
  CHECK(l.overview.rects.size() <= static_cast<std::size_t>(v.height) + 20);
}

TEST_CASE("the main view is centred on the camera depth", "[draw_list]") {
  SyntheticColumn spec;
  spec.rows = 2000;
  spec.pulse_depth = 900;
  const ColumnSnapshot s = synthetic_snapshot(spec);
  ViewOptions v = test::bare_view(400, 400);
  v.camera_depth = 300;  // not the front: the camera decides
  const DrawList l = build_draw_list(s, v);
  // The grain nearest the panel centre sits at depth ≈ 300.
  const float cy = 0.5f * (l.column.clip.y0 + l.column.clip.y1);
  const Disk* best = nullptr;
  for (const Disk& d : l.column.disks)
    if (!best || std::fabs(d.centre.y - cy) < std::fabs(best->centre.y - cy)) best = &d;
  REQUIRE(best);
  CHECK(std::abs((s.rows - 1 - best->grain / s.width) - 300) <= 1);
}

TEST_CASE("voids are hollow outlines and mass defects have distinct outlines", "[draw_list]") {
  SyntheticColumn spec;
  spec.rows = 40;
  spec.pulse_depth = 20;
  const int row = spec.rows - 1 - 20;
  const int void_i = row * 8 + 1, heavy_i = row * 8 + 3, light_i = row * 8 + 5, plain_i = row * 8 + 7;
  spec.voids = {void_i};
  spec.masses = {{heavy_i, 3.0}, {light_i, 0.3}};
  const ColumnSnapshot s = synthetic_snapshot(spec);
  for (Colouring c : {Colouring::Kinetic, Colouring::ForceTotal, Colouring::ForceDynamic}) {
    ViewOptions v = test::bare_view(300, 300);
    v.colouring = c;
    const DrawList l = build_draw_list(s, v);
    const Disk *hole = disk_of(l, void_i), *heavy = disk_of(l, heavy_i), *light = disk_of(l, light_i),
               *plain = disk_of(l, plain_i);
    REQUIRE((hole && heavy && light && plain));
    CHECK(hole->fill.a == 0);           // empty
    CHECK(hole->outline_width > 0);     // but outlined
    CHECK(heavy->outline_width > 2 * plain->outline_width);  // thick…
    CHECK(heavy->outline.r + heavy->outline.g + heavy->outline.b < 60);  // …and dark
    CHECK(light->outline == Rgba{255, 255, 255, 255});  // white
    CHECK(plain->fill.a == 255);
  }
}

TEST_CASE("a periodic bond is drawn from grain a along its bond vector", "[draw_list]") {
  // One row of 4 grains; the contact 3 → 0 wraps across the x boundary.
  ColumnSnapshot s;
  s.dimension = 2;
  s.width = 4;
  s.rows = 1;
  s.box_width = 4;
  s.x = {0, 1, 2, 3};
  s.z = {0.5, 0.5, 0.5, 0.5};
  s.vx = s.vz = {0, 0, 0, 0};
  s.mass = {1, 1, 1, 1};
  s.present = {1, 1, 1, 1};
  s.ca = {3};
  s.cb = {0};
  s.force_total = {1.0};
  s.force_dynamic = {0.5};
  s.bond_dx = {1.0};
  s.bond_dz = {0.0};
  ViewOptions v = test::bare_view(400, 200);
  v.colouring = Colouring::ForceTotal;
  v.window_rows = 1;
  const DrawList l = build_draw_list(s, v);
  REQUIRE(l.column.segments.size() == 2);  // a → a + bond, and its image ending at b
  const Disk* a = disk_of(l, 3);
  const Disk* b = disk_of(l, 0);
  const Segment& from_a = l.column.segments[0];
  const float grain_px = 2 * a->radius;  // one grain diameter = one lattice spacing here
  CHECK(from_a.a.x == Approx(a->centre.x));
  CHECK(from_a.b.x == Approx(a->centre.x + grain_px).margin(0.01));  // rightwards, not back across the box
  const Segment& into_b = l.column.segments[1];
  CHECK(into_b.b.x == Approx(b->centre.x));
  CHECK(into_b.a.x == Approx(b->centre.x - grain_px).margin(0.01));
}

TEST_CASE("a 1D chain is laid out vertically, surface at the top", "[draw_list]") {
  SyntheticColumn spec;
  spec.dimension = 1;
  spec.rows = 50;
  spec.pulse_depth = 25;
  const ColumnSnapshot s = synthetic_snapshot(spec);
  ViewOptions v = test::bare_view(200, 400);
  v.window_rows = 50;
  const DrawList l = build_draw_list(s, v);
  REQUIRE(l.column.disks.size() == 50);
  for (std::size_t k = 1; k < l.column.disks.size(); ++k) {
    const Disk &lower = l.column.disks[k - 1], &upper = l.column.disks[k];  // row k is above row k−1
    CHECK(upper.centre.x == Approx(lower.centre.x));
    CHECK(upper.centre.y < lower.centre.y);  // y grows downwards in the image
  }
}

TEST_CASE("the frame shows time, front depth, c and c/c0, and a labelled colour bar", "[draw_list]") {
  SyntheticColumn spec;
  spec.rows = 500;
  spec.pulse_depth = 200;
  spec.time = 123.456;
  const ColumnSnapshot s = synthetic_snapshot(spec);  // c = 1.18, c0 = 1.25
  const DrawList l = build_draw_list(s, ViewOptions{});
  const std::string text = all_text(l);
  CHECK(text.find("t = 123.46") != std::string::npos);
  CHECK(text.find("front depth = 200.0 rows") != std::string::npos);
  CHECK(text.find("c = 1.18") != std::string::npos);
  CHECK(text.find("c/c0 = 0.944") != std::string::npos);
  REQUIRE(l.has_colour_bar);
  CHECK(l.colour_bar.ticks.size() >= 3);
  CHECK(!l.colour_bar.title.empty());
  for (const auto& t : l.colour_bar.ticks) CHECK(text.find(t.label) != std::string::npos);
  CHECK(!l.overview.rects.empty());
  CHECK(!l.detail.disks.empty());
}

TEST_CASE("unknown pulse observables are shown as n/a, not NaN", "[draw_list]") {
  ColumnSnapshot s = two_grain_chain(0, 0);
  s.c = std::nan("");
  s.c0 = std::nan("");
  const std::string text = all_text(build_draw_list(s, ViewOptions{}));
  CHECK(text.find("nan") == std::string::npos);
  CHECK(text.find("c/c0 = n/a") != std::string::npos);
}

TEST_CASE("rebuilding into the same draw list reuses it without leftovers", "[draw_list]") {
  SyntheticColumn spec;
  spec.rows = 400;
  const ColumnSnapshot s = synthetic_snapshot(spec);
  DrawList l;
  build_draw_list(s, ViewOptions{}, l);
  const std::size_t disks = l.column.disks.size(), texts = l.overlay.texts.size();
  build_draw_list(s, ViewOptions{}, l);
  CHECK(l.column.disks.size() == disks);
  CHECK(l.overlay.texts.size() == texts);
}

TEST_CASE("an empty column or unknown front still gives a frame with its header", "[draw_list]") {
  gp::ColumnSnapshot empty;
  const DrawList l = build_draw_list(empty, ViewOptions{});
  CHECK(l.column.disks.empty());
  CHECK(!l.overlay.texts.empty());
  ColumnSnapshot s = two_grain_chain(0.5, 0.1);
  s.front_depth = std::nan("");
  const DrawList m = build_draw_list(s, ViewOptions{});
  CHECK(m.column.disks.size() == 2);
  CHECK(all_text(m).find("front depth = n/a") != std::string::npos);
}
