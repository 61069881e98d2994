#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "../reference/c0_reference.hpp"
#include "analysis/harmonic_chain.hpp"
#include "analysis/spectrum.hpp"
#include "helpers.hpp"
#include "sinks/summary.hpp"

using namespace gp;
using namespace gp::test;

TEST_CASE("Power spectrum normalisation: a sine's power integrates to its windowed mean square and peaks at its frequency") {
  const double dt = 0.01, w = 7.0, A = 0.3;
  std::vector<double> v;
  for (int j = 0; j < 20000; ++j) v.push_back(A * std::sin(w * j * dt + 0.4));
  const auto p = velocity_power_spectrum(v, dt);
  CHECK(p.integral() == Approx(A * A / 2).epsilon(0.01));
  std::size_t peak = 0;
  for (std::size_t k = 0; k < p.power.size(); ++k)
    if (p.power[k] > p.power[peak]) peak = k;
  CHECK(std::fabs(p.omega[peak] - w) <= p.d_omega);
}

TEST_CASE("A thermal harmonic chain reproduces Eq. (16): no power above 2ω0 (beyond the window's resolution), and 1/sqrt(4ω0² − ω²) within 10 % in between") {
  const double w0 = 1.3;
  // 8192 masses: 4096 distinct mode frequencies, many per resolution band of the 600-time record.
  const auto p = thermal_harmonic_chain_spectrum(w0, 8192, 32, 600.0);
  CHECK(power_fraction_above(p, 2 * w0 * 1.02) < 0.005);  // the window smears the edge singularity by ~its resolution
  // One chain's spectrum is a sum of discrete mode lines with random amplitudes, so
  // bands of 5 % of 2ω0 still scatter by ~7 % (measured; more probes of the same
  // chain do not help, they share its modes); the mean deviation is ~1 %.
  const auto s = band_average(p, 0.05 * 2 * w0);
  double dev = 0, signed_dev = 0;
  int n = 0;
  for (std::size_t k = 0; k < s.omega.size(); ++k) {
    const double u = s.omega[k] / (2 * w0);
    if (u < 0.1 || u > 0.8) continue;
    const double r = s.power[k] / harmonic_chain_spectrum(s.omega[k], w0) - 1.0;
    dev += std::fabs(r), signed_dev += r;
    ++n;
  }
  INFO("mean |P/P_Eq16 − 1| = " << dev / n << ", mean P/P_Eq16 − 1 = " << signed_dev / n << " over " << n << " bands");
  CHECK(n >= 12);
  CHECK(dev / n < 0.10);
  CHECK(std::fabs(signed_dev / n) < 0.03);
}

// The paper: single-grain spectra during a pulse approach Eq. (16) as z grows.
// physics.md: an independent calculation found they do not — they stay cut off
// near a frequency set at shallow depth. Both checks below are what we see.
// Eq. (16) puts 2/3 of the power above ω0 and 99 % of it below 0.9999 · 2ω0. Measured: above ω0
// 5.1e-4 (z = 100) and 7.2e-9 (z = 1600); ω99/2ω0 = 0.387 and 0.162. The power above ω0 falls by
// orders of magnitude with depth, so its bound is a decade above the measurement (1e-7); the
// ω99 bound (0.25) is 1.5× the measurement and 4× below Eq. (16).
TEST_CASE("Pulse spectra (1D, n = 5/2, v = 0.05): less power above 2ω0 deep than shallow, and at depth 99 % of it below 0.25 · 2ω0 with < 1e-7 above ω0 (Eq. 16: 0.9999 and 2/3)") {
  Simulation sim(scene_with({"column.grains=1800", "run.until_depth=1750", "analysis.fit_to=1400", "impulse.velocity=0.05",
                             "analysis.spectra_depths=[100, 1600]"}));
  run_to_end(sim);
  const auto& tr = sim.velocity_traces();
  REQUIRE(tr.size() == 2);
  const ref::Law L{2.5, 1e4};
  double above[2], w99_rel[2], above_half[2];
  for (int i = 0; i < 2; ++i) {
    auto p = velocity_power_spectrum(tr[i].vz, tr[i].interval, first_significant_sample(tr[i].vz));
    p.normalise();
    const double cut = 2 * ref::c0_1d(L, 0.01, 1.0, tr[i].depth);  // 2ω0, ω0 = sqrt(k/m) of the contact carrying z grains
    above[i] = power_fraction_above(p, cut);
    above_half[i] = power_fraction_above(p, 0.5 * cut);
    w99_rel[i] = frequency_containing(p, 0.99) / cut;
    std::printf("spectrum z = %g: 2w0 = %.2f, power above 2w0 %.3e, above w0 %.3e, w99/2w0 = %.3f\n", tr[i].depth, cut, above[i],
                above_half[i], w99_rel[i]);
  }
  CHECK(above[1] < above[0]);
  CHECK(w99_rel[1] < w99_rel[0]);
  CHECK(w99_rel[1] < 0.25);
  CHECK(above_half[1] < 1e-7);
}

TEST_CASE("Nothing is recorded for spectra or kinetic-energy profiles unless the scene asks") {
  Simulation sim(scene_with({"column.grains=400", "run.until_depth=300", "analysis.fit_to=250"}));
  run_to_end(sim);
  CHECK(sim.velocity_traces().empty());
  CHECK(sim.kinetic_profiles().empty());
}

TEST_CASE("summary.json carries the spectra (ω0 = the reference sqrt(k/m) at z to 1e-12) and kinetic-energy profiles the scene asked for, and no such keys otherwise") {
  Simulation sim(scene_with({"column.grains=400", "run.until_depth=300", "analysis.fit_to=250", "impulse.velocity=0.05",
                             "analysis.spectra_depths=[50, 200]", "analysis.ke_profile_times=[1, 3]"}));
  run_to_end(sim);
  const auto j = make_summary(sim, "completed", 0.0);
  REQUIRE(j.contains("spectra"));
  const auto& rows = j["spectra"]["depths"];
  REQUIRE(rows.size() == 2);
  const ref::Law L{2.5, 1e4};
  for (const auto& r : rows) {
    INFO("z = " << r["z"]);
    // ω0 = sqrt(k/m) of the contact carrying z grains (the program's depth convention, the
    // contact above the grain at depth z), from physics.md's sum rule written out
    // (tests/reference), not the program's c0_pristine. Closed forms on both sides: 1e-12.
    const double w0 = ref::c0_1d(L, 0.01, 1.0, r["z"].get<double>());
    CHECK(std::fabs(r["omega0"].get<double>() / w0 - 1) < 1e-12);
    CHECK(std::fabs(r["cutoff_2omega0"].get<double>() / (2 * w0) - 1) < 1e-12);
    std::printf("summary spectrum z = %g: omega_99/2w0 = %.3f, fraction above 2w0 %.3e\n", r["z"].get<double>(),
                r["omega_99"].get<double>() / (2 * w0), r["fraction_above_2omega0"].get<double>());
    // A pulse carries less than the local cutoff 2ω0 (physics.md). Measured at z = 50 / 200:
    // ω99/2ω0 = 0.53 / 0.39 (bound 0.8, 1.5×), power above 2ω0 1.1e-4 / 7.6e-7 (bound 1e-3: it
    // falls by decades with depth, so a decade above the shallower one).
    CHECK(r["omega_99"].get<double>() < 0.8 * r["cutoff_2omega0"].get<double>());
    CHECK(r["fraction_above_2omega0"].get<double>() < 1e-3);
  }
  REQUIRE(j["ke_profiles"].size() == 2);
  CHECK(j["ke_profiles"][0]["ke_by_depth"].size() == 400);
  CHECK(human_summary(j).find("spectrum at z = 200") != std::string::npos);

  Simulation plain(scene_with({"column.grains=400", "run.until_depth=300", "analysis.fit_to=250"}));
  run_to_end(plain);
  const auto k = make_summary(plain, "completed", 0.0);
  CHECK_FALSE(k.contains("spectra"));
  CHECK_FALSE(k.contains("ke_profiles"));
}
