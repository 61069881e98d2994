// `grainpulse figures --quick`, Figs. 7–7e and 8–8b: the spectra measured on the pulse and its
// wake in 1D and 2D and the 2ω0 verdict, and ξ(z) for n = 5/2, 3, 6, 10 and v = 0.1, 0.3, 1 in
// 1D and 2D — Π and Φ per curve, the exponential sum's α and β, the power-law test, the shallow
// limit and the a-sensitivity of Fig. 7. Every prediction is computed here from the formulas;
// every band says what was measured and why it is as wide as it is. The bands are the quick
// set's own: its columns are shorter (dt, set by the stiffest contact, and the front's sampling
// differ), which moves ξ by a median 0.2 % (1D) / 0.5 % (2D) against the full set, up to 3 % / 6 %
// at z ≈ 35–46 where the strong pulse's fastest grain hops between lobes (its c jitters by 1–4 %
// there); the spectra's ω99 agree to 0.2 % (measured).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../reference/c0_reference.hpp"
#include "quick_figures.hpp"

using nlohmann::json;

namespace {

const json& figures() {
  const auto& q = gp::test::quick_figures();
  REQUIRE(q.rc == 0);
  REQUIRE(q.j.is_object());
  return q.j;
}

double num(const json& j) { return j.is_number() ? j.get<double>() : NAN; }

// Ordinary least squares of y on the columns of X (normal equations, 2 or 3 columns), with the
// standard error of the last coefficient: written out here, independent of the program's fits.
struct Ols {
  std::vector<double> c;
  double last_err = NAN;
};
Ols ols(const std::vector<std::vector<double>>& X, const std::vector<double>& y) {
  const std::size_t p = X.front().size(), n = y.size();
  std::vector<std::vector<double>> A(p, std::vector<double>(p + 1, 0.0));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t r = 0; r < p; ++r) {
      for (std::size_t c = 0; c < p; ++c) A[r][c] += X[i][r] * X[i][c];
      A[r][p] += X[i][r] * y[i];
    }
  // Gauss–Jordan on [XᵀX | Xᵀy | I] for the solution and the last diagonal of (XᵀX)⁻¹.
  std::vector<std::vector<double>> M(p, std::vector<double>(2 * p + 1, 0.0));
  for (std::size_t r = 0; r < p; ++r) {
    for (std::size_t c = 0; c <= p; ++c) M[r][c] = A[r][c];
    M[r][p + 1 + r] = 1.0;
  }
  for (std::size_t k = 0; k < p; ++k) {
    std::size_t piv = k;
    for (std::size_t r = k + 1; r < p; ++r)
      if (std::fabs(M[r][k]) > std::fabs(M[piv][k])) piv = r;
    std::swap(M[k], M[piv]);
    for (std::size_t r = 0; r < p; ++r) {
      if (r == k) continue;
      const double f = M[r][k] / M[k][k];
      for (std::size_t c = k; c < 2 * p + 1; ++c) M[r][c] -= f * M[k][c];
    }
  }
  Ols out;
  for (std::size_t r = 0; r < p; ++r) out.c.push_back(M[r][p] / M[r][r]);
  double ssr = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double m = 0;
    for (std::size_t r = 0; r < p; ++r) m += out.c[r] * X[i][r];
    ssr += (y[i] - m) * (y[i] - m);
  }
  out.last_err = std::sqrt(ssr / double(n - p) * M[p - 1][2 * p] / M[p - 1][p - 1]);
  return out;
}

// ξ points of one curve in [from, to].
void xi_in(const json& curve, double from, double to, std::vector<double>& z, std::vector<double>& xi) {
  z.clear(), xi.clear();
  for (const auto& p : curve["xi"])
    if (num(p["z"]) >= from * (1 - 1e-9) && num(p["z"]) <= to * (1 + 1e-9)) z.push_back(num(p["z"])), xi.push_back(num(p["xi"]));
}

// Slope of ln ξ on ln z over [z0, z1], with its error.
Ols log_slope(const json& curve, double z0, double z1) {
  std::vector<double> z, xi, y;
  std::vector<std::vector<double>> X;
  xi_in(curve, z0, z1, z, xi);
  for (std::size_t i = 0; i < z.size(); ++i) X.push_back({1.0, std::log(z[i])}), y.push_back(std::log(xi[i]));
  return ols(X, y);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Figs. 8, 8b

// ω0 is written out here (tests/reference: the sum rule in 1D, the per-bond rule with the
// pre-stress term in 2D), as is the surface's 2ω0(z = 1). Measured (quick = full set):
//   pulse ω99/2ω0(z), z = 100 … 1600: 1D 0.602, 0.448, 0.327, 0.237, 0.174; 2D 0.636, 0.475,
//     0.348, 0.252, 0.183. ω99 ∝ z^p: p = −0.284 ± 0.004 (1D), −0.284 ± 0.005 (2D); Eq. (16)'s
//     edge 2ω0 ∝ z^(1/6). Band: p = −0.284 ± 0.015 (3× the 2D fit error; the ±4τ/±8τ windows
//     move ω99 by ≤ 0.6 %, p by < 0.002), 0.45 below Eq. (16)'s exponent.
//   pulse power above ω0(z): 3.0e-2 / 3.8e-2 (1D / 2D, z = 100) → 1.2e-8 / 4.1e-8 (z = 1600);
//     Eq. (16): 2/3. Bands < 0.06 at z = 100, < 1e-6 at z = 1600. Above 2ω0(z): 9e-5 / 1.8e-4 →
//     1e-10: bands < 1e-3 and < 1e-8 (Eq. 16 and a harmonic chain: 0; the paper says a finite-
//     depth spectrum has power above 2ω0).
//   wake ω99 / 2ω0(z = 1): 1D 0.974–0.982, 2D 0.930–0.995 (z = 100–800; at 1600 the quick record
//     ends within 20 FWHM of the passage); its depth exponent −0.002 ± 0.002 (1D), −0.026 ±
//     0.016 (2D). Bands 0.88–1.05 (the measured range ± 0.05) and |p| < 0.06 (Eq. 16: the wake of
//     a harmonic chain at depth z would reach 2ω0(z) = z^(1/6) × 2ω0(1), 2.15× at z = 100).
//   passage window: holds the pulse, not clipped; the wake after it carries 0.5–0.8 % of the
//     pulse's Σ v² dt (band < 2 %); ω99 with the window ±4τ or ±8τ within 0.6 % of ±6τ (band 1.5 %).
TEST_CASE("figures --quick, Figs. 8/8b: in 1D and 2D the pulse's 99 % frequency falls as z^(−0.284 ± 0.015) while Eq. (16)'s 2ω0(z) rises as z^(1/6), the wake's stays at 0.88–1.05 × the surface's 2ω0(z = 1), and the figures say the spectra do not approach 2ω0(z)") {
  const json& j = figures();
  const gp::ref::Law L{2.5, 1e4};
  for (int dim : {1, 2}) {
    const json& rows = j[dim == 1 ? "spectra" : "spectra_2d"];
    const json& verdict = j["spectra_verdict"][dim == 1 ? "1d" : "2d"];
    REQUIRE(rows.size() == 5);
    auto omega0 = [&](double load) { return dim == 1 ? gp::ref::c0_1d(L, 0.01, 1.0, load) : gp::ref::c0_2d(L, 0.01, 1.0, load); };
    const double surface = 2 * omega0(1.0);
    CHECK(num(verdict["surface_2omega0"]) == Approx(surface).epsilon(1e-9));
    std::vector<double> zs, w99;
    double last_ratio = 2;
    for (const auto& d : rows) {
      const double z = num(d["z"]), w0 = omega0(z);
      const json &p = d["pulse"], &w = d["wake"];
      INFO(dim << "D z = " << z << ": pulse " << p.dump() << "\nwake " << w.dump());
      CHECK(num(d["omega0"]) == Approx(w0).epsilon(1e-9));
      CHECK_FALSE(p["clipped"].get<bool>());
      const double ratio = num(p["omega_99"]) / (2 * w0);
      CHECK(ratio < last_ratio);
      last_ratio = ratio;
      zs.push_back(z), w99.push_back(num(p["omega_99"]));
      for (const auto& alt : p["omega_99_window_4tau_8tau"]) CHECK(std::fabs(num(alt) / num(p["omega_99"]) - 1) < 0.015);
      CHECK(num(p["fraction_above_omega0"]) < (z < 150 ? 0.06 : z > 1000 ? 1e-6 : 1.0));
      CHECK(num(p["fraction_above_2omega0"]) < (z < 150 ? 1e-3 : z > 1000 ? 1e-8 : 1.0));
      if (z < 1000) {
        REQUIRE(w.is_object());
        CHECK(num(w["omega_99"]) / surface > 0.88);
        CHECK(num(w["omega_99"]) / surface < 1.05);
        CHECK(num(w["energy_over_pulse"]) < 0.02);
      }
    }
    CHECK(last_ratio < 0.25);  // z = 1600; Eq. (16): 0.9999
    std::vector<std::vector<double>> X;
    std::vector<double> y;
    for (std::size_t i = 0; i < zs.size(); ++i) X.push_back({1.0, std::log(zs[i])}), y.push_back(std::log(w99[i]));
    const double p = ols(X, y).c[1];
    INFO(dim << "D: pulse ω99 ∝ z^" << p << "; figures.json says " << verdict["pulse_omega99_exponent"] << "; wake exponent " << verdict["wake_omega99_exponent"]);
    CHECK(std::fabs(p + 0.284) < 0.015);
    CHECK(num(verdict["pulse_omega99_exponent"]) == Approx(p).epsilon(1e-9));
    CHECK(std::fabs(num(verdict["wake_omega99_exponent"])) < 0.06);
    CHECK(num(verdict["cutoff_exponent"]) == Approx(1.0 / 6.0).epsilon(1e-12));
    CHECK_FALSE(verdict["approaches_2omega0"].get<bool>());
  }
  // 2D: the plane wave stays a plane wave (sideways kinetic energy measured 0 exactly: the
  // lattice and the kick are symmetric to round-off); band 1e-12 of the injected ~1e-3.
  CHECK(num(j["figures"]["fig8"]["run_2d"]["sideways_ke_max"]) < 1e-15);
}

// ---------------------------------------------------------------------------------------------
// Figs. 7–7e

// Π = v² a^(1/(n−1)) / g^(n/(n−1)) and Φ = a^(1/n) v^(2(n−1)/n) / g written out here; a^(1/n)
// is the same for every n (a = 3.6e5^(n/3)), so Φ(v = 1) = 3.6e5^(1/3)/0.01 = 7114 for every law.
TEST_CASE("figures --quick, Fig. 7b/7c: every ξ(z) curve (1D and 2D, n = 5/2, 3, 6, 10, v = 0.1, 0.3, 1) carries its Π and Φ, and Φ(v = 1) is 7114 for every n") {
  const json& j = figures();
  int curves = 0;
  for (const char* dim : {"1d", "2d"}) {
    const json& grid = j["figures"]["fig7"]["grid"][dim];
    REQUIRE(grid.size() == 12);
    std::map<double, int> per_n;
    for (const auto& c : grid) {
      const double n = num(c["n"]), v = num(c["v_impact"]), a = num(c["a"]), g = 0.01;
      INFO(dim << " n = " << n << " v = " << v << " a = " << a);
      CHECK(a == Approx(std::pow(3.6e5, n / 3.0)).epsilon(1e-12));
      CHECK(num(c["Pi"]) == Approx(v * v * std::pow(a, 1 / (n - 1)) / std::pow(g, n / (n - 1))).epsilon(1e-12));
      CHECK(num(c["Phi"]) == Approx(std::pow(a, 1 / n) * std::pow(v, 2 * (n - 1) / n) / g).epsilon(1e-9));
      if (v == 1.0) CHECK(num(c["Phi"]) == Approx(std::cbrt(3.6e5) / 0.01).epsilon(1e-9));
      CHECK(c["xi"].size() >= 30);  // 16 per decade from z = 3: quick 1D to 2400 (47 points), 2D to 400 (35)
      ++per_n[n], ++curves;
    }
    CHECK(per_n == std::map<double, int>{{2.5, 3}, {3.0, 3}, {6.0, 3}, {10.0, 3}});
  }
  CHECK(curves == 24);
}

// Is ξ a power law? Over the fit range (quick: z = 30–2400 in 1D, 30–400 in 2D) the test fits
// ln ξ = c0 + c1 ln z + c2 (ln z)² itself: a power law has c2 = 0. Measured in 1D: c2 = −0.018 …
// −0.078, 14–90 times its nominal error (neighbouring ξ share part of their c(z) windows, so the
// true error is ~√3 larger): band |c2| > 8σ, c2 < 0 (the slope steepens with depth). The log
// slope over the first and over the last half decade of the range: measured to steepen by 0.11
// (n = 10, v = 1) … 0.48 (n = 5/2, v = 0.1), band > 0.08 and beyond 5σ of the two slopes' errors.
// In 2D over 1.1 decades |c2| is 1.7σ (n = 10, v = 1) … 27σ, beyond 3σ for 11 of the 12 curves
// (band ≥ 8 of 12: n = 6 and 10 at v = 1 are not decided over 30–400 rows).
// The program's own curvature (figures.json) must equal this one.
TEST_CASE("figures --quick, Fig. 7d: ξ(z) is not a power law — ln ξ is curved in ln z beyond 8σ for every 1D curve (beyond 3σ for at least 8 of 12 in 2D), and its local slope steepens by more than 0.08 across the fit range") {
  const json& j = figures();
  for (const char* dim : {"1d", "2d"}) {
    int curved = 0;
    for (const auto& c : j["figures"]["fig7"]["grid"][dim]) {
      const double from = num(c["fit_range"][0]), to = num(c["fit_range"][1]);
      std::vector<double> z, xi, y;
      std::vector<std::vector<double>> X;
      xi_in(c, from, to, z, xi);
      double xm = 0;
      for (double x : z) xm += std::log(x) / double(z.size());
      for (std::size_t i = 0; i < z.size(); ++i) {
        const double x = std::log(z[i]) - xm;
        X.push_back({1.0, x, x * x}), y.push_back(std::log(xi[i]));
      }
      const Ols q = ols(X, y);
      const Ols head = log_slope(c, from, from * std::sqrt(10.0)), tail = log_slope(c, to / std::sqrt(10.0), to);
      const double steepening = head.c[1] - tail.c[1], steep_err = std::hypot(head.last_err, tail.last_err);
      INFO(dim << " n = " << c["n"] << " v = " << c["v_impact"] << ": c2 = " << q.c[2] << " ± " << q.last_err << " (figures.json "
               << c["log_curvature"]["c2"] << "); local slope " << head.c[1] << " → " << tail.c[1]);
      CHECK(num(c["log_curvature"]["c2"]) == Approx(q.c[2]).epsilon(1e-6));
      CHECK(q.c[2] < 0);
      curved += std::fabs(q.c[2]) > (std::string(dim) == "1d" ? 8 : 3) * q.last_err;
      if (std::string(dim) == "1d") {
        CHECK(std::fabs(q.c[2]) > 8 * q.last_err);
        CHECK(steepening > 0.08);
        CHECK(steepening > 5 * steep_err);
      }
    }
    INFO(dim << ": " << curved << " of 12 curves curved beyond the band");
    CHECK(curved >= (std::string(dim) == "1d" ? 12 : 8));
  }
}

// The exponential sum (Eq. 14's form): in 1D 3 exponentials, in 2D 2 (the third is not resolved
// over 1.1–1.2 decades). The paper: α = b(k+1)/b(k) and β = d(k+1)/d(k) are both > 1 in all
// cases studied. Measured (quick, fits over 30–2400): every 1D α_k 1.16–2.55, β_k 3.8–6.3, all
// fits converged and off their bounds; the ratios move with the fit range (n = 3, v = 1: α = 1.32,
// 1.28 over 30–2400, 1.77, 1.43 over the full set's 100–10 000), so only > 1 is checked, and the
// b's and d's must reproduce ξ: the fit's rms residual in ln ξ is ≤ 1.2 % (measured 0.5–1.2 %),
// band 2 %. 2D (30–400): α = 0.91–2.00 — below 1 for n = 5/2 at v = 0.3 and 1 (0.94 ± 0.12,
// 0.91 ± 0.09, i.e. 1 within 1σ): the paper's claim is not decided there; β = 4.9–8.0 > 1.
// The α's and β's are recomputed here from the fits' b and d.
TEST_CASE("figures --quick, Fig. 7e: every 1D exponential-sum fit (3 terms) has α = b(k+1)/b(k) > 1 and β = d(k+1)/d(k) > 1 and reproduces ξ within 2 % rms, every 2D fit (2 terms) has β > 1") {
  const json& j = figures();
  for (const char* dim : {"1d", "2d"}) {
    for (const auto& c : j["figures"]["fig7"]["grid"][dim]) {
      const json& f = c["exp_sum"];
      INFO(dim << " n = " << c["n"] << " v = " << c["v_impact"] << ": " << f.dump());
      REQUIRE(f["ok"].get<bool>());
      const std::size_t terms = std::string(dim) == "1d" ? 3 : 2;
      REQUIRE(f["b"].size() == terms);
      REQUIRE(f["d"].size() == terms);
      for (std::size_t k = 0; k + 1 < terms; ++k) {
        const double alpha = num(f["b"][k + 1]) / num(f["b"][k]), beta = num(f["d"][k + 1]) / num(f["d"][k]);
        CHECK(num(f["alpha"][k]) == Approx(alpha).epsilon(1e-12));
        CHECK(num(f["beta"][k]) == Approx(beta).epsilon(1e-12));
        CHECK(beta > 1);
        if (terms == 3) CHECK(alpha > 1);
      }
      // ξ from the b's and d's, against the points.
      std::vector<double> z, xi;
      xi_in(c, num(c["fit_range"][0]), num(c["fit_range"][1]), z, xi);
      double s2 = 0;
      for (std::size_t i = 0; i < z.size(); ++i) {
        double m = num(f["b0"]);
        for (std::size_t k = 0; k < terms; ++k) m += num(f["b"][k]) * std::exp(-num(f["d"][k]) * z[i]);
        s2 += std::pow(std::log(xi[i] / m), 2);
      }
      CHECK(std::sqrt(s2 / double(z.size())) < 0.02);
    }
  }
}

// As z → 0 ξ does not diverge when c_weak is measured with a finite kick (v_w = 0.01): both kicks
// make solitary waves of one shape, so ξ → (v/v_w)^((n−2)/n) − 1 (exact at g = 0, test_shock.cpp),
// computed here. Measured at z = 3 (the shallowest c(z), over z ± 3 grains): 29–88 % of the limit
// (band > 25 %), and ξ below the limit at every depth. The limit holds where the weak kick's own
// force scale Φ(v_w) = Φ(1) · 0.01^(2(n−1)/n) — 28 and 15 grains for n = 5/2 and 3, 3.3 and 1.8
// for n = 6 and 10 — is well above z: for n = 5/2 and 3, ξ flattens toward the surface, its log
// slope over z = 3–10 less steep than over 30–100 by 0.14–0.39 (measured, 1D and 2D; band > 0.1);
// for n = 6 and 10 the difference is −0.06 … +0.16 (not checked). Against the v → 0 speed c0(z)
// instead, c_strong/c0 diverges toward the surface (∝ z^(−(n−2)/(2(n−1))) if c_strong is constant
// there): measured to grow by 1.15–1.85× from z = 10 to 3 and by 1.14–1.63× from z = 30 to 10
// (band > 1.1× each).
TEST_CASE("figures --quick, Fig. 7: as z → 0 ξ stays below its finite limit (v/v_weak)^((n−2)/n) − 1 and, for n = 5/2 and 3, flattens, while c_strong/c0 keeps growing") {
  const json& j = figures();
  for (const char* dim : {"1d", "2d"}) {
    for (const auto& c : j["figures"]["fig7"]["grid"][dim]) {
      const double n = num(c["n"]), v = num(c["v_impact"]), limit = std::pow(v / 0.01, (n - 2) / n) - 1;
      INFO(dim << " n = " << n << " v = " << v << ": limit " << limit << ", shallowest " << c["shallow"].dump());
      CHECK(num(c["shallow"]["xi_limit_z_to_0"]) == Approx(limit).epsilon(1e-12));
      for (const auto& p : c["xi"]) CHECK(num(p["xi"]) < limit);
      const auto& first = c["xi"].front();
      CHECK(num(first["z"]) == Approx(3.0).epsilon(1e-9));
      CHECK(num(first["xi"]) > 0.25 * limit);
      auto c_over_c0_at = [&](double z0) -> double {  // at the first depth ≥ z0
        for (const auto& p : c["xi"])
          if (num(p["z"]) >= z0 * (1 - 1e-9)) return num(p["c_strong_over_c0"]);
        return NAN;
      };
      CHECK(c_over_c0_at(3) > 1.1 * c_over_c0_at(10));
      CHECK(c_over_c0_at(10) > 1.1 * c_over_c0_at(30));
      if (n <= 3) {
        const double shallow = log_slope(c, 3, 10).c[1], deeper = log_slope(c, 30, 100).c[1];
        INFO("local slope z = 3–10: " << shallow << ", z = 30–100: " << deeper);
        CHECK(shallow > deeper + 0.1);
      }
    }
  }
}

// The a the paper does not state: ξ(a = 1e4)/ξ(a = 3.6e5) at v = 1, recomputed here from the two
// runs' ξ tables. Measured (quick = full set): 0.80 (z = 3), 0.58 (z ≈ 100), 0.45 (z ≈ 1000),
// 0.34 (z ≈ 8700, full set only): not "about a third smaller" but half to a third as large,
// falling with depth. Bands ±0.02 at z ≈ 100 and 1000 (the ratio's point-to-point scatter is
// ≤ 0.005 there, 0.03 at z < 10 where the ±3-grain windows jitter), and a fall of more than
// 0.1 between them (measured 0.13).
TEST_CASE("figures --quick, Fig. 7c: at v = 1 ξ with a = 1e4 is 0.58 ± 0.02 of ξ with a = 3.6e5 at z ≈ 100 and 0.45 ± 0.02 at z ≈ 1000") {
  const json& j = figures();
  const json *calibrated = nullptr, *project = nullptr;
  for (const auto& r : j["figures"]["fig7"]["runs"])
    if (num(r["v_impact"]) == 1.0) (num(r["a"]) == 3.6e5 ? calibrated : project) = &r;
  REQUIRE(calibrated);
  REQUIRE(project);
  auto ratio_near = [&](double z0) {
    double best = NAN, dist = INFINITY;
    for (const auto& p : (*project)["xi"])
      for (const auto& q : (*calibrated)["xi"])
        if (std::fabs(num(p["z"]) - num(q["z"])) < 1e-9 && std::fabs(std::log(num(p["z"]) / z0)) < dist)
          dist = std::fabs(std::log(num(p["z"]) / z0)), best = num(p["xi"]) / num(q["xi"]);
    return best;
  };
  const double r100 = ratio_near(100), r1000 = ratio_near(1000);
  INFO("ξ(a = 1e4)/ξ(a = 3.6e5): " << r100 << " at z ≈ 100, " << r1000 << " at z ≈ 1000");
  CHECK(std::fabs(r100 - 0.58) < 0.02);
  CHECK(std::fabs(r1000 - 0.45) < 0.02);
  CHECK(r100 - r1000 > 0.1);
  // figures.json's own table agrees.
  for (const auto& row : j["figures"]["fig7"]["a_sensitivity"]["by_depth"])
    CHECK(num(row["ratio"]) == Approx(num(row["xi_a1e4"]) / num(row["xi_a3.6e5"])).epsilon(1e-12));
}
