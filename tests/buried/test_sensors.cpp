// Sensors: what they average, that they obey Newton's law, and that run.h5 stores them as H5MD observables.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include <hdf5.h>

#include "run/simulation.hpp"
#include "scene/scene.hpp"
#include "sinks/h5md_writer.hpp"

using namespace gp;

namespace {

Scene scene(std::vector<std::string> overrides) { return parse_scene(default_scene_text(), "<test>", overrides); }

void run(Simulation& sim) {
  while (!sim.finished()) sim.advance(1 << 20);
}

}  // namespace

TEST_CASE("A surface sensor reads the kick at t = 0 and a deep one reads exactly nothing until the pulse arrives") {
  Simulation sim(scene({"column.grains=2000", "run.until_depth=300", "sensor[1].depth=0", "sensor[2].depth=1500"}));
  run(sim);
  const auto& top = sim.sensor_traces()[0];
  const auto& deep = sim.sensor_traces()[1];
  CHECK(top.time.front() == 0.0);
  CHECK(top.velocity.front() == -0.01);
  CHECK(top.force.front() == 0.0);
  // The front is at depth 300 when the run ends: depth 1500 has not moved (the precursor flushes to zero).
  CHECK(*std::max_element(deep.velocity.begin(), deep.velocity.end()) == 0.0);
  CHECK(*std::min_element(deep.velocity.begin(), deep.velocity.end()) == 0.0);
  // Sampled finely enough to resolve the pulse: many samples while the top grain's contact is loaded.
  int loaded = 0;
  const double fmax = *std::max_element(top.force.begin(), top.force.end());
  for (double f : top.force) loaded += f > 0.5 * fmax;
  CHECK(loaded >= 10);
}

TEST_CASE("The top grain's sensed force from below is its mass times the rate of change of its sensed velocity (Newton)") {
  Simulation sim(scene({"column.grains=2000", "run.until_depth=200", "sensor[1].depth=0"}));
  run(sim);
  const auto& s = sim.sensor_traces()[0];
  const double fmax = *std::max_element(s.force.begin(), s.force.end());
  int checked = 0;
  for (std::size_t i = 0; i + 1 < s.time.size(); ++i) {
    const double f = 0.5 * (s.force[i] + s.force[i + 1]);
    if (f < 0.2 * fmax) continue;
    // The top grain feels only its contact below and gravity, which the static force balances.
    const double dvdt = (s.velocity[i + 1] - s.velocity[i]) / (s.time[i + 1] - s.time[i]);
    CHECK(dvdt * 1.0 == Approx(f).epsilon(0.01));
    ++checked;
  }
  CHECK(checked >= 5);
}

TEST_CASE("A 2D sensor averages the width grains of its row nearest its x, or the whole row with width 0") {
  Simulation sim(scene({"column.dimension=2", "column.width=8", "column.grains=100", "run.until_depth=40", "sensor[1].depth=0",
                        "sensor[2].depth=1", "sensor[2].width=3", "sensor[2].x=4"}));
  run(sim);
  const ColumnModel& m = sim.model();
  const auto& whole = sim.sensor_traces()[0];
  const auto& three = sim.sensor_traces()[1];
  CHECK(whole.grains.size() == 8);
  // Depth 1 is row 98, an even row: its grains sit at x = j, so the three nearest x = 4 are j = 4, 3 and 5.
  const int row = 98;
  CHECK(std::set<int>(three.grains.begin(), three.grains.end()) == std::set<int>{row * 8 + 3, row * 8 + 4, row * 8 + 5});
  double mean = 0.0;
  for (int j = 0; j < 8; ++j) mean += sim.state().vz[(m.rows - 1) * 8 + j];
  CHECK(whole.velocity.back() == Approx(mean / 8).epsilon(1e-12));
  CHECK(whole.step.back() == sim.state().step);
}

TEST_CASE("run.h5 stores each sensor as an H5MD observable with step, time and value") {
  Simulation sim(scene({"column.grains=500", "run.until_depth=100", "sensor[1].depth=0", "sensor[2].depth=50"}));
  run(sim);
  const auto path = std::filesystem::temp_directory_path() / "gp_buried_sensors.h5";
  {
    H5mdWriter w(path);
    w.write_static(sim);
    w.close(sim, "completed", "{}");
  }
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  for (int k : {1, 2})
    for (const char* q : {"velocity", "force"})
      for (const char* part : {"step", "time", "value"}) {
        const std::string name = "observables/sensor_" + std::to_string(k) + "/" + q + "/" + part;
        INFO(name);
        const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
        REQUIRE(d >= 0);
        const hid_t sp = H5Dget_space(d);
        CHECK(H5Sget_simple_extent_npoints(sp) == hssize_t(sim.sensor_traces()[k - 1].time.size()));
        H5Sclose(sp);
        H5Dclose(d);
      }
  std::vector<double> v(sim.sensor_traces()[0].time.size());
  const hid_t d = H5Dopen2(f, "observables/sensor_1/velocity/value", H5P_DEFAULT);
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(d);
  H5Fclose(f);
  CHECK(v == sim.sensor_traces()[0].velocity);
  std::filesystem::remove(path);
}
