// 3D frames: the column cut open along y = box_breadth/2, its slab of two y-rows drawn as
// shaded spheres, farthest first, over the same layout as 2D.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "colour_map.hpp"
#include "frame_renderer.hpp"
#include "png_writer.hpp"
#include "synthetic_snapshot.hpp"
#include "test_util.hpp"

using namespace gp::render;
using gp::Colouring;
using gp::ColumnSnapshot;

namespace {

constexpr int kW = 4, kB = 6, kLayers = 200;

ColumnSnapshot column_3d(double pulse_depth = 100) {
  SyntheticColumn spec;
  spec.dimension = 3;
  spec.width = kW;
  spec.breadth = kB;
  spec.rows = kLayers;
  spec.pulse_depth = pulse_depth;
  return synthetic_snapshot(spec);
}

// In-layer y-row and layer of grain i (grain = layer·W·B + row·W + col).
int y_row(int i) { return (i % (kW * kB)) / kW; }
int layer_of(int i) { return i / (kW * kB); }

// Every grain at rest, then grain i given velocity (vx, vy, vz).
void only_moving(ColumnSnapshot& s, int i, double vx, double vy, double vz) {
  std::fill(s.vx.begin(), s.vx.end(), 0.0);
  std::fill(s.vy.begin(), s.vy.end(), 0.0);
  std::fill(s.vz.begin(), s.vz.end(), 0.0);
  s.vx[i] = vx;
  s.vy[i] = vy;
  s.vz[i] = vz;
}

}  // namespace

TEST_CASE("the synthetic 3D column has six in-layer and three upward contacts per grain, all at distance r_c",
          "[draw3d]") {
  const ColumnSnapshot s = column_3d();
  const std::size_t per = kW * kB;
  // In-layer: 6 neighbours, each pair once (3 per grain); upward: 3 per grain below the top layer.
  CHECK(s.ca.size() == per * kLayers * 3 + per * (kLayers - 1) * 3);
  REQUIRE(s.bond_dy.size() == s.ca.size());
  for (std::size_t k = 0; k < s.ca.size(); k += 97) {
    const double d2 = s.bond_dx[k] * s.bond_dx[k] + s.bond_dy[k] * s.bond_dy[k] + s.bond_dz[k] * s.bond_dz[k];
    CHECK(d2 == Approx(1.0).epsilon(1e-12));
  }
}

TEST_CASE("a 3D window draws the slab's 2·W grains of every layer it shows, from y-rows B/2 − 1 and B/2 only",
          "[draw3d]") {
  const ColumnSnapshot s = column_3d();
  ViewOptions v = test::bare_view(400, 600);
  v.window_rows = 40;
  const DrawList l = build_draw_list(s, v);
  std::map<int, int> per_layer;  // layer → grains drawn (periodic images not counted)
  for (const Disk& d : l.column.disks) {
    REQUIRE(d.grain >= 0);
    CHECK((y_row(d.grain) == kB / 2 - 1 || y_row(d.grain) == kB / 2));
    if (!d.ghost) ++per_layer[layer_of(d.grain)];
  }
  // The layers shown, plus at most two partial layers each side.
  CHECK(int(per_layer.size()) >= v.window_rows);
  CHECK(int(per_layer.size()) <= v.window_rows + 4);
  CHECK(per_layer.rbegin()->first - per_layer.begin()->first + 1 == int(per_layer.size()));  // contiguous
  for (auto [layer, n] : per_layer) {
    INFO("layer " << layer);
    CHECK(n == 2 * kW);
  }
  // The window follows the front: the pulse at depth 100 is inside the drawn layers.
  const int front_layer = kLayers - 1 - 100;
  CHECK(per_layer.count(front_layer) == 1);
}

TEST_CASE("3D spheres are listed back to front: y never increases along the list, and only 3D disks are spheres",
          "[draw3d]") {
  const ColumnSnapshot s = column_3d();
  const DrawList l = build_draw_list(s, ViewOptions{});
  for (const DrawLayer* layer : {&l.column, &l.detail}) {
    REQUIRE(layer->disks.size() > 10);
    for (std::size_t k = 1; k < layer->disks.size(); ++k) {
      INFO("disk " << k);
      REQUIRE(s.y[layer->disks[k].grain] <= s.y[layer->disks[k - 1].grain]);
    }
    for (const Disk& d : layer->disks) CHECK(d.sphere);
  }
  SyntheticColumn flat;  // 2D: flat disks, as before
  flat.rows = 300;
  for (const Disk& d : build_draw_list(synthetic_snapshot(flat), ViewOptions{}).column.disks) CHECK_FALSE(d.sphere);
}

TEST_CASE("a 3D grain of known kinetic energy ½m(vx² + vy² + vz²) gets the colour the scale says", "[draw3d]") {
  ColumnSnapshot s = column_3d(-1);
  const int i = (kLayers - 20) * kW * kB + (kB / 2) * kW + 1;  // a slab grain near the surface
  // ½ (0.006² + 0.008² + 0.012²) = ½ · 2.44e-4 = 1.22e-4 (m = 1); vy alone is a third of it.
  only_moving(s, i, 0.006, 0.008, -0.012);
  ViewOptions v = test::bare_view(300, 600);
  v.camera_depth = 19;
  v.ke_log10 = {-6, -2};
  const DrawList l = build_draw_list(s, v);
  const Disk* d = nullptr;
  for (const Disk& e : l.column.disks)
    if (e.grain == i && !e.ghost) d = &e;
  REQUIRE(d);
  CHECK(d->fill == sample(ColourMapId::Viridis, (std::log10(1.22e-4) + 6) / 4));
}

TEST_CASE("the 3D overview's bar for a layer is the kinetic energy of all W·B grains of that layer", "[draw3d]") {
  ColumnSnapshot s = column_3d(-1);
  const int layer = kLayers - 30;
  std::fill(s.vz.begin(), s.vz.end(), 0.0);
  for (int j = 0; j < kW * kB; ++j) s.vz[layer * kW * kB + j] = -0.01;  // ½ · 1e-4 each
  const double sum = kW * kB * 0.5e-4;
  ViewOptions v;
  v.profile_log10 = {std::log10(sum) - 1, std::log10(sum) + 1};  // the layer's sum sits at half width
  const DrawList l = build_draw_list(s, v);
  REQUIRE(!l.overview.rects.empty());
  const Rect panel = l.overview.rects.front().rect;
  int bars = 0;
  for (const RectItem& r : l.overview.rects) {
    if (r.fill == sample(ColourMapId::Viridis, 0.5)) {
      ++bars;
      CHECK(r.rect.width() == Approx(0.5 * panel.width()).epsilon(1e-5));
    }
  }
  CHECK(bars == 1);
}

TEST_CASE("3D force chains join drawn grains only, from one sphere's centre to the other's", "[draw3d]") {
  const ColumnSnapshot s = column_3d();
  ViewOptions v = test::bare_view(400, 600);
  v.window_rows = 40;
  v.colouring = Colouring::ForceTotal;
  const DrawList l = build_draw_list(s, v);
  std::map<int, Vec2> centre;
  std::set<int> layers;
  for (const Disk& d : l.column.disks)
    if (!d.ghost) {
      centre[d.grain] = d.centre;
      layers.insert(layer_of(d.grain));
    }
  // Expected: every contact with a positive force whose ends are both in the slab and one end in the drawn layers.
  std::set<int> want, got;
  for (std::size_t k = 0; k < s.ca.size(); ++k) {
    const int a = s.ca[k], b = s.cb[k];
    const bool in_slab_a = y_row(a) == kB / 2 - 1 || y_row(a) == kB / 2;
    const bool in_slab_b = y_row(b) == kB / 2 - 1 || y_row(b) == kB / 2;
    if (in_slab_a && in_slab_b && s.force_total[k] > 0 && (layers.count(layer_of(a)) || layers.count(layer_of(b))))
      want.insert(int(k));
  }
  REQUIRE(!want.empty());
  int joined = 0;
  for (const Segment& seg : l.column.segments) {
    got.insert(seg.contact);
    const int a = s.ca[seg.contact], b = s.cb[seg.contact];
    auto at = [&](Vec2 p, int g) {
      return centre.count(g) && std::hypot(p.x - centre[g].x, p.y - centre[g].y) < 1e-3;
    };
    // Each segment starts on a's sphere or (the mirrored half of a bond across x) ends on b's,
    // unless one of them lies in a layer beyond the window (then it is not drawn).
    CHECK((at(seg.a, a) || at(seg.b, b) || !layers.count(layer_of(a)) || !layers.count(layer_of(b))));
    joined += at(seg.a, a) && at(seg.b, b);
  }
  CHECK(got == want);
  CHECK(joined > 0);
}

TEST_CASE("a rendered 3D frame shows the cut: the slab's front row and its back row, never the rows cut away",
          "[draw3d][gl]") {
  // Colour by row: rows cut away (y-rows other than B/2 − 1, B/2) at the top of the map (yellow), the
  // slab's front row (B/2 − 1, nearer the viewer at −y) at the bottom (purple), its back row teal.
  ColumnSnapshot s = column_3d(-1);
  ViewOptions v = test::bare_view(240, 480);
  v.window_rows = 24;
  v.camera_depth = 60;
  v.ke_log10 = {-6, -2};
  const auto ke_v = [](double ke) { return std::sqrt(2 * ke); };
  for (std::size_t i = 0; i < s.vz.size(); ++i) {
    const int r = y_row(int(i));
    s.vx[i] = s.vy[i] = 0;
    s.vz[i] = -(r == kB / 2 - 1 ? ke_v(1e-6) : r == kB / 2 ? ke_v(1e-4) : ke_v(1e-2));
  }
  const RgbaImage img = render_image(s, v);
  write_png(test::scratch_dir("draw3d_cut") / "cut.png", img);
  const DrawList l = build_draw_list(s, v);
  const Rect P = l.column.clip;
  long yellow = 0, purple = 0, teal = 0, total = 0;
  for (int y = int(P.y0) + 1; y < int(P.y1) - 1; ++y)
    for (int x = int(P.x0) + 1; x < int(P.x1) - 1; ++x) {
      const std::uint8_t* p = img.at(x, y);
      const int r = p[0], g = p[1], b = p[2];
      ++total;
      // Classified by hue, which the shading (a factor on all channels) keeps.
      if (r > 40 && g > 40 && b * 2 < r && b * 2 < g) ++yellow;
      if (b > 20 && r > 2 * g && b > 2 * g) ++purple;
      if (g > 40 && g > 2 * r && b > 2 * r) ++teal;
    }
  INFO("of " << total << " pixels: purple " << purple << ", teal " << teal << ", yellow " << yellow);
  CHECK(yellow == 0);
  CHECK(purple > total / 3);  // the front row covers most of the cut face
  CHECK(teal > total / 200);  // the back row shows between the front row's spheres
}

TEST_CASE("a 3D sphere is lit from the upper left: ambient plus diffuse over its disk, the fill colour where the "
          "normal meets the light",
          "[draw3d][gl]") {
  ColumnSnapshot s = column_3d(-1);
  for (std::size_t i = 0; i < s.vz.size(); ++i) s.vz[i] = -std::sqrt(2 * 1e-4), s.vx[i] = s.vy[i] = 0;
  ViewOptions v = test::bare_view(240, 480);
  v.window_rows = 12;
  v.camera_depth = 60;
  v.ke_log10 = {-6, -2};
  const DrawList l = build_draw_list(s, v);
  // The nearest sphere inside the panel: nothing is drawn over it (its periodic images lie a box away).
  const Rect P = l.column.clip;
  auto inside = [&](const Disk& e) {
    return !e.ghost && e.centre.x - e.radius > P.x0 && e.centre.x + e.radius < P.x1 && e.centre.y - e.radius > P.y0 &&
           e.centre.y + e.radius < P.y1;
  };
  const auto it = std::find_if(l.column.disks.rbegin(), l.column.disks.rend(), inside);
  REQUIRE(it != l.column.disks.rend());
  const Disk& d = *it;
  REQUIRE(d.sphere);
  REQUIRE(s.y[d.grain] == Approx(s.y[l.column.disks.back().grain]));
  REQUIRE(d.radius > 15);
  const RgbaImage img = render_image(s, v);
  write_png(test::scratch_dir("draw3d_lit") / "lit.png", img);
  // Lambert with ambient 0.3 and light direction (−0.4, 0.5, √0.59) (x right, y up, z toward the viewer).
  const double lx = -0.4, ly = 0.5, lz = std::sqrt(0.59);
  for (auto [px, py] : {std::pair{lx, ly}, std::pair{0.0, 0.0}, std::pair{0.45, -0.45}, std::pair{-0.6, -0.2}}) {
    const double nz = std::sqrt(1 - px * px - py * py);
    const double lit = 0.3 + 0.7 * std::max(0.0, px * lx + py * ly + nz * lz);
    // Pixel centres sit at +0.5; the shader's offset there is (x + 0.5 − cx, y + 0.5 − cy).
    const int x = int(std::floor(d.centre.x + px * d.radius)), y = int(std::floor(d.centre.y - py * d.radius));
    const double ox = (x + 0.5 - d.centre.x) / d.radius, oy = -(y + 0.5 - d.centre.y) / d.radius;
    const double onz = std::sqrt(std::max(0.0, 1 - ox * ox - oy * oy));
    const double lit_px = 0.3 + 0.7 * std::max(0.0, ox * lx + oy * ly + onz * lz);
    INFO("at (" << px << ", " << py << ") lit " << lit << ", at the pixel centre " << lit_px);
    const Rgba want{std::uint8_t(std::lround(d.fill.r * lit_px)), std::uint8_t(std::lround(d.fill.g * lit_px)),
                    std::uint8_t(std::lround(d.fill.b * lit_px)), 255};
    CHECK(test::channel_diff(img, x, y, want) <= 2);
  }
}
