#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <hdf5.h>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {
int run_binary(const std::string& args) { return std::system((std::string(GP_BINARY) + " " + args).c_str()); }
nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}
bool h5_has(hid_t f, const char* path) { return H5Lexists(f, path, H5P_DEFAULT) > 0; }
}  // namespace

TEST_CASE("grainpulse run writes run.h5 in the H5MD layout and a complete summary.json") {
  fs::path out = fs::temp_directory_path() / "gp_test_outputs";
  fs::remove_all(out);
  int rc = run_binary("run --set column.grains=1200 --set run.until_depth=1150 --set analysis.fit_to=800 --quiet --out " +
                      out.string());
  REQUIRE(rc == 0);
  auto j = read_json(out / "summary.json");
  for (const char* k : {"grains", "steps", "dt", "integrator", "wall_s", "grain_steps_per_s", "energy_drift_rel", "slope",
                        "slope_err", "slope_predicted", "status", "c_table"})
    CHECK(j.contains(k));
  CHECK(j["status"] == "completed");
  CHECK(j["c_table"].size() == 3);  // depths 100, 300, 1000
  CHECK(j["c_table"][0]["depth"] == 100);
  REQUIRE(fs::exists(out / "run.h5"));
  CHECK_FALSE(fs::exists(out / ".run.h5.tmp"));
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  hid_t f = H5Fopen((out / "run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  for (const char* p : {"/h5md", "/h5md/creator", "/particles/column/box", "/particles/column/ground_state/position",
                        "/observables/ground_state/overlap", "/observables/pulse_front/depth/step",
                        "/observables/pulse_front/depth/time", "/observables/pulse_front/depth/value",
                        "/observables/energy/total/value", "/observables/c_of_z/c", "/observables/c_of_z/c0", "/parameters"})
    CHECK(h5_has(f, p));
  CHECK(H5Aexists_by_name(f, "/parameters", "scene", H5P_DEFAULT) > 0);
  // No snapshots unless the scene asks for them.
  CHECK_FALSE(h5_has(f, "/particles/column/position"));
  H5Fclose(f);
}

// The case of issue 20: two kinetic-energy profiles of a 1e5-grain column make a summary of
// megabytes. It is stored whole in run.h5 as a dataset (/parameters/summary), not an attribute:
// attributes live in the object header, whose size HDF5 caps.
TEST_CASE("A summary of megabytes (two kinetic-energy profiles of a 1e5-grain column) is stored whole in run.h5 as a dataset, beside a summary.json that says the same") {
  fs::path out = fs::temp_directory_path() / "gp_test_outputs_big_summary";
  fs::remove_all(out);
  int rc = run_binary("run --set column.grains=100000 --set run.until_depth=3000 --set analysis.fit_to=2400 "
                      "--set 'analysis.ke_profile_times=[10, 50]' --quiet --out " + out.string());
  REQUIRE(rc == 0);
  std::ifstream in(out / "summary.json");
  const std::string summary((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  REQUIRE(summary.size() > 1000000);
  const auto j = nlohmann::json::parse(summary);
  CHECK(j["ke_profiles"].size() == 2);
  CHECK(j["output_errors"].empty());
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  hid_t f = H5Fopen((out / "run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  CHECK(H5Aexists_by_name(f, "/parameters", "summary", H5P_DEFAULT) == 0);
  hid_t d = H5Dopen2(f, "/parameters/summary", H5P_DEFAULT);
  REQUIRE(d >= 0);
  hid_t type = H5Dget_type(d);
  std::string stored(H5Tget_size(type), '\0');
  H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, stored.data());
  H5Tclose(type);
  H5Dclose(d);
  H5Fclose(f);
  stored.resize(stored.find('\0') == std::string::npos ? stored.size() : stored.find('\0'));
  CHECK(nlohmann::json::parse(stored) == j);
}

TEST_CASE("A bad scene stops before simulating with a non-zero exit and writes nothing") {
  fs::path out = fs::temp_directory_path() / "gp_test_badscene";
  fs::remove_all(out);
  int rc = run_binary("run --set physics.n=1 --quiet --out " + out.string() + " 2>/dev/null");
  CHECK(rc != 0);
  CHECK_FALSE(fs::exists(out / "run.h5"));
  CHECK_FALSE(fs::exists(out / "summary.json"));
}

TEST_CASE("A time step beyond the stability limit is refused with the cause named") {
  fs::path out = fs::temp_directory_path() / "gp_test_baddt";
  fs::remove_all(out);
  fs::path err = fs::temp_directory_path() / "gp_test_baddt.err";
  int rc = run_binary("run --set integrator.dt=0.05 --quiet --out " + out.string() + " 2> " + err.string());
  CHECK(rc != 0);
  std::ifstream in(err);
  std::string msg((std::istreambuf_iterator<char>(in)), {});
  CHECK_THAT(msg, Catch::Matchers::Contains("stability limit"));
}
