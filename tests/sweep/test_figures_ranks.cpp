// `grainpulse figures` on the sweep engine: a run another rank did reaches
// rank 0 through its record file as the same run, and under mpirun the
// figures equal one process's to the byte.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "figures/runs.hpp"
#include "model/column.hpp"
#include "process.hpp"
#include "run/checkpoint.hpp"

using namespace gp;
using namespace gp::test;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

const figures::RunSpec kSpec{"record_probe",
                             {"column.grains=600", "run.until_depth=500", "analysis.fit_from=20", "analysis.fit_to=400",
                              "analysis.spectra_depths=[100, 200]", "analysis.ke_profile_times=[2, 5]"},
                             true};

}  // namespace

TEST_CASE("A figure run read back from its record file is the run itself: state, front track, c(z), recorder samples and probe forces bit-identical") {
  const fs::path dir = fresh_dir("figure_record");
  const figures::RunOutcome ran = figures::run_spec(kSpec);
  REQUIRE(ran.sim);
  REQUIRE(ran.sim->status() == RunStatus::Completed);
  REQUIRE(!ran.peak_force.empty());
  // Depths the front never reached carry NaN: they must survive the trip (JSON has no NaN).
  std::size_t unreached = 0;
  for (double f : ran.peak_force) unreached += !std::isfinite(f);
  figures::write_outcome_record(dir, kSpec, ran);
  const figures::RunOutcome back = figures::read_outcome_record(dir, kSpec);
  REQUIRE(back.sim);
  const Simulation &a = *ran.sim, &b = *back.sim;
  CHECK(b.status() == RunStatus::Completed);
  CHECK(state_hash(b.state()) == state_hash(a.state()));
  CHECK(observer_hash(b.front_track(), b.energies(), b.velocity_traces(), b.kinetic_profiles()) ==
        observer_hash(a.front_track(), a.energies(), a.velocity_traces(), a.kinetic_profiles()));
  CHECK(b.velocity_traces().size() == 2);
  CHECK(b.kinetic_profiles().size() == 2);
  const auto pa = a.speed_profile(), pb = b.speed_profile();
  REQUIRE(pa.size() == pb.size());
  REQUIRE(!pa.empty());
  for (std::size_t k = 0; k < pa.size(); ++k) CHECK(pb[k].c == pa[k].c);
  CHECK(b.fit().slope == a.fit().slope);
  CHECK(b.stats().energy_drift_max == a.stats().energy_drift_max);
  REQUIRE(back.peak_force.size() == ran.peak_force.size());
  std::size_t unreached_back = 0;
  for (std::size_t k = 0; k < ran.peak_force.size(); ++k) {
    if (std::isfinite(ran.peak_force[k])) {
      CHECK(back.peak_force[k] == ran.peak_force[k]);
    } else {
      ++unreached_back;
      CHECK(!std::isfinite(back.peak_force[k]));
    }
  }
  CHECK(unreached_back == unreached);
  CHECK(back.static_force == ran.static_force);
}

TEST_CASE("A figure record that is missing or belongs to another scene is refused, naming the file") {
  const fs::path dir = fresh_dir("figure_record_bad");
  CHECK_THROWS_WITH(figures::read_outcome_record(dir, kSpec), Contains("outcome.json: no such file"));
  figures::write_outcome_record(dir, kSpec, figures::run_spec(kSpec));
  figures::RunSpec other = kSpec;
  other.overrides.push_back("impulse.velocity=0.02");  // same name, another scene
  CHECK_THROWS_WITH(figures::read_outcome_record(dir, other), Contains("checkpoint.h5: was written for another scene"));
  fs::rename(dir / kSpec.name, dir / "renamed");
  other = kSpec;
  other.name = "renamed";
  CHECK_THROWS_WITH(figures::read_outcome_record(dir, other), Contains("holds run 'record_probe'"));
  write_file(dir / "renamed/outcome.json", R"({"name": "renamed", "error": "", "wall_s": 1})");
  write_file(dir / "renamed/checkpoint.h5", "torn");
  CHECK_THROWS_WITH(figures::read_outcome_record(dir, other), Contains("renamed/checkpoint.h5: not an HDF5 file"));
}

#ifdef GP_MPIEXEC
TEST_CASE("Under mpirun -n 2 figures --quick spreads its runs over both ranks and writes the numbers and PNGs of one process", "[mpi]") {
  const fs::path d = fresh_dir("figures_mpi");
  const auto one = grainpulse({"figures", "--quick", "--jobs", "1", "--quiet", "--out", (d / "one").string()}, 300);
  INFO(one.err);
  REQUIRE(one.code == 0);
  const auto r = run_process({GP_MPIEXEC, "-n", "2", "--oversubscribe", GP_BINARY, "figures", "--quick", "--jobs", "1", "--out",
                              (d / "two").string()},
                             300);
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.err, Contains("on 2 ranks × 1 thread"));
  auto numbers = [](const fs::path& p) {
    auto j = nlohmann::json::parse(read_file(p));
    std::set<std::string> workers;
    for (const auto& run : j["runs"]) workers.insert(run["worker"].get<std::string>());
    for (const char* k : {"runs", "wall_s", "runs_wall_s", "threads", "ranks", "handback_s"}) j.erase(k);
    return std::make_pair(j, workers);
  };
  const auto [a, workers_one] = numbers(d / "one/figures.json");
  const auto [b, workers_two] = numbers(d / "two/figures.json");
  CHECK(nlohmann::json::parse(read_file(d / "two/figures.json"))["ranks"] == 2);
  CHECK(workers_two == std::set<std::string>{"rank 0", "rank 1"});
  // Every figure number, bit for bit (JSON keeps the shortest exact form), and every picture, byte for byte.
  CHECK(a.dump() == b.dump());
  std::size_t pngs = 0;
  for (const auto& e : fs::directory_iterator(d / "one")) {
    if (e.path().extension() != ".png") continue;
    ++pngs;
    INFO(e.path().filename());
    CHECK(read_file(e.path()) == read_file(d / "two" / e.path().filename()));
  }
  CHECK(pngs >= 12);
  CHECK(!fs::exists(d / "two/.runs"));  // the hand-over files are gone once rank 0 has read them
}
#endif
