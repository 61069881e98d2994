#include "builder/lattice_3d.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace gp {

namespace {

// Within a layer, grain (col, row) sits at the lattice point u a1 + v a2 with a1 = (r_c, 0),
// a2 = (r_c/2, (√3/2) r_c), u = col − ⌊row/2⌋, v = row (odd rows are offset by r_c/2 in x).
// A layer at stacking site k ∈ {A, B, C} = {0, 1, 2} is shifted by k s, s = (a1 + a2)/3 =
// (r_c/2, r_c/(2√3)): s is the centroid of the triangle (0, a1, a2), a hollow of the layer below.
int floor_div(int a, int b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0))); }
int floor_mod(int a, int b) { return a - b * floor_div(a, b); }

int stacking_site(Stacking st, int layer) { return st == Stacking::Fcc ? layer % 3 : layer % 2; }

// The peak of a bond's vertical capacity a n δ^(n−1) cos θ(δ): the root of its log-derivative
// (n − 1)/δ − sin²θ/(r cos²θ), which falls strictly from +∞ at δ = 0 to −∞ at the geometric
// limit r_c − δ = r_c/√3, so bisection finds it to the last bit.
struct CapacityPeak {
  double delta, load;
};
CapacityPeak capacity_peak(const ContactLaw& law, double r_c) {
  const double rho = r_c / std::sqrt(3.0), n = law.n;
  auto slope = [&](double d) {
    const double r = r_c - d, s = rho / r, cos2 = 1.0 - s * s;
    return (n - 1.0) / d - s * s / (r * cos2);
  };
  double lo = 0.0, hi = r_c - rho;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (slope(mid) > 0 ? lo : hi) = mid;
  }
  const double s = rho / (r_c - lo);
  return {lo, law.force(lo) * std::sqrt(1.0 - s * s)};
}

// Root of φ(δ) = (n−1) ln δ + ln cos θ(δ) − ln(T/(a n)) for T at most the capacity peak. φ is
// concave, so Newton started below the root climbs to it monotonically; the start, the root
// with cos θ frozen at its uncompressed √(2/3), is below it because compression lowers cos θ.
double solve_overlap(const ContactLaw& law, double T, double r_c) {
  const double rho = r_c / std::sqrt(3.0), n = law.n, target = std::log(T / (law.a * n));
  double d = std::exp(target / (n - 1.0)) / std::pow(2.0 / 3.0, 0.5 / (n - 1.0));
  for (int it = 0; it < 100; ++it) {
    const double r = r_c - d, s = rho / r, cos2 = 1.0 - s * s;
    const double phi = (n - 1.0) * std::log(d) + 0.5 * std::log(cos2) - target;
    const double next = d - phi / ((n - 1.0) / d - s * s / (r * cos2));
    if (std::fabs(next - d) <= 4e-17 * d) return next;
    d = next;
  }
  return d;
}

void require(bool ok, const std::string& why) {
  if (!ok) throw std::invalid_argument("build_lattice_3d: " + why);
}

}  // namespace

double lattice3d_max_bond_load(const ContactLaw& law, double r_c) { return capacity_peak(law, r_c).load; }

double lattice3d_overlap_for_load(const ContactLaw& law, double T, double r_c) {
  if (T <= 0) return 0.0;
  const CapacityPeak peak = capacity_peak(law, r_c);
  if (T > peak.load)
    throw std::invalid_argument(
        fmt::format("3D bond load {:.6g} is more than a bond can carry: the vertical capacity a n δ^(n−1) cos θ peaks "
                    "at {:.6g} (δ = {:.4g}), beyond which the layers flatten into each other",
                    T, peak.load, peak.delta));
  return solve_overlap(law, T, r_c);
}

double c0_lattice_3d(const ContactLaw& law, double g, double m, double depth, double r_c) {
  if (depth <= 0) return 0.0;
  const double d = lattice3d_overlap_for_load(law, m * g * depth / 3.0, r_c);
  const double r = r_c - d, s = r_c / std::sqrt(3.0) / r, sin2 = s * s, cos2 = 1.0 - sin2;
  const double K = 3.0 * (law.stiffness(d) * cos2 - law.force(d) / r * sin2);
  return std::sqrt(K / m);
}

Lattice3DGeometry build_lattice_3d(int W, int B, int H, Stacking st, const ContactLaw& law, double g, double m,
                                   double r_c) {
  require(W >= 3, fmt::format("column.width = {}: a 3D column needs at least 3 grains along x (with fewer, a grain "
                              "touches the same in-layer neighbour twice across the periodic boundary)",
                              W));
  require(B >= 4 && B % 2 == 0,
          fmt::format("column.breadth = {}: a 3D column needs an even number of rows along y, at least 4 (odd and "
                      "even rows are offset by r_c/2, so an odd B does not close the periodic box, and with B = 2 a "
                      "grain touches the same neighbour twice)",
                      B));
  require(H >= 2, fmt::format("column.grains = {}: a 3D column needs at least 2 layers (the fixed bottom and one free "
                              "layer)",
                              H));
  require(g >= 0 && m > 0,
          fmt::format("physics.g = {}, physics.mass = {}: the ground state needs g ≥ 0 and m > 0", g, m));
  const CapacityPeak peak = capacity_peak(law, r_c);
  const double bottom_load = g * m * double(H - 1) / 3.0;
  require(bottom_load <= peak.load,
          fmt::format("column.grains = {}: the bottom bonds would carry a vertical load g m (H − 1)/3 = {:.6g} each, "
                      "more than the {:.6g} a bond can carry at all (the peak of a n δ^(n−1) cos θ, at δ = {:.4g}, "
                      "beyond which the layers flatten into each other): no ground state exists. Use fewer layers, a "
                      "smaller physics.g or physics.mass, or a larger physics.a",
                      H, bottom_load, peak.load, peak.delta));

  Lattice3DGeometry geo;
  geo.width = W, geo.breadth = B, geo.layers = H, geo.stacking = st, geo.r_c = r_c;
  const double q = 0.5 * std::sqrt(3.0) * r_c;  // row spacing in a layer
  const double t = r_c / (2.0 * std::sqrt(3.0));  // y part of the stacking shift s
  geo.box_x = W * r_c;
  geo.box_y = B * q;
  const int per_layer = W * B, N = per_layer * H;

  // Per layer pair (i, i+1): its 3WB bonds carry the H − 1 − i layers above i, W B m g each.
  geo.layer_delta.resize(H - 1);
  geo.layer_h.resize(H - 1);
  for (int i = 0; i < H - 1; ++i) {
    const double load = g * m * double(H - 1 - i) / 3.0;
    const double d = load > 0 ? solve_overlap(law, load, r_c) : 0.0, r = r_c - d;
    geo.layer_delta[i] = d;
    geo.layer_h[i] = std::sqrt(r * r - r_c * r_c / 3.0);
  }

  geo.x0.resize(N);
  geo.y0.resize(N);
  geo.z0.resize(N);
  double z = 0.0;  // summed layer by layer in order, so each layer's height is exact given the one below
  for (int layer = 0; layer < H; ++layer) {
    const int k = stacking_site(st, layer);
    for (int row = 0; row < B; ++row)
      for (int col = 0; col < W; ++col) {
        const int i = layer * per_layer + row * W + col;
        double x = (col + 0.5 * (row % 2) + 0.5 * k) * r_c;
        if (x >= geo.box_x) x -= geo.box_x;
        geo.x0[i] = x;
        geo.y0[i] = row * q + k * t;
        geo.z0[i] = z;
      }
    if (layer < H - 1) z += geo.layer_h[layer];
  }

  // The grain at lattice point (u, v) of a layer, periodic images folded back. B is even, so a
  // wrap in v shifts x by a whole number of grains.
  auto site = [&](int layer, int u, int v) {
    return layer * per_layer + floor_mod(v, B) * W + floor_mod(u + floor_div(v, 2), W);
  };
  auto add = [&](int a, int b, double dx, double dy, double dz, double delta) {
    geo.ca.push_back(a);
    geo.cb.push_back(b);
    geo.d0x.push_back(dx);
    geo.d0y.push_back(dy);
    geo.d0z.push_back(dz);
    // The solved overlap is the reference, not r_c − |d0|, which would lose ~1e-12 relative
    // precision near the surface where δ ~ 1e-4 (as in 2D).
    geo.r0.push_back(r_c - delta);
    geo.delta0.push_back(delta);
  };
  geo.contact_layer_begin.assign(H + 1, 0);
  for (int layer = 0; layer < H; ++layer) {
    geo.contact_layer_begin[layer] = int(geo.ca.size());
    // In-layer neighbours at +a1, +a2 and +a2 − a1 (the other three list this grain); none in the
    // fixed bottom layer, where they could never act.
    for (int row = 0; layer >= 1 && row < B; ++row)
      for (int col = 0; col < W; ++col) {
        const int u = col - row / 2, v = row, a = site(layer, u, v);
        add(a, site(layer, u + 1, v), r_c, 0.0, 0.0, 0.0);
        add(a, site(layer, u, v + 1), 0.5 * r_c, q, 0.0, 0.0);
        add(a, site(layer, u - 1, v + 1), -0.5 * r_c, q, 0.0, 0.0);
      }
    if (layer == H - 1) continue;
    // The layer above is shifted by +s (A→B, B→C, and C→A, which is +s − a1 − a2) or by −s
    // (hcp's B→A). Shifted by σ s, the grain at (u, v) above rests on base, base + σ a1 and
    // base + σ a2 below, at bond vectors σ s, σ (s − a1), σ (s − a2). Their horizontal parts sum
    // to exactly zero (r_c/2 − r_c/2, t + t − 2t).
    const int shift = stacking_site(st, layer + 1) - stacking_site(st, layer);  // +1, −2 (fcc) or ±1 (hcp)
    const int sigma = (shift == 1 || shift == -2) ? 1 : -1;
    const int fold = shift == -2 ? -1 : (shift == 2 ? 1 : 0);
    const double d = geo.layer_delta[layer], h = geo.layer_h[layer];
    for (int row = 0; row < B; ++row)
      for (int col = 0; col < W; ++col) {
        const int u = col - row / 2 + fold, v = row + fold, up = site(layer + 1, col - row / 2, row);
        add(site(layer, u, v), up, sigma * 0.5 * r_c, sigma * t, h, d);
        add(site(layer, u + sigma, v), up, -sigma * 0.5 * r_c, sigma * t, h, d);
        add(site(layer, u, v + sigma), up, 0.0, -sigma * 2.0 * t, h, d);
      }
  }
  geo.contact_layer_begin[H] = int(geo.ca.size());
  return geo;
}

}  // namespace gp
