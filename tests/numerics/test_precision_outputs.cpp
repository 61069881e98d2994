// The precision subcommand's outputs and the step-doubling error estimate of `grainpulse run`.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sim_helpers.hpp"
#include "sinks/summary.hpp"
#include "study/error_estimate.hpp"

namespace fs = std::filesystem;
using namespace gp;
using Catch::Matchers::Contains;

namespace {
int run_binary(const std::string& args) { return std::system((std::string(GP_BINARY) + " " + args).c_str()); }
nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}
std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
}  // namespace

TEST_CASE("grainpulse precision writes precision.csv, precision.json (dt, errors, wall times, observed_order) and a PNG") {
  const fs::path out = fs::temp_directory_path() / "gp_test_precision";
  fs::remove_all(out);
  const int rc = run_binary(
      "precision --set column.grains=300 --set analysis.fit_from=20 --set analysis.fit_to=150 --depths 50,150 "
      "--until-depth 200 --levels 3 --tolerances 1e-8,1e-10 --quiet --out " + out.string() + " > " +
      (out.string() + ".txt"));
  REQUIRE(rc == 0);
  const auto j = read_json(out / "precision.json");
  CHECK_THAT(j["reference"]["description"].get<std::string>(), Contains("yoshida4"));
  for (const char* m : {"verlet", "gear3", "yoshida4", "dopri5"}) {
    INFO(m);
    REQUIRE(j["methods"].contains(m));
    const auto& mj = j["methods"][m];
    for (const char* k : {"dt", "arrival_error", "energy_error", "wall_s", "observed_order"}) CHECK(mj.contains(k));
    CHECK(mj["dt"].size() == (std::string(m) == "dopri5" ? 2u : 3u));
    CHECK(mj["arrival_error"].size() == mj["dt"].size());
  }
  // Orders at these coarse steps (ω dt = 1/2, 1/4, 1/8): within ±15 % of the formal ones.
  CHECK(j["methods"]["verlet"]["observed_order"].get<double>() == Approx(2.0).epsilon(0.15));
  CHECK(j["methods"]["yoshida4"]["observed_order"].get<double>() == Approx(4.0).epsilon(0.15));
  const std::string csv = read_text(out / "precision.csv");
  CHECK_THAT(csv, Contains("method,dt,omega_dt,tolerance,status,arrival_err_rel"));
  CHECK_THAT(csv, Contains("t_peak_z50,t_peak_z150"));
  const std::string png = read_text(out / "work_precision.png");
  REQUIRE(png.size() > 1000);
  CHECK(png.substr(1, 3) == "PNG");
  CHECK_FALSE(fs::exists(out / ".work_precision.png.tmp"));
  CHECK_THAT(read_text(out.string() + ".txt"), Contains("observed order"));
}

// Issue 20: with two levels the auto dt lies outside the swept dt, and an order may have too few
// usable levels; the report says why a number is missing, never a bare "nan".
TEST_CASE("grainpulse precision --levels 2 prints no bare nan: every missing order or error says why") {
  const fs::path out = fs::temp_directory_path() / "gp_test_precision_levels2";
  fs::remove_all(out);
  const int rc = run_binary("precision --set column.grains=300 --set analysis.fit_from=20 --set analysis.fit_to=150 --depths 50,150 "
                            "--until-depth 200 --levels 2 --methods verlet yoshida4 --quiet --out " + out.string() + " > " +
                            (out.string() + ".txt"));
  REQUIRE(rc == 0);
  const std::string report = read_text(out.string() + ".txt");
  INFO(report);
  CHECK(report.find("nan") == std::string::npos);
  CHECK_THAT(report, Contains("n/a ("));  // at least one number is missing here, with its reason
  const auto j = read_json(out / "precision.json");
  CHECK(j["methods"]["verlet"]["order_levels"]["arrival"].get<int>() <= 2);
}

TEST_CASE("run --error-estimate: the step-doubling estimate matches the true arrival-time error within a factor 2") {
  const fs::path out = fs::temp_directory_path() / "gp_test_error_estimate";
  fs::remove_all(out);
  const std::vector<std::string> ov = {"column.grains=600", "run.until_depth=500", "analysis.fit_to=400"};
  std::string sets;
  for (const auto& o : ov) sets += " --set " + o;
  REQUIRE(run_binary("run" + sets + " --error-estimate --quiet --out " + out.string()) == 0);
  const auto j = read_json(out / "summary.json");
  REQUIRE(j.contains("error_estimate"));
  const auto& ee = j["error_estimate"];
  CHECK_THAT(ee["method"].get<std::string>(), Contains("dt/2"));
  REQUIRE(ee["depths"].size() == 2);  // 100 and 300 (1000 and 3000 are beyond the run)
  // True error: against Yoshida4 at dt/8, sampled on the main run's step grid.
  const double dt = j["dt"].get<double>();
  auto ref_ov = ov;
  ref_ov.push_back("integrator.method=yoshida4");
  ref_ov.push_back(fmt::format("integrator.dt={:.17g}", dt / 8));
  Simulation ref(test::scene_with(ref_ov));
  ArrivalProbes probes(ref.model(), {100, 300}, 8, dt);
  ref.set_step_observer([&](const ColumnState& s) { probes.observe(s); });
  REQUIRE(test::run_to_end(ref) == "");
  const auto t_ref = probes.peak_times();
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& row = ee["depths"][k];
    const double truth = std::fabs(row["t"].get<double>() - t_ref[k]), estimate = row["error"].get<double>();
    INFO("depth " << row["depth"] << ": estimated " << estimate << ", true " << truth);
    CHECK(estimate == Approx(truth).epsilon(0.5));
  }
  // The human summary puts error and cost on one line.
  const std::string human = human_summary(j);
  bool one_line = false;
  std::istringstream lines(human);
  for (std::string l; std::getline(lines, l);)
    if (l.find("accuracy:") != std::string::npos && l.find("| cost:") != std::string::npos &&
        l.find("arrival times ±") != std::string::npos)
      one_line = true;
  CHECK(one_line);
}
