// Sweep files in-process: expansion, the scene part's line numbers, what counts
// as the same sweep, refusals with file:line and key, shards, the table text.
#include <catch2/catch.hpp>

#include <set>

#include "scene/scene.hpp"
#include "sweep/schedule.hpp"
#include "sweep/sweep_file.hpp"
#include "sweep/sweep_table.hpp"
#include "sweep/toml_lines.hpp"

using namespace gp;
using namespace gp::sweep;
using Catch::Matchers::Contains;

namespace {

const std::string kScene = R"(# a tiny column
[column]
grains = 300

[analysis]
fit_to = 250
)";

SweepFile sweep_of(const std::string& table) { return parse_sweep(kScene + table, "s.toml"); }

}  // namespace

TEST_CASE("A product sweep expands with the last key fastest, and each run is the scene part plus --set overrides") {
  const auto sw = sweep_of("[sweep]\nphysics.n = [2.5, 3]\nimpulse.velocity = [0.01, 0.02, 0.04]\n");
  REQUIRE(sw.runs.size() == 6);
  REQUIRE(sw.axes.size() == 2);
  CHECK(sw.axes[0].key == "physics.n");
  CHECK(sw.axes[0].line == 8);
  CHECK(sw.runs[0].id == "0000");
  CHECK(sw.runs[1].values == std::vector<std::string>{"2.5", "0.02"});
  CHECK(sw.runs[3].values == std::vector<std::string>{"3", "0.01"});
  CHECK(sw.runs[5].overrides == std::vector<std::string>{"physics.n=3", "impulse.velocity=0.04"});
  // The run's scene is exactly the scene parser's reading of the scene part with those overrides.
  const Scene s = parse_scene(sw.scene_text, "x", sw.runs[5].overrides);
  CHECK(scene_to_toml(s) == sw.runs[5].scene_toml);
  CHECK(s.physics.n == 3);
  CHECK(s.column.grains == 300);
  std::set<std::string> hashes;
  for (const auto& r : sw.runs) hashes.insert(r.scene_hash);
  CHECK(hashes.size() == 6);
  CHECK(sw.keep_h5);
}

TEST_CASE("zip pairs the i-th values, and log and range spell out their values exactly") {
  const auto sw = sweep_of(
      "[sweep]\nmode = \"zip\"\nkeep_h5 = false\nimpulse.velocity = { log = [0.01, 1], count = 3 }\n"
      "defects.seed = { range = [5, 9], step = 2 }\n");
  CHECK(sw.mode == SweepMode::Zip);
  CHECK_FALSE(sw.keep_h5);
  REQUIRE(sw.runs.size() == 3);
  CHECK(sw.axes[0].values == std::vector<std::string>{"0.01", "0.1", "1.0"});
  CHECK(sw.axes[1].values == std::vector<std::string>{"5", "7", "9"});
  CHECK(sw.runs[2].overrides == std::vector<std::string>{"impulse.velocity=1.0", "defects.seed=9"});
  // Integer keys take rounded log values; strings and lists travel as TOML literals.
  const auto g = sweep_of("[sweep]\ncolumn.grains = { log = [300, 3000], count = 3 }\nintegrator.method = [\"verlet\", \"gear3\"]\n");
  CHECK(g.axes[0].values == std::vector<std::string>{"300", "949", "3000"});
  CHECK(g.axes[1].values == std::vector<std::string>{"\"verlet\"", "\"gear3\""});
  const auto l = sweep_of("[sweep]\nanalysis.spectra_depths = [[50], [50, 100]]\n");
  CHECK(l.runs[1].overrides[0] == "analysis.spectra_depths=[50, 100]");
}

TEST_CASE("The scene part keeps every line number, and comments and blank lines do not make another sweep") {
  const std::string text = kScene + "[sweep] # the swept keys\nphysics.n = [\n  2.5,\n  3,\n]\n\n[run]\nenergy_every = 0.5\n";
  const auto sw = parse_sweep(text, "s.toml");
  const auto lines = scan_toml_lines(sw.scene_text);
  REQUIRE(lines.size() == scan_toml_lines(text).size());
  CHECK(lines[6].text.empty());   // the [sweep] header (line 7)
  CHECK(lines[8].text.empty());   // inside the multi-line list
  CHECK(lines[12].text == "[run]");  // a table after [sweep] is scene again
  CHECK(parse_scene(sw.scene_text, "x").run.energy_every == 0.5);
  // A bad scene key after the sweep table is reported at its own line.
  CHECK_THROWS_WITH(parse_sweep(text + "widht = 3\n", "s.toml"), Contains("s.toml:15: key 'run.widht'"));
  const auto commented = parse_sweep("# another comment\n" + text + "\n\n", "s.toml");
  CHECK(commented.signature == sw.signature);
  CHECK(parse_sweep(text + "[physics]\nn = 3\n", "s.toml").signature != sw.signature);
  // Brackets inside strings and multi-line strings are not tables.
  const auto tricky = scan_toml_lines("a = \"\"\"\n[sweep]\n\"\"\"\n[b] # [c]\nx = '[d]'\n");
  CHECK(tricky[1].table.empty());
  CHECK_FALSE(tricky[1].header);
  CHECK(tricky[3].table == "b");
  CHECK(tricky[3].significant == "[b]");
  CHECK(tricky[4].significant == "x = '[d]'");
}

TEST_CASE("Bad sweep files are refused naming the file, the line and the key") {
  auto refused = [](const std::string& table) {
    try {
      sweep_of(table);
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(refused("[sweep]\nphysics.nn = [2.5]\n"), Contains("s.toml:8: key 'physics.nn': unknown key (did you mean 'physics.n'?)"));
  CHECK_THAT(refused("[sweep]\nphysics.n = [2.5, 1.5]\n"), Contains("s.toml:8: key 'physics.n': must be in [2, 64] (got 1.5)"));
  CHECK_THAT(refused("[sweep]\nphysics.n = 2.5\n"), Contains("s.toml:8: key 'physics.n': must be a list of values"));
  CHECK_THAT(refused("[sweep]\nphysics.n = []\n"), Contains("s.toml:8: key 'physics.n': lists no values"));
  CHECK_THAT(refused("[sweep]\nmode = \"zip\"\nphysics.n = [2.5, 3]\nimpulse.velocity = [0.01]\n"),
             Contains("s.toml:10: key 'impulse.velocity': sweep.mode = \"zip\"") && Contains("same number of values"));
  CHECK_THAT(refused("[sweep]\nmode = \"zap\"\nphysics.n = [3]\n"), Contains("s.toml:8: key 'sweep.mode': must be \"product\" or \"zip\""));
  CHECK_THAT(refused("[sweep]\nmdoe = \"zip\"\nphysics.n = [3]\n"), Contains("key 'sweep.mdoe'") && Contains("did you mean 'sweep.mode'"));
  CHECK_THAT(refused("[sweep]\nimpulse.velocity = { log = [0, 1], count = 3 }\n"), Contains("s.toml:8: key 'impulse.velocity': log spacing needs lo > 0"));
  CHECK_THAT(refused("[sweep]\nimpulse.velocity = { log = [0.1, 1] }\n"), Contains("needs count = k"));
  CHECK_THAT(refused("[sweep]\ncolumn.grains = { log = [10, 12], count = 5 }\n"), Contains("repeat integers"));
  CHECK_THAT(refused("[sweep]\nintegrator.method = { range = [1, 3] }\n"), Contains("range needs a numeric key"));
  CHECK_THAT(refused("[sweep]\ndefects.seed = { range = [3, 1] }\n"), Contains("needs first ≤ last"));
  CHECK_THAT(refused("[sweep]\ndefects.seed = { range = [1, 3], by = 2 }\n"), Contains("unknown 'by' next to range"));
  CHECK_THAT(refused("[sweep]\nintegrator.method = [\"verlet\", \"gear4\"]\n"),
             Contains("s.toml:8: key 'integrator.method': must be one of verlet|gear3|yoshida4|dopri5 (got 'gear4')"));
  // A combination the values make is placed at the swept key that causes it, naming the run.
  CHECK_THAT(refused("[sweep]\nphysics.a = [1e4, 1]\n"),
             Contains("s.toml:8: key 'physics.a': compaction beyond r_c/2") && Contains("(sweep run 0001: physics.a = 1)"));
  CHECK_THAT(refused("[sweep]\nrun.until_depth = [100, 400]\n"),
             Contains("s.toml:8: key 'run.until_depth': is deeper than the column"));
  CHECK_THAT(refused(""), Contains("s.toml: no [sweep] table"));
  CHECK_THAT(refused("[sweep]\nmode = \"zip\"\n"), Contains("names no scene key to sweep"));
  CHECK_THAT(refused("[sweep]\nphysics.n = [3, 3.5\n"), Contains("s.toml:") && Contains("malformed TOML"));
  CHECK_THROWS_WITH(parse_sweep("sweep.physics.n = [3]\n", "d.toml"), Contains("d.toml:1: key 'sweep': the sweep must be a [sweep] table"));
  CHECK_THROWS_WITH(parse_sweep("[column]\ngrians = 3\n[sweep]\nphysics.n = [3]\n", "d.toml"),
                    Contains("d.toml:2: key 'column.grians': unknown key"));
}

TEST_CASE("Shards split a sweep into disjoint, complete shares of about equal expected cost, the same on every shard") {
  const auto sw = sweep_of("[sweep]\ncolumn.grains = { log = [300, 30000], count = 9 }\nphysics.n = [2.5, 3, 6]\n");
  for (int n : {1, 2, 3, 5}) {
    std::set<std::size_t> seen;
    std::vector<double> load;
    double total = 0, dearest = 0;
    for (const auto& r : sw.runs) total += r.expected_cost, dearest = std::max(dearest, r.expected_cost);
    for (int k = 0; k < n; ++k) {
      double cost = 0;
      for (std::size_t i : shard_members(sw, {k, n, ""})) {
        CHECK(seen.insert(i).second);
        cost += sw.runs[i].expected_cost;
      }
      load.push_back(cost);
    }
    CHECK(seen.size() == sw.runs.size());
    // Greedy (dearest to the least loaded) is never worse than the mean share plus one run.
    CHECK(*std::max_element(load.begin(), load.end()) <= 1.01 * (total / n + dearest));
  }
  // The dearest first: the deepest columns lead.
  const auto order = dearest_first(sw, {0, 1, 2, 26, 25});
  CHECK(sw.runs[order.front()].expected_cost >= sw.runs[order.back()].expected_cost);
  CHECK(order.front() >= 24);
  // Expected cost grows with the column and with the force-law exponent's stiffness.
  CHECK(sw.runs[24].expected_cost > 10 * sw.runs[0].expected_cost);
}

TEST_CASE("The shard comes from --shard k/N, or from Slurm's job-array variables") {
  CHECK(select_shard("", {}) == std::nullopt);
  auto s = select_shard("2/5", {{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_COUNT", "2"}});
  REQUIRE(s);
  CHECK(s->index == 2);
  CHECK(s->count == 5);
  s = select_shard("", {{"SLURM_ARRAY_TASK_ID", "7"}, {"SLURM_ARRAY_TASK_COUNT", "4"}, {"SLURM_ARRAY_TASK_MIN", "4"}});
  REQUIRE(s);
  CHECK(s->index == 3);
  s = select_shard("", {{"SLURM_ARRAY_TASK_ID", "8"}, {"SLURM_ARRAY_TASK_COUNT", "4"}, {"SLURM_ARRAY_TASK_STEP", "4"}});
  REQUIRE(s);
  CHECK(s->index == 2);
  CHECK_THROWS_WITH(select_shard("3/2", {}), Contains("--shard 3/2"));
  CHECK_THROWS_WITH(select_shard("x", {}), Contains("expected k/N"));
  CHECK_THROWS_WITH(select_shard("", {{"SLURM_ARRAY_TASK_ID", "1"}}), Contains("SLURM_ARRAY_TASK_COUNT is not"));
  CHECK_THROWS_WITH(select_shard("", {{"SLURM_ARRAY_TASK_ID", "9"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}), Contains("does not fit"));
}

TEST_CASE("The CSV table: every column, numbers in their shortest exact form, unknown numbers empty, text quoted") {
  const auto sw = sweep_of("[sweep]\nintegrator.method = [\"verlet\"]\nrender.size = [[640, 360]]\n");
  SweepRow r = pending_row(sw.runs[0]);
  r.status = "completed";
  r.slope = 0.1;
  r.c_ratio[0] = 1.0009870834840635;
  r.state_hash = "1eae3b1335416fc1";
  const std::string csv = table_csv(sw, {r});
  CHECK_THAT(csv, Contains("id,integrator.method,render.size,status,slope,slope_err,c_over_c0_100,c_over_c0_300,c_over_c0_1000,"
                           "c_over_c0_3000,c_over_c0_10000,energy_drift_rel_max,wall_s,state_hash,scene_hash\n"));
  CHECK_THAT(csv, Contains("0000,verlet,\"[640, 360]\",completed,0.1,,1.0009870834840635,,,,,,,1eae3b1335416fc1," + r.scene_hash));
  // Rows survive the trip between ranks unchanged.
  CHECK(table_csv(sw, {row_from_json(nlohmann::json::parse(row_to_json(r).dump()))}) == csv);
}
