// The column-kind registry (kinds/column_kind.hpp): one entry per column.dimension,
// the scene key reads its range and docs from it, and each kind's closed forms agree
// with physics.md written out again here.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "kinds/column_kind.hpp"
#include "scene/scene.hpp"

using namespace gp;
using Catch::Matchers::Contains;

TEST_CASE("Every column kind is registered once, in dimension order, and an unknown dimension is refused by name") {
  std::set<int> seen;
  int last = 0;
  for (const ColumnKind* k : column_kinds()) {
    CHECK(seen.insert(k->dimension).second);
    CHECK(k->dimension > last);
    last = k->dimension;
    CHECK(&column_kind(k->dimension) == k);
    CHECK(k->overlap_for_load);
    CHECK(k->max_load);
    CHECK(k->plane_wave_stiffness);
    CHECK(k->grains_per_layer);
    CHECK(k->build_pristine);
    // A kind without a defect builder must refuse defects by name (checked for 3D in test_column_3d.cpp).
  }
  CHECK_THROWS_WITH(column_kind(last + 1), Contains("no kind of column") && Contains(known_dimensions()));
  // The scene key's docs list every kind by name.
  const std::string docs = scene_to_toml(Scene{}, true);
  for (const ColumnKind* k : column_kinds()) CHECK_THAT(docs, Contains(std::to_string(k->dimension) + ": " + k->name));
}

TEST_CASE("The 2D lattice carries at most the peak of two bonds' vertical capacity, found here by a fine scan") {
  const ContactLaw law{2.5, 1e4};
  const ColumnKind& k2 = column_kind(2);
  // 2 a n δ^(n−1) cos θ, sin θ = (1/2)/(1 − δ), scanned over δ ∈ (0, 1/2).
  double peak = 0;
  for (int i = 1; i < 200000; ++i) {
    const double d = 0.5 * i / 200000.0, s = 0.5 / (1 - d);
    peak = std::max(peak, 2 * law.a * law.n * std::pow(d, law.n - 1) * std::sqrt(1 - s * s));
  }
  CHECK(k2.max_load(law) == Approx(peak).epsilon(1e-8));
  CHECK(std::isinf(column_kind(1).max_load(law)));
  // Below the peak the overlap carries the load: 2 a n δ^(n−1) cos θ = load.
  const double load = 0.3 * peak, d = k2.overlap_for_load(law, load), s = 0.5 / (1 - d);
  CHECK(2 * law.a * law.n * std::pow(d, law.n - 1) * std::sqrt(1 - s * s) == Approx(load).epsilon(1e-13));
}

TEST_CASE("A scene loaded beyond the lattice's peak capacity is refused as having no ground state") {
  Scene s;
  s.column.dimension = 2;
  s.column.grains = 2000;
  s.physics.a = 1.0;  // far too soft: the bottom row would carry more than its bonds can
  const std::string toml = scene_to_toml(s);
  CHECK_THROWS_WITH(parse_scene(toml, "soft.toml"), Contains("physics.a") && Contains("inf") && Contains("no ground state"));
}

// catch_discover_tests cuts a test name at ';' and ctest then runs nothing under that name while
// reporting it passed: three such tests once went unrun. Every name must survive the cut.
#include <filesystem>
#include <fstream>
#include <regex>

TEST_CASE("Every test case name survives ctest's list splitting (no semicolon), so each one runs") {
  const std::regex name(R"re(TEST_CASE\s*\(\s*"((?:[^"\\]|\\.)*)")re");
  int files = 0, cases = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::filesystem::path(GP_SOURCE_DIR) / "tests")) {
    if (e.path().extension() != ".cpp") continue;
    std::ifstream in(e.path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ++files;
    for (std::sregex_iterator it(text.begin(), text.end(), name), end; it != end; ++it) {
      ++cases;
      INFO(e.path().string() << ": " << (*it)[1].str());
      CHECK((*it)[1].str().find(';') == std::string::npos);
    }
  }
  CHECK(files > 20);
  CHECK(cases > 200);
}
