// `grainpulse sweep` as users run it: real child processes (and mpirun), so
// tests can kill a sweep and check what it leaves.
#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "process.hpp"
#include "sinks/h5_util.hpp"

using namespace gp::test;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// 1D columns of a few hundred grains: a run takes a few hundredths of a second.
const std::string kSmallSweep = R"(# four runs of a 300-grain chain
[column]
grains = 300

[analysis]
fit_to = 250

[sweep]
physics.n = [2.5, 3]
impulse.velocity = [0.01, 0.02]
)";

// Deeper columns (about 0.15 s a run), so a signal can arrive mid-sweep.
const std::string kLongerSweep = R"([column]
grains = 1500

[analysis]
fit_to = 1200

[sweep]
impulse.velocity = { log = [0.01, 0.04], count = 3 }
physics.n = [2.5, 3]
)";

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::string cell;
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted) {
        if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cell += '"', ++i;
        else if (c == '"') quoted = false;
        else cell += c;
      } else if (c == '"') {
        quoted = true;
      } else if (c == ',') {
        f.push_back(cell), cell.clear();
      } else {
        cell += c;
      }
    }
    f.push_back(cell);
    rows.push_back(f);
  }
  return rows;
}

// The table without wall_s, the one column that depends on the machine and the load.
std::vector<std::vector<std::string>> rows_of(const fs::path& csv) {
  auto rows = parse_csv(read_file(csv));
  REQUIRE_FALSE(rows.empty());
  const auto it = std::find(rows[0].begin(), rows[0].end(), "wall_s");
  REQUIRE(it != rows[0].end());
  const auto col = std::size_t(it - rows[0].begin()), width = rows[0].size();
  for (auto& r : rows) {
    REQUIRE(r.size() == width);
    r.erase(r.begin() + long(col));
  }
  return rows;
}

std::string column(const std::vector<std::vector<std::string>>& rows, std::size_t row, const std::string& name) {
  const auto it = std::find(rows[0].begin(), rows[0].end(), name);
  REQUIRE(it != rows[0].end());
  return rows[row][std::size_t(it - rows[0].begin())];
}

fs::path write_sweep(const fs::path& dir, const std::string& text, const std::string& name = "sweep.toml") {
  write_file(dir / name, text);
  return dir / name;
}

std::size_t summaries_in(const fs::path& runs) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(runs, ec)) n += fs::exists(e.path() / "summary.json");
  return n;
}

bool wait_for_summaries(const fs::path& runs, std::size_t n, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (summaries_in(runs) < n) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

std::vector<double> h5_column(const fs::path& file, const std::string& name) {
  gp::h5::Id f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  REQUIRE(f.valid());
  gp::h5::Id g(H5Gopen2(f, "rows", H5P_DEFAULT));
  REQUIRE(g.valid());
  return gp::h5::read_vector<double>(g, name);
}

}  // namespace

TEST_CASE("A small local sweep writes every run and both tables, and a row's state_hash equals grainpulse run --set of its point") {
  const fs::path d = fresh_dir("local");
  const fs::path file = write_sweep(d, kSmallSweep);
  // --list checks the file and prints the runs without running (or writing) anything.
  const auto listed = grainpulse({"sweep", file.string(), "--out", (d / "out").string(), "--list"});
  CHECK(listed.code == 0);
  CHECK_THAT(listed.out, Contains("4 runs (physics.n × 2, impulse.velocity × 2)") && Contains("0003  physics.n = 3, impulse.velocity = 0.02"));
  CHECK_FALSE(fs::exists(d / "out"));
  const auto r = grainpulse({"sweep", file.string(), "--out", (d / "out").string(), "--jobs", "2"});
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Contains("sweep: 4/4 runs done, 0 failed, 0 running") && Contains("4 completed (0 before), 0 failed"));
  for (const char* id : {"0000", "0001", "0002", "0003"}) {
    CHECK(fs::exists(d / "out/runs" / id / "summary.json"));
    CHECK(fs::exists(d / "out/runs" / id / "run.h5"));
    CHECK(fs::exists(d / "out/runs" / id / "scene.toml"));
  }
  const auto rows = rows_of(d / "out/sweep.csv");
  REQUIRE(rows.size() == 5);
  CHECK(rows[0][1] == "physics.n");
  CHECK(rows[0][2] == "impulse.velocity");
  CHECK(column(rows, 4, "physics.n") == "3");
  CHECK(column(rows, 4, "impulse.velocity") == "0.02");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    CHECK(column(rows, i, "status") == "completed");
    CHECK(std::stod(column(rows, i, "slope")) > 0.1);
    CHECK(std::fabs(std::stod(column(rows, i, "c_over_c0_100")) - 1.0) < 0.05);
    CHECK(column(rows, i, "c_over_c0_1000").empty());  // a 300-grain column never gets there
    CHECK(column(rows, i, "state_hash").size() == 16);
  }
  // sweep.h5 holds the same rows.
  const auto slopes = h5_column(d / "out/sweep.h5", "slope");
  REQUIRE(slopes.size() == 4);
  CHECK(slopes[3] == std::stod(column(rows, 4, "slope")));
  CHECK(h5_column(d / "out/sweep.h5", "physics.n") == std::vector<double>{2.5, 2.5, 3, 3});

  // The same point through `grainpulse run` (the scene part as a scene file, the values as --set).
  write_file(d / "scene.toml", kSmallSweep.substr(0, kSmallSweep.find("[sweep]")));
  const auto one = grainpulse({"run", (d / "scene.toml").string(), "--set", "physics.n=3", "--set", "impulse.velocity=0.02",
                               "--out", (d / "single").string(), "--quiet"});
  REQUIRE(one.code == 0);
  const auto summary = nlohmann::json::parse(read_file(d / "single/summary.json"));
  CHECK(summary["state_hash"].get<std::string>() == column(rows, 4, "state_hash"));

  // Running it again skips every run (same scene hash) and changes nothing.
  const auto mtime = fs::last_write_time(d / "out/runs/0002/summary.json");
  const auto again = grainpulse({"sweep", file.string(), "--out", (d / "out").string()});
  REQUIRE(again.code == 0);
  CHECK_THAT(again.out, Contains("4 done before, 0 to run"));
  CHECK(fs::last_write_time(d / "out/runs/0002/summary.json") == mtime);
  CHECK(rows_of(d / "out/sweep.csv") == rows);
}

TEST_CASE("Two shards merged equal the whole sweep, and --merge names the runs still missing") {
  const fs::path d = fresh_dir("shards");
  const std::string text = kSmallSweep + "keep_h5 = false\n";
  const fs::path file = write_sweep(d, text);
  REQUIRE(grainpulse({"sweep", file.string(), "--out", (d / "whole").string(), "--jobs", "2", "--quiet"}).code == 0);

  const auto s0 = grainpulse({"sweep", file.string(), "--out", (d / "sharded").string(), "--shard", "0/2"});
  INFO(s0.out << s0.err);
  REQUIRE(s0.code == 0);
  CHECK_THAT(s0.out, Contains("shard 0 of 2 (2 runs"));
  // Before the second shard: the merge writes what there is and names what is missing.
  const auto early = grainpulse({"sweep", "--merge", (d / "sharded").string()});
  CHECK(early.code == 1);
  CHECK_THAT(early.err, Contains("have no result"));
  // The second shard from Slurm's job-array variables, as an sbatch --array=0-1 task would be.
  const auto s1 = run_process({"/usr/bin/env", "SLURM_ARRAY_TASK_ID=1", "SLURM_ARRAY_TASK_COUNT=2", GP_BINARY, "sweep",
                               file.string(), "--out", (d / "sharded").string()});
  INFO(s1.out << s1.err);
  REQUIRE(s1.code == 0);
  CHECK_THAT(s1.out, Contains("shard 1 of 2 (2 runs, from SLURM_ARRAY_TASK_ID=1 of SLURM_ARRAY_TASK_COUNT=2)"));
  CHECK(rows_of(d / "sharded/shards/shard-0-of-2.csv").size() == 3);
  CHECK(rows_of(d / "sharded/shards/shard-1-of-2.csv").size() == 3);
  const auto merged = grainpulse({"sweep", "--merge", (d / "sharded").string()});
  INFO(merged.out << merged.err);
  REQUIRE(merged.code == 0);
  CHECK_THAT(merged.out, Contains("4 runs in") && Contains("4 completed, 0 failed, 0 without a result"));
  CHECK(rows_of(d / "sharded/sweep.csv") == rows_of(d / "whole/sweep.csv"));
  // sweep.keep_h5 = false: only the summaries stay.
  for (const char* dir : {"whole", "sharded"})
    for (const auto& e : fs::directory_iterator(d / dir / "runs")) CHECK_FALSE(fs::exists(e.path() / "run.h5"));
}

TEST_CASE("A sweep stopped by SIGINT or killed outright continues where it stopped, to the rows of an uninterrupted sweep") {
  // (While it runs, a second sweep of the same folder is refused: both would write the same runs.)
  const fs::path d = fresh_dir("resume");
  const fs::path file = write_sweep(d, kLongerSweep);
  REQUIRE(grainpulse({"sweep", file.string(), "--out", (d / "ref").string(), "--jobs", "2", "--quiet"}).code == 0);
  const auto reference = rows_of(d / "ref/sweep.csv");
  REQUIRE(reference.size() == 7);

  for (int sig : {SIGINT, SIGKILL}) {
    INFO("signal " << sig);
    const fs::path out = d / (sig == SIGINT ? "int" : "kill");
    {
      Process p({GP_BINARY, "sweep", file.string(), "--out", out.string()});
      REQUIRE(wait_for_summaries(out / "runs", 1, 60));
      if (sig == SIGINT) {  // meanwhile, a second sweep of the same folder is turned away
        const auto second = grainpulse({"sweep", file.string(), "--out", out.string()});
        CHECK(second.code == 2);
        CHECK_THAT(second.err, Contains("is running in it now"));
      }
      p.signal(sig);
      const int code = p.wait();
      if (sig == SIGINT) {
        INFO(p.err());
        CHECK(code == 130);
        CHECK_THAT(p.err(), Contains("sweep interrupted by Interrupt: completed runs are kept"));
      } else {
        CHECK(code == 128 + SIGKILL);
      }
    }
    // Whatever table is there is complete: every run has a row, completed runs have their results.
    std::size_t completed = 0;
    if (fs::exists(out / "sweep.csv")) {
      const auto left = rows_of(out / "sweep.csv");
      REQUIRE(left.size() == 7);
      for (std::size_t i = 1; i < left.size(); ++i) {
        if (column(left, i, "status") != "completed") continue;
        ++completed;
        CHECK(left[i] == reference[i]);
      }
    }
    if (sig == SIGINT) CHECK(completed >= 1);
    const std::size_t done = [&] {
      std::size_t n = 0;
      for (const auto& e : fs::directory_iterator(out / "runs"))
        n += read_file(e.path() / "summary.json").find("\"status\": \"completed\"") != std::string::npos;
      return n;
    }();
    REQUIRE(done >= 1);
    const auto rerun = grainpulse({"sweep", file.string(), "--out", out.string()});
    INFO(rerun.out << rerun.err);
    REQUIRE(rerun.code == 0);
    CHECK_THAT(rerun.out, Contains(std::to_string(done) + " done before, " + std::to_string(6 - done) + " to run"));
    CHECK(rows_of(out / "sweep.csv") == reference);
  }
}

TEST_CASE("Bad sweep files are refused before any run, exit 2, and a folder made from another sweep file is refused with the reason") {
  const fs::path d = fresh_dir("bad");
  const fs::path bad = write_sweep(d, "[column]\ngrains = 300\n\n[sweep]\nphysics.n = [2.5, 1.5]\n", "bad.toml");
  auto r = grainpulse({"sweep", bad.string(), "--out", (d / "out").string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("grainpulse: bad sweep file: " + bad.string() + ":5: key 'physics.n': must be in [2, 64] (got 1.5)"));
  CHECK_FALSE(fs::exists(d / "out"));
  const fs::path unknown = write_sweep(d, "[sweep]\nimpulse.velocty = [0.01]\n", "unknown.toml");
  r = grainpulse({"sweep", unknown.string(), "--out", (d / "out").string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains(unknown.string() + ":2: key 'impulse.velocty': unknown key (did you mean 'impulse.velocity'?)"));
  r = grainpulse({"sweep", (d / "missing.toml").string(), "--out", (d / "out").string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("missing.toml: cannot read sweep file: No such file or directory"));
  CHECK_FALSE(fs::exists(d / "out"));

  const fs::path good = write_sweep(d, kSmallSweep, "good.toml");
  REQUIRE(grainpulse({"sweep", good.string(), "--out", (d / "out").string(), "--quiet"}).code == 0);
  std::string other = kSmallSweep;
  other.replace(other.find("0.02]"), 5, "0.04]");
  const fs::path changed = write_sweep(d, other, "changed.toml");
  r = grainpulse({"sweep", changed.string(), "--out", (d / "out").string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("made from a different sweep file") && Contains("changed.toml:10 reads `impulse.velocity = [0.01, 0.04]`"));
  // Comments and blank lines do not make another sweep.
  const fs::path commented = write_sweep(d, "# the same sweep, annotated\n\n" + kSmallSweep, "commented.toml");
  r = grainpulse({"sweep", commented.string(), "--out", (d / "out").string()});
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Contains("4 done before"));
  // A folder that is not a sweep's.
  fs::create_directories(d / "other");
  write_file(d / "other/notes.txt", "mine");
  r = grainpulse({"sweep", good.string(), "--out", (d / "other").string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("not a sweep folder"));
  r = grainpulse({"sweep", good.string(), "--out", (d / "out").string(), "--shard", "2/2"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("--shard 2/2: needs N ≥ 1 and 0 ≤ k < N"));
}

#ifdef GP_MPIEXEC
TEST_CASE("Under mpirun -n 2 the runs are handed out to both ranks and the rows equal the local sweep's", "[mpi]") {
  const fs::path d = fresh_dir("mpi");
  const fs::path file = write_sweep(d, kSmallSweep);
  REQUIRE(grainpulse({"sweep", file.string(), "--out", (d / "local").string(), "--quiet"}).code == 0);
  const auto r = run_process({GP_MPIEXEC, "-n", "2", "--oversubscribe", GP_BINARY, "sweep", file.string(), "--out", (d / "mpi").string()});
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Contains("4 runs to run on 2 ranks × 1 job") || Contains("to run on 2 ranks"));
  CHECK(rows_of(d / "mpi/sweep.csv") == rows_of(d / "local/sweep.csv"));
  const auto timeline = nlohmann::json::parse(read_file(d / "mpi/timeline.json"));
  CHECK(timeline["ranks"] == 2);
  CHECK(timeline["workers"].contains("rank 0"));
  CHECK(timeline["workers"].contains("rank 1"));
}

TEST_CASE("SIGTERM on one MPI rank stops the whole sweep with valid tables, and the same mpirun line then finishes it", "[mpi]") {
  const fs::path d = fresh_dir("mpi_term");
  const fs::path file = write_sweep(d, kLongerSweep);
  const fs::path out = d / "out";
  const std::vector<std::string> cmd = {GP_MPIEXEC, "-n", "2", "--oversubscribe", GP_BINARY, "sweep", file.string(), "--out", out.string()};
  {
    Process mpirun(cmd);
    REQUIRE(wait_for_summaries(out / "runs", 1, 60));
    const auto rank1 = children_with_env(mpirun.pid(), "OMPI_COMM_WORLD_RANK=1");
    REQUIRE(rank1.size() == 1);
    ::kill(rank1[0], SIGTERM);
    const int code = mpirun.wait();
    INFO(mpirun.out() << mpirun.err());
    CHECK(code != 0);
    CHECK_THAT(mpirun.err(), Contains("sweep interrupted by Terminated"));
  }
  const auto left = rows_of(out / "sweep.csv");
  REQUIRE(left.size() == 7);
  std::size_t completed = 0;
  for (std::size_t i = 1; i < left.size(); ++i) completed += column(left, i, "status") == "completed";
  CHECK(completed < 6);
  const auto rerun = run_process(cmd);
  INFO(rerun.out << rerun.err);
  REQUIRE(rerun.code == 0);
  const auto rows = rows_of(out / "sweep.csv");
  for (std::size_t i = 1; i < rows.size(); ++i) CHECK(column(rows, i, "status") == "completed");
}
#endif
