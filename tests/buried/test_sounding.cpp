// Sounding: echoes found, timed, inverted for depth and named heavy or light; silence where there is nothing.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "analysis/sounding.hpp"
#include "reference/c0_reference.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

using namespace gp;

namespace {

Scene scene(std::vector<std::string> overrides) { return parse_scene(default_scene_text(), "<test>", overrides); }

// The round trip 2 ∫0^D dz / c0(z) with the tests' own c0 (tests/reference): c0 ∝ z^(1/6) from z = 0 to 1, then
// the trapezoid rule on a fine grid.
double round_trip_c0(int dimension, double D) {
  const ref::Law L{2.5, 1e4};
  auto c0 = [&](double z) { return dimension == 1 ? ref::c0_1d(L, 0.01, 1.0, z) : ref::c0_2d(L, 0.01, 1.0, z); };
  double T = 1.0 / ((5.0 / 6.0) * c0(1.0));
  const int n = int(std::ceil((D - 1.0) * 8));
  const double h = (D - 1.0) / n;
  for (int i = 0; i < n; ++i) T += 0.5 * h * (1.0 / c0(1.0 + i * h) + 1.0 / c0(1.0 + (i + 1) * h));
  return 2.0 * T;
}

struct Case {
  int dimension, depth, radius;
  double mu;
};

// A column deep enough to hear the echo (analysis/sounding.hpp says how deep; this is a little more).
Sounding sound(const Case& c) {
  const int H = int(2.9 * (c.depth - c.radius)) + 60;
  std::vector<std::string> ov = {fmt::format("column.dimension={}", c.dimension), fmt::format("column.grains={}", H),
                                 fmt::format("inclusion[1].depth={}", c.depth), fmt::format("inclusion[1].radius={}", c.radius),
                                 fmt::format("inclusion[1].mass_ratio={}", c.mu)};
  if (c.dimension == 2) ov.push_back("column.width=8");
  return run_sounding(scene(ov));
}

void check_case(const Case& c) {
  INFO(fmt::format("{}D, depth {}, radius {}, mass ratio {}", c.dimension, c.depth, c.radius, c.mu));
  const Sounding s = sound(c);
  REQUIRE(s.inclusions.size() == 1);
  const SoundedInclusion& e = s.inclusions[0];
  const double truth = e.depth_top;  // the face the pulse meets first
  for (const SoundingMethod* m : {&e.difference, &e.raw}) {
    INFO((m == &e.difference ? "difference" : "raw"));
    REQUIRE(m->pick.detected);
    CHECK(std::fabs(m->depth_estimate - truth) / truth < 0.02);
    // The closed-form c0 inverts as well from depth 150. Shallower it is not claimed: near the surface the kick's
    // strain outweighs the static compression, the pulse is not the weak pulse c0 describes (physics.md, "Strong
    // pulses"), and the c0 inversion is 1.0–2.2 % shallow at depth 100 in 2D (measured); the c(z) measured on the
    // reference run carries that, as the checks above show.
    if (truth >= 150) {
      CHECK(std::fabs(m->depth_estimate_c0 - truth) / truth < 0.02);
      // The echo is back when the closed-form c0 (written out in the test) says a round trip takes.
      CHECK(std::fabs(m->pick.time - round_trip_c0(c.dimension, truth)) / m->pick.time < 0.02);
    }
    // physics.md: a heavier object sends the velocity back reversed; the incident moves the surface down.
    CHECK(m->pick.polarity == (c.mu > 1 ? 1 : -1));
  }
}

}  // namespace

TEST_CASE("1D: an inclusion at depth 200 is found within 2 % by both methods and named heavy or light, for μ = 3, 10, 0.3 and radius 0, 10") {
  for (double mu : {3.0, 10.0, 0.3})
    for (int r : {0, 10}) check_case({1, 200, r, mu});
}

TEST_CASE("1D: an inclusion at depth 1000 is found within 2 % by both methods and named heavy or light, for μ = 3, 10, 0.3 and radius 0, 10") {
  for (double mu : {3.0, 10.0, 0.3})
    for (int r : {0, 10}) check_case({1, 1000, r, mu});
}

TEST_CASE("1D: an inclusion at depth 3000 is found within 2 % by both methods and named heavy or light (μ = 3, r = 0 / μ = 10, r = 10 / μ = 0.3, r = 0)") {
  check_case({1, 3000, 0, 3.0});
  check_case({1, 3000, 10, 10.0});
  check_case({1, 3000, 0, 0.3});
}

TEST_CASE("2D (W = 8): an inclusion at depth 100 is found within 2 % by both methods and named heavy or light (μ = 3, 10, 0.3 / radius 0, 2 / heavy radius 10)") {
  for (double mu : {3.0, 10.0, 0.3})
    for (int r : {0, 2}) check_case({2, 100, r, mu});
  check_case({2, 100, 10, 10.0});
}

TEST_CASE("2D (W = 8): an inclusion at depth 300 is found within 2 % by both methods and named heavy or light (μ = 3, r = 0 / μ = 10, r = 10)") {
  check_case({2, 300, 0, 3.0});
  check_case({2, 300, 10, 10.0});
}

TEST_CASE("A pristine column reports no echo by either method, 1D and 2D") {
  for (const auto& ov : {std::vector<std::string>{"column.grains=3000"},
                         std::vector<std::string>{"column.dimension=2", "column.width=8", "column.grains=600"}}) {
    const Sounding s = run_sounding(scene(ov));
    INFO(ov.front());
    CHECK_FALSE(s.column_difference.pick.detected);
    CHECK_FALSE(s.column_raw.pick.detected);
    CHECK(s.column_raw.pick.peak_residual > 0);  // it listened to something: the direct tail, detrended
  }
}

TEST_CASE("2D columns with random voids up to ε = 2 % (clutter) report no echo by either method, seeds 1–10") {
  for (double eps : {0.01, 0.02})
    for (int seed = 1; seed <= 10; ++seed) {
      INFO(fmt::format("ε = {}, seed {}", eps, seed));
      const Sounding s = run_sounding(scene({"column.dimension=2", "column.width=8", "column.grains=300",
                                             fmt::format("defects.void_fraction={}", eps), fmt::format("defects.seed={}", seed)}));
      CHECK_FALSE(s.column_difference.pick.detected);  // the reference is the same column, voids and all
      CHECK_FALSE(s.column_raw.pick.detected);
    }
}

TEST_CASE("A thick layer reflects the velocity fraction (1 − √μ)/(1 + √μ) of the impedance estimate, within 10 %, heavy and light") {
  // 1D, a layer of 81 grains (radius 40) at depth 1000, read by a sensor at depth 500: the incident pulse passes it
  // going down, then the layer's top-face echo going up, at the same depth (the column's gradient acts on both
  // alike). The pulse spreads on the 920 grains more that the echo travels (dispersion: its peak falls, measured
  // −18 % against r_v), while its energy flux is conserved: the fraction is read as the square root of the
  // echo's ∫ v² dt over the incident's. Times from c0 in the test: the top face's echo passes the sensor at
  // 2 T(960) − T(500), the bottom face's at 2 T(1040) − T(500); the echo is integrated up to halfway between.
  const double t_pass = 0.5 * round_trip_c0(1, 500);
  const double t_top = round_trip_c0(1, 960) - t_pass, t_bottom = round_trip_c0(1, 1040) - t_pass;
  for (double mu : {3.0, 0.3}) {
    INFO("μ = " << mu);
    const std::vector<std::string> base = {"column.grains=3000", "run.until_depth=2999", "run.max_time=40", "sensor[1].depth=500"};
    auto with = base;
    for (const char* k : {"inclusion[1].depth=1000", "inclusion[1].radius=40"}) with.push_back(k);
    with.push_back(fmt::format("inclusion[1].mass_ratio={}", mu));
    Simulation a(scene(with));
    auto ref_ov = base;
    ref_ov.push_back(fmt::format("integrator.dt={}", a.time_step().dt));
    Simulation b(scene(ref_ov));
    for (Simulation* sim : {&a, &b}) {
      sim->set_front_guards(false);  // a light layer's grains outrun the pulse behind it
      while (!sim->finished()) sim->advance(1 << 22);
    }
    const auto& va = a.sensor_traces()[0];
    const auto& vb = b.sensor_traces()[0];
    REQUIRE(va.time == vb.time);
    double incident_energy = 0, echo_energy = 0, incident_peak = 0, echo_peak = 0;
    for (std::size_t i = 0; i < va.time.size(); ++i) {
      const double d = va.velocity[i] - vb.velocity[i];
      if (va.time[i] < 0.5 * (t_pass + t_top)) {
        incident_energy += vb.velocity[i] * vb.velocity[i];
        if (std::fabs(vb.velocity[i]) > std::fabs(incident_peak)) incident_peak = vb.velocity[i];
      }
      if (va.time[i] < 0.5 * (t_top + t_bottom)) {
        echo_energy += d * d;
        if (std::fabs(d) > std::fabs(echo_peak)) echo_peak = d;
      }
    }
    const double r_v = (1 - std::sqrt(mu)) / (1 + std::sqrt(mu));
    CHECK(std::sqrt(echo_energy / incident_energy) == Approx(std::fabs(r_v)).epsilon(0.10));
    CHECK((echo_peak / incident_peak > 0) == (r_v > 0));  // heavy: reversed; light: the same sign
  }
}

TEST_CASE("`grainpulse sound` writes sounding.json with each inclusion's result per method, its cost, sounding.png and run.h5") {
  const auto dir = std::filesystem::temp_directory_path() / "gp_buried_sound";
  std::filesystem::remove_all(dir);
  const std::string cmd = std::string(GP_BINARY) + " sound --set column.grains=700 --set inclusion[1].depth=200 --set "
                          "inclusion[1].mass_ratio=3 --quiet --out " + dir.string();
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream in(dir / "sounding.json");
  const auto j = nlohmann::json::parse(in);
  REQUIRE(j["inclusions"].size() == 1);
  for (const char* method : {"difference", "raw"}) {
    const auto& m = j["inclusions"][0][method];
    for (const char* key : {"detected", "time", "depth_estimate", "depth_estimate_c0", "depth_true", "depth_error_rel",
                            "amplitude_ratio", "sign"})
      CHECK(m.contains(key));
    CHECK(m["sign"] == "heavier");
    CHECK(m["depth_true"] == 200);
  }
  CHECK(j["cost"]["wall_s"].get<double>() > 0);
  CHECK(j["cost"]["grain_steps"].get<double>() > 0);
  std::ifstream png(dir / "sounding.png", std::ios::binary);
  char magic[8] = {};
  png.read(magic, 8);
  CHECK(std::string(magic + 1, 3) == "PNG");
  CHECK(std::filesystem::file_size(dir / "run.h5") > 0);
  CHECK(std::filesystem::file_size(dir / "reference.h5") > 0);
  std::filesystem::remove_all(dir);
}
