// `grainpulse figures --quick`, the 3D figure (issue 14, deliverable 6): the figures.json keys
// slope_3d_n2.5, slope_3d_n6, void_prefactor_3d and c0_prefactors against predictions computed
// here from physics.md's plane-wave formulas, not by the program's own c0.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "../reference/c0_reference.hpp"
#include "quick_figures.hpp"

using nlohmann::json;

namespace {

const json& figures_json() {
  const auto& q = gp::test::quick_figures();
  REQUIRE(q.rc == 0);
  REQUIRE(q.j.is_object());
  return q.j;
}

// physics.md's plane-wave c0 for 1D, 2D and 3D (tests/reference/c0_reference.hpp, written out
// from the formulas, not the program's function), m = r_c = 1, g = 0.01 as in every figure run,
// with the load of z grains per lattice column.
double plane_wave_c0(int dim, double z, double n, double a) {
  const gp::ref::Law L{n, a};
  return dim == 1 ? gp::ref::c0_1d(L, 0.01, 1.0, z) : dim == 2 ? gp::ref::c0_2d(L, 0.01, 1.0, z) : gp::ref::c0_3d(L, 0.01, 1.0, z);
}

}  // namespace

// The reference reproduces physics.md's table (n = 5/2, a = 1e4, z = 300: 43.01, 48.03, 52.34) —
// a check on the test's own calculation before it is used against the program.
TEST_CASE("The test's plane-wave c0 reproduces the c0 table of physics.md for 1D, 2D and 3D") {
  CHECK(plane_wave_c0(1, 300, 2.5, 1e4) == Approx(43.01).margin(0.005));
  CHECK(plane_wave_c0(2, 300, 2.5, 1e4) == Approx(48.03).margin(0.005));
  CHECK(plane_wave_c0(3, 300, 2.5, 1e4) == Approx(52.34).margin(0.005));
  CHECK(plane_wave_c0(3, 3000, 2.5, 1e4) == Approx(76.61).margin(0.005));
}

// Measured (quick, 4 × 4 × 400, fit z = 100–300): 0.16438 ± 0.00028 (n = 5/2), 0.39486 ± 0.00028
// (n = 6). Deliverable 3's band is ±0.01 of the prediction; the quick fit starts at z = 100 where a
// v = 0.01 kick is not yet weak (c/c0 − 1 = +0.13 % for n = 5/2, +0.74 % for n = 6 at z = 100),
// which pulls both slopes low by 0.002–0.005.
TEST_CASE("figures --quick, 3D figure: the weak-pulse slope is within 0.01 of 1/6 for n = 5/2 and of 2/5 for n = 6") {
  const json& j = figures_json();
  for (auto [key, p] : {std::pair{"slope_3d_n2.5", 1.0 / 6.0}, std::pair{"slope_3d_n6", 0.4}}) {
    INFO(key);
    REQUIRE(j.contains(key));
    REQUIRE(j[key].is_object());
    REQUIRE(j[key].contains("measured"));
    const double s = j[key]["measured"].get<double>(), err = j[key]["err"].get<double>();
    CHECK(std::fabs(s - p) < 0.01);
    CHECK(err > 0);
    CHECK(err < 0.003);  // nine depths over z = 100–300 give ~3e-4 (measured)
    CHECK(j[key]["predicted"].get<double>() == Approx(p).epsilon(1e-12));
    CHECK(j[key]["cross_section"][0].get<int>() == 4);
    CHECK(j[key]["symmetry"]["sideways_ke_max"].get<double>() < 1e-20);  // a pristine column stays symmetric
  }
}

// c0 in the program comes from the ground state it built; the test's from the formula alone. They
// agree to round-off (the depth convention: the load of z grains per lattice column, physics.md). The
// measured prefactor A (exponent held at 1/6) lies within 0.5 % of c0(z)/z^(1/6) (deliverable 3's
// band): measured 0.09 % (1D), 0.003 % (2D), 0.013 % (3D).
TEST_CASE("figures --quick, 3D figure: the c0 prefactors of 1D, 2D and 3D equal the plane-wave formula, and the measured prefactors are within 0.5 % of them") {
  const json& j = figures_json();
  REQUIRE(j.contains("c0_prefactors"));
  const json& c = j["c0_prefactors"];
  double previous = 0;
  for (int dim : {1, 2, 3}) {
    const std::string key = std::to_string(dim) + "d";
    INFO(key);
    REQUIRE(c.contains(key));
    REQUIRE(c[key].contains("c0_over_z_p"));
    const double z = c[key]["c0_over_z_p"]["z"].get<double>();
    const double expected = plane_wave_c0(dim, z, 2.5, 1e4);
    CHECK(c[key]["c0_over_z_p"]["c0"].get<double>() == Approx(expected).epsilon(1e-9));
    const double A0 = expected / std::pow(z, 1.0 / 6.0);
    CHECK(c[key]["c0_over_z_p"]["value"].get<double>() == Approx(A0).epsilon(1e-9));
    CHECK(std::fabs(c[key]["measured_A"]["A"].get<double>() / A0 - 1) < 0.005);
    CHECK(A0 > previous);  // more bonds below each grain: the stiffer column is faster, layer for layer
    previous = A0;
  }
}

// No analytic prediction exists for voids in 3D (the paper's claim is for 2D). What the figure must
// show: every placement held its voids through the relaxation, the voids slow the pulse (A/A0 < 1),
// more voids slow it more, and the fitted k of A/A0 = 1 − k ε describes every point. Measured (quick,
// 8 × 8 × 200, one placement): A/A0 = 0.961 at ε = 4.9 %, 0.897 at 12.3 %; k = 0.83 ± 0.02 (remeasure at 150 layers).
TEST_CASE("figures --quick, 3D figure: voids lower the 3D prefactor, more voids lower it more, and A/A0 = 1 − k ε holds at every void fraction") {
  const json& j = figures_json();
  REQUIRE(j.contains("void_prefactor_3d"));
  const json& v = j["void_prefactor_3d"];
  REQUIRE(v.contains("per_eps"));
  CHECK(v["refused"].empty());
  const double k = v["k"].get<double>(), k_err = v["k_err"].get<double>();
  CHECK(k > 0);
  CHECK(k_err > 0);
  double last_eps = 0, last_ratio = 1;
  for (const auto& e : v["per_eps"]) {
    INFO(e.dump());
    REQUIRE(e["placements"].get<int>() >= 1);
    const double eps = e["eps_mean"].get<double>(), r = e["A_over_A0"].get<double>();
    CHECK(eps == Approx(e["eps_nominal"].get<double>()).epsilon(0.05));
    CHECK(r < 1);
    CHECK(eps > last_eps);
    CHECK(r < last_ratio);
    // the line through (0, 1) with the fitted k: within 4 of its standard errors times ε, or 0.5 %
    CHECK(std::fabs(1 - k * eps - r) < std::max(4 * k_err * eps, 0.005));
    last_eps = eps, last_ratio = r;
  }
}
