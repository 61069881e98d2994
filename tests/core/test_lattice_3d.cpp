// The 3D ground state (fcc and hcp) and its closed forms, against calculations written out
// here from physics.md (3D section): forces summed over the contact list in long double, the
// per-bond sum rule a n δ^(n−1) cos θ = m g z / 3 solved by bisection, sin θ = (r_c/√3)/(r_c − δ),
// its capacity peak by golden section. Nothing here calls the builder's own solvers to check
// them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <utility>

#include "builder/lattice_3d.hpp"

using namespace gp;
using Catch::Matchers::Contains;

namespace {
using ld = long double;
const double kNs[] = {2, 2.5, 3, 6, 10};
const ld kRho2 = 1.0L / 3.0L;  // (r_c/√3)², r_c = 1: squared horizontal reach of a bond between layers

// Vertical force one bond carries at overlap δ: a n δ^(n−1) cos θ.
ld vertical_force(ld n, ld a, ld d) {
  const ld r = 1 - d;
  return a * n * std::pow(d, n - 1) * std::sqrt(1 - kRho2 / (r * r));
}

struct Bond {
  ld delta, r, sin2, cos2, f, k;
};
// The bond carrying vertical load T: bisection on the sum rule between δ1 = (T/(a n))^(1/(n−1)), where
// the left side is T cos θ < T, and 2^(1/(n−1)) δ1, where it is 2 T cos θ > T while cos θ > 1/2 (δ < 1/3).
Bond bond_for_load(ld n, ld a, ld T) {
  ld lo = std::pow(T / (a * n), 1 / (n - 1)), hi = std::pow(2.0L, 1 / (n - 1)) * lo;
  REQUIRE(vertical_force(n, a, lo) <= T);
  REQUIRE(vertical_force(n, a, hi) >= T);
  for (int i = 0; i < 200; ++i) (vertical_force(n, a, 0.5L * (lo + hi)) < T ? lo : hi) = 0.5L * (lo + hi);
  const ld d = 0.5L * (lo + hi), r = 1 - d, sin2 = kRho2 / (r * r);
  return {d, r, sin2, 1 - sin2, a * n * std::pow(d, n - 1), a * n * (n - 1) * std::pow(d, n - 2)};
}

// Plane-wave speed in layers per time from physics.md: K = 3 (k cos²θ − (f/r) sin²θ), c0 = sqrt(K/m).
ld c0_formula(ld n, ld a, ld g, ld m, ld z, bool tangential = true) {
  const Bond b = bond_for_load(n, a, m * g * z / 3);
  return std::sqrt(3 * (b.k * b.cos2 - (tangential ? b.f / b.r * b.sin2 : 0)) / m);
}

// The prefactor that puts the bottom overlap at δ: a n δ^(n−1) cos θ(δ) = m g (H − 1)/3.
double a_for_bottom_overlap(double n, double g, double m, int H, ld delta) {
  return double(m * g * (H - 1) / 3.0L / vertical_force(n, 1, delta));
}

// max |net force on a free grain| / max contact force. Each contact pushes its grains apart along its
// stored bond vector d0 with a n δ^(n−1): from the geometry, δ = r_c − |d0| (what the stored bond vectors
// balance), or with the stored reference overlap δ0 along d0/r0 (what a stepper's static forces are).
double net_force_residual(const Lattice3DGeometry& geo, ld n, ld a, ld g, ld m, bool from_geometry) {
  const std::size_t N = geo.grain_count();
  std::vector<ld> fx(N, 0), fy(N, 0), fz(N, 0);
  ld fmax = 0;
  for (std::size_t c = 0; c < geo.contact_count(); ++c) {
    const ld dx = geo.d0x[c], dy = geo.d0y[c], dz = geo.d0z[c], len = std::sqrt(dx * dx + dy * dy + dz * dz);
    const ld r = from_geometry ? len : ld(geo.r0[c]), delta = from_geometry ? 1 - len : ld(geo.delta0[c]);
    if (delta <= 0) continue;
    const ld f = a * n * std::pow(delta, n - 1);
    fmax = std::max(fmax, f);
    fx[geo.cb[c]] += f * dx / r, fy[geo.cb[c]] += f * dy / r, fz[geo.cb[c]] += f * dz / r;
    fx[geo.ca[c]] -= f * dx / r, fy[geo.ca[c]] -= f * dy / r, fz[geo.ca[c]] -= f * dz / r;
  }
  ld worst = 0;
  for (std::size_t i = std::size_t(geo.width * geo.breadth); i < N; ++i)  // above the fixed bottom layer
    worst = std::max(worst, std::sqrt(fx[i] * fx[i] + fy[i] * fy[i] + (fz[i] - m * g) * (fz[i] - m * g)));
  return double(worst / fmax);
}

int layer_of(const Lattice3DGeometry& geo, int grain) { return grain / (geo.width * geo.breadth); }

// Periodic image nearest to zero.
double fold(double d, double box) { return d - box * std::round(d / box); }

struct Shape {
  int W, B, H;
  double g, m;
};
// The smallest column (W = 3), the 4 × 4 and the common 8 × 8 cross-section; one case with
// m ≠ 1 and another g, so that a builder mixing up mass and gravity cannot pass.
const Shape kShapes[] = {{4, 4, 30, 0.01, 1.0}, {3, 6, 60, 0.004, 2.5}, {8, 8, 200, 0.01, 1.0}};
const Stacking kStackings[] = {Stacking::Fcc, Stacking::Hcp};
const char* name(Stacking st) { return st == Stacking::Fcc ? "fcc" : "hcp"; }

// Calls check(shape, geometry) for every shape and stacking, built with n = 5/2, a = 1e4.
template <class Check>
void for_each_column(Check&& check) {
  for (const Shape& sh : kShapes)
    for (Stacking st : kStackings) {
      INFO(name(st) << " " << sh.W << "×" << sh.B << "×" << sh.H);
      check(sh, build_lattice_3d(sh.W, sh.B, sh.H, st, ContactLaw{2.5, 1e4}, sh.g, sh.m));
    }
}
}  // namespace

// With δ_max = 0.03 the overlaps r_c − |d0| of the stored geometry resolve each force to (n − 1) ε/δ_max
// ≤ 7e-14 of the largest (measured: at most 1.3e-13, n = 10, a grain summing twelve bonds), under the issue's
// 1e-12; a load per bond of z + 1 instead of z layers, or the 2D reach r_c/2 in the overlap solver, fails it by
// orders of magnitude (both tried by hand). A bond to the wrong grain is the geometry test's to catch.
TEST_CASE("3D ground state: net force on every free grain below 1e-12 of the largest contact force (n = 2, 5/2, "
          "3, 6, 10, fcc and hcp)") {
  double worst = 0;
  for (const Shape& sh : kShapes)
    for (Stacking st : kStackings)
      for (double n : kNs) {
        const double a = a_for_bottom_overlap(n, sh.g, sh.m, sh.H, 0.03L);
        const Lattice3DGeometry geo = build_lattice_3d(sh.W, sh.B, sh.H, st, ContactLaw{n, a}, sh.g, sh.m);
        const double rg = net_force_residual(geo, n, a, sh.g, sh.m, true);
        const double r0 = net_force_residual(geo, n, a, sh.g, sh.m, false);
        INFO(name(st) << " " << sh.W << "×" << sh.B << "×" << sh.H << ", n = " << n << ", a = " << a
                      << ": residual " << rg << " (geometry), " << r0 << " (reference overlaps)");
        CHECK(rg < 1e-12);
        CHECK(r0 < 1e-12);
        CHECK(*std::max_element(geo.delta0.begin(), geo.delta0.end()) == Approx(0.03).epsilon(1e-9));
        worst = std::max({worst, rg, r0});
        std::printf("3D residual %s %d×%d×%d n = %g: %.2e (geometry), %.2e (reference overlaps)\n", name(st), sh.W,
                    sh.B, sh.H, n, rg, r0);
      }
  std::printf("3D ground state: worst residual %.2e of the largest contact force\n", worst);
}

// physics.md's independent check: 4 × 4 × 30, n = 5/2, a = 1e4, where δ_max is only 2.8e-4. The stored
// geometry then resolves the forces to the round-off of its overlaps, (n − 1) ε/δ_max = 1.2e-12 of the largest
// (measured 1.6e-12; bounded by 20 of them, as in test_ground_state.cpp); the reference overlaps balance to
// 5.8e-15.
TEST_CASE("physics.md's 3D check case (4 × 4 × 30, n = 5/2, a = 1e4): balanced to the round-off of its "
          "overlaps, 1e-12 with the reference overlaps") {
  for (Stacking st : kStackings) {
    const Lattice3DGeometry geo = build_lattice_3d(4, 4, 30, st, ContactLaw{2.5, 1e4}, 0.01, 1.0);
    const double dmax = *std::max_element(geo.delta0.begin(), geo.delta0.end());
    const double rg = net_force_residual(geo, 2.5, 1e4, 0.01, 1.0, true);
    const double r0 = net_force_residual(geo, 2.5, 1e4, 0.01, 1.0, false);
    INFO(name(st) << ": δ_max = " << dmax << ", residual " << rg << " (geometry), " << r0 << " (reference overlaps)");
    CHECK(rg < 20 * 1.5 * 2.220446e-16 / dmax);
    CHECK(r0 < 1e-12);
    std::printf("physics.md case %s 4×4×30 n = 5/2 a = 1e4: δ_max %.3g, residual %.2e (geometry), %.2e (reference "
                "overlaps)\n",
                name(st), dmax, rg, r0);
  }
}

TEST_CASE("3D contacts: each free grain has 12 (3 below, 6 in its layer, 3 above), the top layer 9, the fixed "
          "bottom 3 above, no pair twice, sorted by the layer of a") {
  for_each_column([](const Shape& sh, const Lattice3DGeometry& geo) {
    const int per_layer = sh.W * sh.B, N = per_layer * sh.H;
    REQUIRE(int(geo.grain_count()) == N);
    std::vector<int> below(N, 0), in_layer(N, 0), above(N, 0);
    std::set<std::pair<int, int>> pairs;
    REQUIRE(int(geo.contact_layer_begin.size()) == sh.H + 1);
    CHECK(geo.contact_layer_begin.front() == 0);
    CHECK(geo.contact_layer_begin.back() == int(geo.contact_count()));
    for (int layer = 0; layer < sh.H; ++layer)
      for (int c = geo.contact_layer_begin[layer]; c < geo.contact_layer_begin[layer + 1]; ++c) {
        const int a = geo.ca[c], b = geo.cb[c];
        REQUIRE(layer_of(geo, a) == layer);
        REQUIRE((layer_of(geo, b) == layer || layer_of(geo, b) == layer + 1));
        CHECK(a != b);
        CHECK(pairs.insert({std::min(a, b), std::max(a, b)}).second);
        if (layer_of(geo, b) == layer) {
          ++in_layer[a], ++in_layer[b];
          CHECK(geo.d0z[c] == 0.0);
        } else {
          ++above[a], ++below[b];
          CHECK(geo.d0z[c] > 0.0);
        }
      }
    for (int i = 0; i < N; ++i) {
      const int layer = layer_of(geo, i);
      INFO("grain " << i << " in layer " << layer);
      CHECK(below[i] == (layer == 0 ? 0 : 3));
      CHECK(in_layer[i] == (layer == 0 ? 0 : 6));
      CHECK(above[i] == (layer == sh.H - 1 ? 0 : 3));
      if (layer > 0) CHECK(below[i] + in_layer[i] + above[i] == (layer == sh.H - 1 ? 9 : 12));
    }
  });
}

TEST_CASE("3D geometry: in-layer contacts are r_c long, bonds between layers reach r_c/√3 sideways and are "
          "r_c − δ long, and every bond vector is the nearest image of the positions' difference") {
  for_each_column([](const Shape& sh, const Lattice3DGeometry& geo) {
    CHECK(geo.box_x == sh.W * 1.0);
    CHECK(std::fabs(geo.box_y - sh.B * std::sqrt(3.0L) / 2) < 1e-14);
    for (std::size_t c = 0; c < geo.contact_count(); ++c) {
      const int a = geo.ca[c], b = geo.cb[c];
      INFO("contact " << c << ": " << a << " → " << b);
      const ld dx = geo.d0x[c], dy = geo.d0y[c], dz = geo.d0z[c];
      const ld len = std::sqrt(dx * dx + dy * dy + dz * dz), reach = std::sqrt(dx * dx + dy * dy);
      // Positions: x, y within the box; the bond vector is their difference, folded, to round-off of
      // coordinates ≤ 8 (x is exact: multiples of r_c/2), and in z to an ulp of the height.
      CHECK(std::fabs(fold(geo.x0[b] - geo.x0[a], geo.box_x) - geo.d0x[c]) < 1e-14);
      CHECK(std::fabs(fold(geo.y0[b] - geo.y0[a], geo.box_y) - geo.d0y[c]) < 1e-14);
      CHECK(std::fabs((geo.z0[b] - geo.z0[a]) - geo.d0z[c]) <= 2.3e-16 * geo.z0[b]);
      if (dz == 0) {
        CHECK(std::fabs(len - 1) < 4e-16);  // exactly r_c, to the round-off of √3/2
        CHECK(geo.delta0[c] == 0.0);
        CHECK(geo.r0[c] == 1.0);
      } else {
        CHECK(std::fabs(reach - 1 / std::sqrt(3.0L)) < 4e-16);
        CHECK(std::fabs(len - geo.r0[c]) < 4e-16);
        CHECK(std::fabs(ld(geo.r0[c]) + geo.delta0[c] - 1) < 2.3e-16);
        // The spacing of physics.md: h = sqrt((r_c − δ)² − r_c²/3).
        const ld r = 1 - ld(geo.delta0[c]);
        CHECK(std::fabs(dz - std::sqrt(r * r - kRho2)) < 1e-15);
      }
    }
    for (std::size_t i = 0; i < geo.grain_count(); ++i) {
      CHECK((geo.x0[i] >= 0 && geo.x0[i] < geo.box_x));
      CHECK((geo.y0[i] >= 0 && geo.y0[i] < geo.box_y));
    }
    // z0 is summed layer by layer in order: each layer is the one below plus its spacing, rounded once.
    const int per_layer = sh.W * sh.B;
    for (int layer = 0; layer + 1 < sh.H; ++layer)
      for (int j = 0; j < per_layer; ++j)
        CHECK(geo.z0[(layer + 1) * per_layer + j] == geo.z0[layer * per_layer] + geo.layer_h[layer]);
  });
}

namespace {
// Smallest horizontal distance (nearest periodic image) from grain i to any grain of `layer`.
double nearest_in_layer(const Lattice3DGeometry& geo, int i, int layer) {
  const int per_layer = geo.width * geo.breadth;
  double best = 1e300;
  for (int j = layer * per_layer; j < (layer + 1) * per_layer; ++j)
    best = std::min(best, std::hypot(fold(geo.x0[j] - geo.x0[i], geo.box_x), fold(geo.y0[j] - geo.y0[i], geo.box_y)));
  return best;
}
}  // namespace

TEST_CASE("Stacking: fcc layers run A B C A B C (period 3), hcp A B A B (period 2), each layer sits in the "
          "hollows of the one below") {
  const double t = 1 / (2 * std::sqrt(3.0));  // y part of the shift (r_c/2, r_c/(2√3)) between sites A, B, C
  for (Stacking st : kStackings)
    for (auto [W, B] : {std::pair{4, 4}, std::pair{8, 8}, std::pair{3, 6}}) {
      INFO(name(st) << " " << W << "×" << B);
      const int H = 13, per_layer = W * B;
      const Lattice3DGeometry geo = build_lattice_3d(W, B, H, st, ContactLaw{2.5, 1e4}, 0.01, 1.0);
      for (int layer = 0; layer < H; ++layer) {
        // Site of the layer from its first grain (row 0, col 0): at k (r_c/2, r_c/(2√3)), k = 0, 1, 2.
        const int k = int(std::lround(geo.y0[layer * per_layer] / t));
        CHECK(k == (st == Stacking::Fcc ? layer % 3 : layer % 2));
        CHECK(std::fabs(geo.y0[layer * per_layer] - k * t) < 1e-15);
        CHECK(geo.x0[layer * per_layer] == 0.5 * k);
        if (layer + 1 == H) continue;
        const int period = st == Stacking::Fcc ? 3 : 2;
        for (int j = 0; j < per_layer; ++j) {
          const int i = layer * per_layer + j;
          // One layer up: every grain over a hollow, r_c/√3 from its nearest neighbour below.
          CHECK(std::fabs(nearest_in_layer(geo, i, layer + 1) - 1 / std::sqrt(3.0)) < 1e-14);
          // Two up: right above in hcp, over the third site in fcc.
          const double two_up = st == Stacking::Hcp ? 0.0 : 1 / std::sqrt(3.0);
          if (layer + 2 < H) CHECK(nearest_in_layer(geo, i, layer + 2) == Approx(two_up).margin(1e-14));
          if (layer + period < H) {  // the same layer again, bitwise, one period up
            CHECK(geo.x0[i + period * per_layer] == geo.x0[i]);
            CHECK(geo.y0[i + period * per_layer] == geo.y0[i]);
          }
        }
      }
    }
}

// The load per bond is what fixes the depth convention: 1/(z + 1) in the load is ≥ 5e-5 in c0 at
// z = 3000 for n = 5/2, far outside the 1e-12 to which the two sides agree (both double-precision closed
// forms, ~1e-15 apart).
TEST_CASE("3D sum rule and depth convention: the bonds above the layer at depth z carry z grains per lattice "
          "column, and c0_lattice_3d(z) is theirs") {
  const int W = 4, B = 4, H = 3001;
  const double g = 0.01, m = 1.0;
  struct Case {
    double n, a;
  };
  for (Case cs : {Case{2.5, 1e4}, Case{3, 1e5}, Case{6, 1e8}}) {
    const ContactLaw law{cs.n, cs.a};
    const Lattice3DGeometry geo = build_lattice_3d(W, B, H, Stacking::Fcc, law, g, m);
    for (int z : {1, 10, 100, 300, 1000, 3000}) {
      INFO("n = " << cs.n << ", z = " << z);
      const int layer = H - 1 - z;  // z layers above it
      const int c = geo.contact_layer_begin[layer] + (layer >= 1 ? 3 * W * B : 0);  // its first bond to the layer above
      REQUIRE(layer_of(geo, geo.ca[c]) == layer);
      REQUIRE(layer_of(geo, geo.cb[c]) == layer + 1);
      // What the bond carries, from its own overlap and direction: 3 a n δ^(n−1) cos θ / (m g) = z.
      const ld d = geo.delta0[c], r = geo.r0[c], f = cs.n * cs.a * std::pow(d, cs.n - 1.0L), k = f * (cs.n - 1) / d;
      const ld cos2 = ld(geo.d0z[c]) * geo.d0z[c] / (r * r), sin2 = 1 - cos2;
      CHECK(double(3 * f * std::sqrt(cos2) / (m * g)) == Approx(double(z)).epsilon(1e-12));
      const Bond ref = bond_for_load(cs.n, cs.a, m * g * z / 3.0L);
      CHECK(std::fabs(d / ref.delta - 1) < 1e-12);
      // c0(z): the formula of physics.md, and the plane-wave stiffness of that built bond.
      const double c0 = c0_lattice_3d(law, g, m, z);
      CHECK(std::fabs(c0 / c0_formula(cs.n, cs.a, g, m, z) - 1) < 1e-12);
      CHECK(std::fabs(c0 / std::sqrt(3 * (k * cos2 - f / r * sin2) / m) - 1) < 1e-12);
      CHECK(std::fabs(c0 / c0_formula(cs.n, cs.a, g, m, z + 1) - 1) > 1e-5);
    }
  }
}

// physics.md quotes the 3D values to 4 digits; the tangential term −(f/r) sin²θ moves them by ~1e-4
// relative, so the formula is also checked with and without it at 1e-12.
TEST_CASE("3D c0(z) equals physics.md's formula to 1e-12 (with its pre-stress term, which moves it by more) and "
          "its values 43.60/52.34/63.91/76.61 at z = 100/300/1000/3000") {
  const ContactLaw law{2.5, 1e4};
  const std::pair<int, double> quoted[] = {{100, 43.60}, {300, 52.34}, {1000, 63.91}, {3000, 76.61}};
  for (auto [z, value] : quoted) {
    const double c0 = c0_lattice_3d(law, 0.01, 1.0, z);
    const ld with = c0_formula(2.5, 1e4, 0.01, 1.0, z), without = c0_formula(2.5, 1e4, 0.01, 1.0, z, false);
    INFO("z = " << z << ": c0 = " << c0 << ", formula " << double(with) << ", without the tangential term "
                << double(without));
    CHECK(std::fabs(with - value) < 0.005);
    CHECK(std::fabs(c0 / with - 1) < 1e-12);
    CHECK(std::fabs(c0 / without - 1) > 1e-5);
    std::printf("3D c0(%d) = %.4f layers per time (physics.md %.2f; without the tangential term %.4f)\n", z, c0, value,
                double(without));
  }
  // Mass and gravity enter as the load m g z and the inertia m.
  CHECK(c0_lattice_3d(law, 0.004, 2.5, 300) == Approx(double(c0_formula(2.5, 1e4, 0.004, 2.5, 300))).epsilon(1e-12));
  CHECK(c0_lattice_3d(law, 0.01, 1.0, 0) == 0.0);
}

namespace {
// The peak of a n δ^(n−1) cos θ on (0, 1 − 1/√3) by golden section on the function itself (unimodal).
ld capacity_by_golden_section(ld n, ld a) {
  ld lo = 0, hi = 1 - std::sqrt(kRho2);
  const ld phi = (std::sqrt(5.0L) - 1) / 2;
  for (int i = 0; i < 300; ++i) {
    const ld x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
    if (vertical_force(n, a, x1) < vertical_force(n, a, x2)) lo = x1;
    else hi = x2;
  }
  return vertical_force(n, a, 0.5L * (lo + hi));
}
}  // namespace

TEST_CASE("3D bond capacity: lattice3d_max_bond_load is the peak of a n δ^(n−1) cos θ, a column loading its "
          "bottom bonds to 0.999 of it builds, 1.001 is refused as having no ground state") {
  for (double n : kNs) {
    const ContactLaw law{n, 1.0};
    const ld peak = capacity_by_golden_section(n, 1.0);
    INFO("n = " << n << ": peak " << double(peak) << ", program " << lattice3d_max_bond_load(law));
    CHECK(std::fabs(lattice3d_max_bond_load(law) / peak - 1) < 1e-12);
    // The layers: H = 11 with g set so that the bottom bonds carry m g (H − 1)/3 = fraction × peak.
    const int H = 11;
    auto g_for = [&](double fraction) { return double(3 * fraction * peak / (H - 1)); };
    const Lattice3DGeometry geo = build_lattice_3d(4, 4, H, Stacking::Hcp, law, g_for(0.999), 1.0);
    CHECK(net_force_residual(geo, n, 1.0, g_for(0.999), 1.0, true) < 1e-12);  // Newton holds near the peak too
    CHECK_THROWS_WITH(build_lattice_3d(4, 4, H, Stacking::Hcp, law, g_for(1.001), 1.0),
                      Contains("column.grains = 11") && Contains("no ground state exists"));
    CHECK_THROWS_AS(lattice3d_overlap_for_load(law, double(1.001 * peak)), std::invalid_argument);
    CHECK(lattice3d_overlap_for_load(law, 0.0) == 0.0);
  }
}

TEST_CASE("3D builder refuses W < 3, odd B, B < 4 and H < 2, naming the key and the reason") {
  const ContactLaw law{2.5, 1e4};
  auto build = [&](int W, int B, int H) { return build_lattice_3d(W, B, H, Stacking::Fcc, law, 0.01, 1.0); };
  CHECK_THROWS_AS(build(2, 4, 10), std::invalid_argument);
  CHECK_THROWS_WITH(build(2, 4, 10), Contains("column.width = 2") && Contains("at least 3"));
  CHECK_THROWS_WITH(build(4, 5, 10), Contains("column.breadth = 5") && Contains("even"));
  CHECK_THROWS_WITH(build(4, 2, 10), Contains("column.breadth = 2") && Contains("twice"));
  CHECK_THROWS_WITH(build(4, 4, 1), Contains("column.grains = 1") && Contains("at least 2 layers"));
  CHECK_THROWS_WITH(build_lattice_3d(4, 4, 10, Stacking::Fcc, law, 0.01, 0.0), Contains("physics.mass"));
  // The smallest accepted column: one free layer on the fixed bottom (a = 1 for an overlap of 0.01, which
  // the geometry resolves to 1e-13 of the force).
  const Lattice3DGeometry geo = build_lattice_3d(3, 4, 2, Stacking::Fcc, ContactLaw{2.5, 1.0}, 0.01, 1.0);
  CHECK(geo.contact_count() == std::size_t(3 * 3 * 4 + 3 * 3 * 4));  // 3WB bonds up, 3WB pairs in the free layer
  CHECK(net_force_residual(geo, 2.5, 1.0, 0.01, 1.0, true) < 1e-12);
}
