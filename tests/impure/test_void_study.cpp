// The void study's arithmetic (src/figures/void_study.hpp) against calculations written out here:
// mean and standard error, k of A/A0 = 1 − kε per placement, the identity tying the free-exponent
// prefactor to the fixed one, and the sideways kinetic energy of a symmetric column.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "figures/common.hpp"
#include "figures/void_study.hpp"
#include "helpers.hpp"

using namespace gp;
using namespace gp::figures;

TEST_CASE("mean_se: mean, sample standard deviation (n − 1) and standard error of 1, 2, 4, 5, and one value has no spread") {
  const MeanSe m = mean_se({1, 2, 4, 5});
  CHECK(m.n == 4);
  CHECK(m.mean == Approx(3.0).epsilon(1e-15));
  // Σ(x − 3)² = 4 + 1 + 1 + 4 = 10; sd = √(10/3); se = sd/2.
  CHECK(m.sd == Approx(std::sqrt(10.0 / 3.0)).epsilon(1e-15));
  CHECK(m.se == Approx(std::sqrt(10.0 / 3.0) / 2).epsilon(1e-15));
  const MeanSe one = mean_se({7});
  CHECK(one.mean == 7);
  CHECK(std::isnan(one.se));
  CHECK(std::isnan(mean_se({}).mean));
}

namespace {
// A RangeFit of c = A z^b over the grid ln z ∈ {ln 30 … ln 740} with mean L: the fixed prefactor
// follows from A, b and L exactly as for a pure power law (mean ln c = ln A + b L).
RangeFit power_law(double A, double b, double L) {
  RangeFit f;
  f.complete = true, f.points = 10, f.mean_ln_z = L, f.var_ln_z = 0.85;
  f.A_free = A, f.b = b;
  f.A_fixed = std::exp(std::log(A) + b * L - L / 6.0);
  return f;
}
}  // namespace

TEST_CASE("study_range on made-up columns: c/c0 = 1 − 1.2ε at the data with the exponent unchanged gives k = 1.2 in both protocols, and a fitted exponent rising by 0.05 per unit ε moves only the free k, by L·0.05 to first order") {
  const double L = 5.0, A0 = 18.9, b0 = 0.163;
  const RangeFit pristine = power_law(A0, b0, L);
  const std::vector<double> eps{0.025, 0.05, 0.1, 0.125};
  SECTION("exponent unchanged: both protocols k = 1.2, no scatter") {
    std::vector<VoidSample> samples;
    std::vector<double> nominal;
    for (int seed = 1; seed <= 3; ++seed)
      for (double e : eps) samples.push_back({e, seed, power_law(A0 * (1 - 1.2 * e), b0, L)}), nominal.push_back(e);
    const VoidRangeStudy r = study_range(pristine, samples, nominal, 30, 740);
    CHECK(r.seeds_used.size() == 3);
    CHECK(r.k_fixed.mean == Approx(1.2).epsilon(1e-12));
    CHECK(r.k_free.mean == Approx(1.2).epsilon(1e-12));
    CHECK(std::fabs(r.beta.mean) < 1e-12);
    CHECK(r.k_fixed.sd < 1e-12);
    REQUIRE(r.by_eps.size() == eps.size());
    CHECK(r.by_eps.back().rel_fixed.mean == Approx(1 - 1.2 * 0.125).epsilon(1e-12));
  }
  SECTION("exponent rising with ε: the free prefactor at z = 1 falls by e^(−L·Δb), k_free − k_fixed ≈ L·β") {
    // The same speeds at the pivot e^L, b = b0 + 0.05 ε, i.e. ln A_free = ln A_fixed + (1/6 − b) L.
    const double beta = 0.05;
    std::vector<VoidSample> samples;
    std::vector<double> nominal;
    for (int seed = 1; seed <= 4; ++seed)
      for (double e : eps) {
        const double b = b0 + beta * e, c_pivot = A0 * std::exp(b0 * L) * (1 - 1.2 * e);
        samples.push_back({e, seed, power_law(c_pivot * std::exp(-b * L), b, L)});
        nominal.push_back(e);
      }
    const VoidRangeStudy r = study_range(pristine, samples, nominal, 30, 740);
    CHECK(r.k_fixed.mean == Approx(1.2).epsilon(1e-12));
    CHECK(r.beta.mean == Approx(beta).epsilon(1e-9));
    // Written out: A/A0 (free) = (1 − 1.2ε) e^(−βεL); its least-squares slope against 1 − ε over
    // ε ∈ {0, 0.025, 0.05, 0.1, 0.125}.
    std::vector<double> x{1.0}, y{1.0};
    for (double e : eps) x.push_back(1 - e), y.push_back((1 - 1.2 * e) * std::exp(-beta * e * L));
    double xm = 0, ym = 0;
    for (std::size_t i = 0; i < x.size(); ++i) xm += x[i] / x.size(), ym += y[i] / y.size();
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < x.size(); ++i) sxy += (x[i] - xm) * (y[i] - ym), sxx += (x[i] - xm) * (x[i] - xm);
    CHECK(r.k_free.mean == Approx(sxy / sxx).epsilon(1e-12));
    // To second order in ε: (1 − kε)e^(−βεL) ≈ 1 − (k + βL)ε + (kβL + (βL)²/2)ε², and the ε² term moves the
    // slope by s·(kβL + (βL)²/2), s the least-squares slope of ε² against ε (0.209 of the linear 0.25).
    std::vector<double> e0{0.0}, e2{0.0};
    for (double e : eps) e0.push_back(e), e2.push_back(e * e);
    double em = 0, qm = 0;
    for (std::size_t i = 0; i < e0.size(); ++i) em += e0[i] / e0.size(), qm += e2[i] / e2.size();
    double seq = 0, see = 0;
    for (std::size_t i = 0; i < e0.size(); ++i) seq += (e0[i] - em) * (e2[i] - qm), see += (e0[i] - em) * (e0[i] - em);
    const double bl = beta * L, second_order = bl - seq / see * (1.2 * bl + bl * bl / 2);
    CHECK(r.k_free.mean - r.k_fixed.mean == Approx(second_order).epsilon(0.01));
    CHECK(r.k_difference_from_beta == Approx(-L * beta).epsilon(1e-9));
  }
  SECTION("a placement missing a void fraction is left out of k but kept in the per-ε means") {
    std::vector<VoidSample> samples;
    std::vector<double> nominal;
    for (int seed = 1; seed <= 2; ++seed)
      for (double e : eps) {
        if (seed == 2 && e == 0.1) continue;
        samples.push_back({e, seed, power_law(A0 * (1 - (1.0 + seed) * e), b0, L)}), nominal.push_back(e);
      }
    const VoidRangeStudy r = study_range(pristine, samples, nominal, 30, 740);
    REQUIRE(r.seeds_used == std::vector<int>{1});
    CHECK(r.k_fixed.mean == Approx(2.0).epsilon(1e-12));
    CHECK(r.by_eps[0].rel_fixed.n == 2);
    CHECK(r.by_eps[2].rel_fixed.n == 1);
  }
}

TEST_CASE("fit_over a finished run: the fixed prefactor is exp(mean ln c − mean ln z / 6) and the free one the least-squares line, both recomputed here from speed_at") {
  Simulation sim(test::scene_with(test::plus(test::column_2d(300, 20, 220),
                                             {"defects.void_fraction=0.05", "analysis.window=0.2", "analysis.track_window=64"})));
  test::run_to_end(sim);
  const RangeFit f = fit_over(sim, 20, 220);
  REQUIRE(f.complete);
  std::vector<double> X, Y;
  for (double z : study_depths(20, 220)) X.push_back(std::log(z)), Y.push_back(std::log(sim.speed_at(z).c));
  const double n = X.size();
  double xm = 0, ym = 0;
  for (std::size_t i = 0; i < X.size(); ++i) xm += X[i] / n, ym += Y[i] / n;
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < X.size(); ++i) sxy += (X[i] - xm) * (Y[i] - ym), sxx += (X[i] - xm) * (X[i] - xm);
  CHECK(f.points == int(n));
  CHECK(f.A_fixed == Approx(std::exp(ym - xm / 6)).epsilon(1e-12));
  CHECK(f.b == Approx(sxy / sxx).epsilon(1e-12));
  CHECK(f.A_free == Approx(std::exp(ym - sxy / sxx * xm)).epsilon(1e-12));
  // The identity behind the two protocols: ln A_free − ln A_fixed = (1/6 − b) L.
  CHECK(std::log(f.A_free / f.A_fixed) == Approx((1.0 / 6 - f.b) * f.mean_ln_z).epsilon(1e-10));
  // A range the front did not cover is not fitted.
  CHECK_FALSE(fit_over(sim, 20, 400).complete);
}

TEST_CASE("sideways kinetic energy: none in a pristine column (its rows move as a whole), a sizeable fraction of the kick with voids") {
  Simulation pristine(test::scene_with(test::column_2d(200, 20, 140)));
  test::run_to_end(pristine);
  const SidewaysEnergy p = sideways_energy(pristine);
  CHECK(p.injected == Approx(8 * 0.5 * 0.01 * 0.01).epsilon(1e-12));  // v = 0.01 on the 8 grains of the top row
  CHECK(p.final_rel == 0.0);
  CHECK(p.max_rel == 0.0);
  CHECK(std::isnan(p.near_over_away));  // no voids to be near
  Simulation voids(test::scene_with(test::plus(test::column_2d(200, 20, 140), {"defects.void_fraction=0.1", "analysis.track_window=64"})));
  test::run_to_end(voids);
  const SidewaysEnergy v = sideways_energy(voids);
  INFO("sideways KE at the end " << v.final_rel << " of the kick, behind the pulse " << v.behind_sideways_rel << ", near voids share "
                                 << v.near_void_share << " on " << v.near_void_grain_fraction << " of the grains");
  CHECK(v.final_rel > 0.05);
  CHECK(v.behind_sideways_rel <= v.final_rel);
  CHECK(v.max_rel >= v.final_rel);
  CHECK(v.near_void_grain_fraction > 0.2);  // 6 neighbours per void, one void per 1.25 rows of 8
  CHECK(v.near_void_grain_fraction < 0.8);
}

TEST_CASE("split_at_gaps cuts a log-axis series at zeros and NaN, keeping the label on the first piece") {
  plot::Series s;
  s.label = "t = 1";
  s.x = {0, 1, 2, 3, 4, 5, 6};
  s.y = {1e-6, 2e-6, 0.0, 3e-6, NAN, 4e-6, 5e-6};
  const auto pieces = split_at_gaps(s, true);
  REQUIRE(pieces.size() == 3);
  CHECK(pieces[0].x == std::vector<double>{0, 1});
  CHECK(pieces[1].x == std::vector<double>{3});
  CHECK(pieces[2].x == std::vector<double>{5, 6});
  CHECK(pieces[0].label == "t = 1");
  CHECK(pieces[1].label.empty());
  CHECK(split_at_gaps(s, false).size() == 2);  // on a linear axis a zero is drawable
}
