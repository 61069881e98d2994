#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

TEST_CASE("grainpulse figures --quick writes Figs. 1–11 as PNG and figures.json with every headline key") {
  const fs::path out = fs::temp_directory_path() / "gp_test_figures_quick";
  fs::remove_all(out);
  const int rc = std::system((std::string(GP_BINARY) + " figures --quick --quiet --out " + out.string()).c_str());
  REQUIRE(rc == 0);
  std::ifstream in(out / "figures.json");
  const auto j = nlohmann::json::parse(in);
  for (const char* k : {"slope_1d_n2.5", "slope_1d_n6", "slope_2d_n2.5", "slope_2d_n6"}) {
    INFO(k);
    REQUIRE(j[k].is_object());
    for (const char* f : {"measured", "err", "predicted"}) CHECK(j[k][f].is_number());
    CHECK(std::abs(j[k]["measured"].get<double>() - j[k]["predicted"].get<double>()) < 0.03);
  }
  const auto& vp = j["void_prefactor"];
  CHECK(vp["eps"].size() == vp["prefactor"].size());
  CHECK(vp["eps"].size() >= 5);
  for (const char* f : {"slope", "intercept", "r2"}) CHECK(vp["linear_fit"][f].is_number());
  CHECK(j["mass_collapse"]["spread_rel"].is_number());
  const auto& xi = j["xi_fit"];
  CHECK(xi["b0"].is_number());
  CHECK(xi["b"].size() == 3);
  CHECK(xi["d"].size() == 3);
  CHECK(xi["alpha"].size() == 2);
  CHECK(xi["beta"].size() == 2);
  CHECK(xi["paper"]["b"].size() == 3);
  CHECK(xi["a"].get<double>() == 3.6e5);
  CHECK_FALSE(j.contains("errors"));
  std::set<int> figures_drawn;
  for (const auto& e : fs::directory_iterator(out)) {
    if (e.path().extension() != ".png") continue;
    const std::string name = e.path().filename().string();  // figN_….png
    if (name.rfind("fig", 0) == 0) figures_drawn.insert(std::atoi(name.c_str() + 3));
    std::ifstream f(e.path(), std::ios::binary);
    char sig[8] = {};
    f.read(sig, 8);
    CHECK(std::string(sig + 1, 3) == "PNG");
    CHECK(fs::file_size(e.path()) > 10000);
  }
  CHECK(figures_drawn == std::set<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11});
  for (const auto& e : fs::directory_iterator(out)) CHECK(e.path().extension() != ".tmp");
}
