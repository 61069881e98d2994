// The exporter's claims, checked against what the physics says, not the exporter's own arithmetic:
// at rest every free grain's contacts carry its weight, a grain's kinetic energy is ½ m v² of the
// velocity it was given, times outside the stored range are refused by name, and [store] stores
// only what it asks for. The files' readability by real readers is tests/export/readers.py.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include <hdf5.h>

#include "core/helpers.hpp"
#include "model/column.hpp"
#include "run/simulation.hpp"
#include "sinks/export_csv.hpp"
#include "sinks/export_formats.hpp"
#include "sinks/export_frame.hpp"
#include "sinks/h5md_reader.hpp"

namespace fs = std::filesystem;
using gp::test::scene_with;
using Catch::Matchers::Contains;

namespace {

const std::vector<std::string> k2D = {"column.dimension=2", "column.width=8", "column.grains=30", "run.until_depth=20",
                                      "analysis.fit_from=2", "analysis.fit_to=15"};

gp::ExportFrame rest_frame(const gp::Simulation& sim) {
  const gp::ColumnState s = gp::make_rest_state(sim.model());
  return gp::make_export_frame(sim.model(), s, gp::make_snapshot(sim.model(), s, true));
}

int run_binary(const std::string& args) { return std::system((std::string(GP_BINARY) + " " + args).c_str()); }

std::string run_2d(const std::string& name, const std::string& store) {
  const fs::path out = fs::temp_directory_path() / name;
  fs::remove_all(out);
  std::string args = "run --quiet --out " + out.string();
  for (const auto& k : k2D) args += " --set " + k;
  REQUIRE(run_binary(args + " " + store) == 0);
  return (out / "run.h5").string();
}

bool h5_has(const std::string& file, const char* path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  const bool has = H5Lexists(f, path, H5P_DEFAULT) > 0;
  H5Fclose(f);
  return has;
}

}  // namespace

TEST_CASE("At rest in the ground state the exported contact force on every free grain carries its weight m g, and the fixed row carries the whole column") {
  gp::Simulation sim(scene_with(k2D));
  const gp::ExportFrame f = rest_frame(sim);
  const double g = 0.01, W = 8, rows = 30;
  REQUIRE(f.grains() == std::size_t(W * rows));
  double on_fixed = 0;
  for (std::size_t i = 0; i < f.grains(); ++i) {
    if (f.fixed[i]) {
      on_fixed += f.contact_force[i][2];
      continue;
    }
    CHECK(f.contact_force[i][2] == Approx(f.mass[i] * g).epsilon(1e-9));
    CHECK(std::abs(f.contact_force[i][0]) < 1e-12);
    CHECK(f.contact_force[i][1] == 0.0);
  }
  CHECK(on_fixed == Approx(-g * W * (rows - 1)).epsilon(1e-9));  // everything above presses down on it
}

TEST_CASE("The exported kinetic energy of a grain is half its mass times the square of the velocity it was given") {
  gp::Simulation sim(scene_with(k2D));
  const auto& m = sim.model();
  gp::ColumnState s = gp::make_rest_state(m);
  const std::size_t top = m.grain_count() - 3;
  s.vz[top] = -0.02, s.vx[top] = 0.01;
  const gp::ExportFrame f = gp::make_export_frame(m, s, gp::make_snapshot(m, s, true));
  CHECK(f.kinetic_energy[top] == Approx(0.5 * 1.0 * (0.02 * 0.02 + 0.01 * 0.01)).epsilon(1e-15));
  CHECK(f.kinetic_energy[top - 1] == 0.0);
  CHECK(f.velocity[top][0] == 0.01);
  CHECK(f.velocity[top][2] == -0.02);
}

TEST_CASE("Voids are left out of the export: a column with voids lists only the grains present") {
  auto keys = k2D;
  keys.push_back("defects.void_every_rows=4");
  gp::Simulation sim(scene_with(keys));
  const gp::ExportFrame f = rest_frame(sim);
  std::size_t voids = 0;
  for (auto p : sim.model().present) voids += p ? 0 : 1;
  REQUIRE(voids > 0);
  CHECK(f.grains() == 240 - voids);
  std::istringstream xyz(gp::extxyz_frame(f));
  std::size_t n = 0;
  xyz >> n;
  CHECK(n == f.grains());
}

TEST_CASE("export --times picks the nearest stored snapshot and refuses a time outside the stored range, naming the flag and the range") {
  const std::vector<double> stored = {0.0, 1.0, 2.0, 3.0};
  CHECK(gp::select_snapshots(stored, {}) == std::vector<std::size_t>{0, 1, 2, 3});
  CHECK(gp::select_snapshots(stored, {1.4, 1.6, 3.0, 1.5}) == std::vector<std::size_t>{1, 2, 3});
  CHECK_THROWS_WITH(gp::select_snapshots(stored, {3.5}), Contains("--times 3.5") && Contains("[0, 3]"));
  CHECK_THROWS_WITH(gp::select_snapshots(stored, {-1}), Contains("--times -1"));
}

TEST_CASE("The LAMMPS dump of a 2D column has a periodic x side of W r_c and open z") {
  gp::Simulation sim(scene_with(k2D));
  const std::string dump = gp::lammps_dump_frame(rest_frame(sim));
  CHECK_THAT(dump, Contains("ITEM: NUMBER OF ATOMS\n240\n"));
  CHECK_THAT(dump, Contains("ITEM: BOX BOUNDS pp ff ff\n0 8\n"));
  CHECK_THAT(dump, Contains("ITEM: ATOMS id type x y z vx vy vz ke fx fy fz mass\n"));
}

TEST_CASE("The VTK force chains hold one line per contact between present grains, two points each") {
  gp::Simulation sim(scene_with(k2D));
  const gp::ExportFrame f = rest_frame(sim);
  // A triangular lattice: each grain above the fixed row rests on two below and touches the next in its
  // row (the fixed row's grains share no contacts: neither moves).
  const std::size_t contacts = 29 * 8 * 3;
  REQUIRE(f.contacts() == contacts);
  const std::string vtk = gp::vtk_force_chains(f);
  CHECK_THAT(vtk, Contains("POINTS " + std::to_string(2 * contacts) + " double\n"));
  CHECK_THAT(vtk, Contains("LINES " + std::to_string(contacts) + " " + std::to_string(3 * contacts) + "\n"));
  // No line crosses the periodic box: every bond is about r_c long.
  for (std::size_t c = 0; c < f.contacts(); ++c) {
    double r2 = 0;
    for (int k = 0; k < 3; ++k) r2 += std::pow(f.end_b[c][k] - f.end_a[c][k], 2);
    CHECK(std::sqrt(r2) == Approx(1.0).epsilon(0.05));
  }
}

TEST_CASE("run.h5 holds per-grain kinetic energy and contact forces only when [store] asks for them, and then one frame per snapshot") {
  const std::string plain = run_2d("gp_export_store_plain", "--set store.snapshots=true");
  CHECK(h5_has(plain, "/particles/column/position"));
  CHECK_FALSE(h5_has(plain, "/particles/column/kinetic_energy"));
  CHECK_FALSE(h5_has(plain, "/observables/contacts"));
  const std::string all = run_2d("gp_export_store_all",
                                 "--set store.snapshots=true --set store.kinetic_energy=true --set store.contact_forces=true "
                                 "--set store.every=0.1");
  gp::RunFile run(all);
  const auto times = run.read_doubles("/particles/column/position/time");
  CHECK(times.size() >= 3);
  CHECK(run.read_doubles("/particles/column/kinetic_energy/time") == times);
  CHECK(run.read_doubles("/observables/contacts/force/time") == times);
  for (std::size_t k = 1; k < times.size(); ++k) CHECK(times[k] - times[k - 1] == Approx(0.1).epsilon(0.02));
  CHECK(run.unit_of("/particles/column/position/value") == "r_c");
  CHECK(run.unit_of("/particles/column/kinetic_energy/value") == "m_0 r_c+2 tau-2");
}

TEST_CASE("The observables' CSV files open with a header naming each column and its unit from run.h5") {
  gp::RunFile run(run_2d("gp_export_csv", ""));
  const auto files = gp::observables_csv(run);
  REQUIRE(files.size() == 4);
  for (const auto& [name, text] : files) {
    const std::string header = text.substr(0, text.find('\n'));
    if (name == "c_of_z.csv") CHECK(header == "depth [row],c [row tau-1],c0 [row tau-1],arrival [tau]");
    if (name == "arrival_time.csv") CHECK(header == "depth [row],arrival [tau]");
    if (name == "energy.csv") CHECK_THAT(header, Contains("time [tau],step,kinetic [m_0 r_c+2 tau-2]"));
    if (name == "pulse_front.csv") CHECK_THAT(header, Contains("time [tau],step,depth [row],row,speed [row tau-1]"));
  }
}

TEST_CASE("render.snapshots is still accepted: it sets store.snapshots with a warning naming the new key, and a stored scene carries store.snapshots only") {
  const gp::Scene s = scene_with({"render.snapshots=true"});
  CHECK(s.store.snapshots);
  REQUIRE(s.warnings.size() == 1);
  CHECK_THAT(s.warnings[0], Contains("store.snapshots"));
  const std::string toml = gp::scene_to_toml(s);
  CHECK(toml.find("[render]") != std::string::npos);
  const gp::Scene again = gp::parse_scene(toml, "<stored>");
  CHECK(again.store.snapshots);
  CHECK(again.warnings.empty());
}

TEST_CASE("store.kinetic_energy and store.contact_forces without store.snapshots are refused, naming the key") {
  CHECK_THROWS_WITH(scene_with({"store.kinetic_energy=true"}), Contains("store.kinetic_energy") && Contains("store.snapshots"));
  CHECK_THROWS_WITH(scene_with({"store.contact_forces=true"}), Contains("store.contact_forces"));
}
