// [[inclusion]] and [[sensor]]: declared once, parsed, written back, and refused by key with the entry named.
#include <catch2/catch.hpp>

#include "builder/defects.hpp"
#include "scene/scene.hpp"

using namespace gp;
using Catch::Matchers::Contains;

namespace {

const char* kTwo = R"(
[column]
dimension = 2
grains = 200
width = 8

[[inclusion]]
depth = 40
radius = 2
mass_ratio = 3

[[inclusion]]
depth = 120
x = 1.5
void = true

[[sensor]]
depth = 10
width = 3
)";

// The SceneError's message of parsing (or, with build, also building) the scene; "" when it is accepted.
std::string refusal(const std::string& text, std::vector<std::string> overrides = {}, bool build = false) {
  try {
    const Scene s = parse_scene(text, "scene.toml", overrides);
    if (build) build_defective_column(s);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

std::string error_of(const std::string& text, std::vector<std::string> overrides = {}) { return refusal(text, overrides); }
std::string build_error_of(const std::string& text) { return refusal(text, {}, true); }

}  // namespace

TEST_CASE("[[inclusion]] and [[sensor]] entries are read into the scene in file order, with the defaults for keys left out") {
  const Scene s = parse_scene(kTwo, "scene.toml");
  REQUIRE(s.inclusions.size() == 2);
  CHECK(s.inclusions[0].depth == 40);
  CHECK(s.inclusions[0].radius == 2);
  CHECK(s.inclusions[0].mass_ratio == 3);
  CHECK_FALSE(s.inclusions[0].x.has_value());  // "middle"
  CHECK(s.inclusions[1].is_void);
  CHECK(*s.inclusions[1].x == 1.5);
  CHECK(s.inclusions[1].mass_ratio == 1);
  REQUIRE(s.sensors.size() == 1);
  CHECK(s.sensors[0].depth == 10);
  CHECK(s.sensors[0].width == 3);
}

TEST_CASE("A scene's lists survive the round trip through its canonical TOML, with and without the docs") {
  const Scene s = parse_scene(kTwo, "scene.toml");
  const std::string toml = scene_to_toml(s);
  CHECK_THAT(toml, Contains("[[inclusion]]\ndepth = 40\nradius = 2\nx = \"middle\""));
  CHECK_THAT(toml, Contains("[[sensor]]\ndepth = 10\n"));
  CHECK(scene_to_toml(parse_scene(toml, "back.toml")) == toml);
  CHECK(scene_to_toml(parse_scene(scene_to_toml(s, true), "documented.toml")) == toml);
  // A scene without lists writes none, and its documented form shows each list's keys commented out.
  const Scene plain = parse_scene(default_scene_text(), "<default>");
  CHECK(scene_to_toml(plain).find("[[") == std::string::npos);
  CHECK_THAT(scene_to_toml(plain, true), Contains("# [[inclusion]]\n# depth = 0"));
  CHECK(parse_scene(scene_to_toml(plain, true), "d").inclusions.empty());
}

TEST_CASE("Every list key is listed once for `grainpulse keys`, as list[].key") {
  std::vector<std::string> keys;
  for (const auto& k : scene_list_keys()) keys.push_back(k.key);
  for (const char* k : {"inclusion[].depth", "inclusion[].radius", "inclusion[].x", "inclusion[].y", "inclusion[].mass_ratio",
                        "inclusion[].stiffness_ratio", "inclusion[].void", "sensor[].depth", "sensor[].x", "sensor[].y",
                        "sensor[].width"})
    CHECK(std::count(keys.begin(), keys.end(), k) == 1);
}

TEST_CASE("A --set of list[i].key changes entry i (from 1) and i = count + 1 adds an entry, and other indices are refused by key") {
  const Scene s = parse_scene(kTwo, "scene.toml", {"inclusion[2].depth=150", "inclusion[3].depth=180", "sensor[1].x=2"});
  REQUIRE(s.inclusions.size() == 3);
  CHECK(s.inclusions[1].depth == 150);
  CHECK(s.inclusions[2].depth == 180);
  CHECK(*s.sensors[0].x == 2);
  CHECK_THAT(error_of(kTwo, {"inclusion[5].depth=100"}), Contains("key 'inclusion[5].depth'") && Contains("from 1 to 3"));
  CHECK_THAT(error_of(kTwo, {"inclusion[0].depth=100"}), Contains("from 1 to 3"));
  CHECK_THAT(error_of(kTwo, {"inclusions[1].depth=100"}), Contains("unknown list 'inclusions'"));
}

TEST_CASE("Bad inclusion and sensor entries are refused naming the file, the entry and the key") {
  const std::string base = "[column]\ndimension = 1\ngrains = 500\n";
  CHECK_THAT(error_of(base + "[[inclusion]]\ndepth = 100\n[[inclusion]]\ndepht = 3\n"),
             Contains("scene.toml:7: key 'inclusion[2].depht': unknown key (did you mean 'depth'?)"));
  CHECK_THAT(error_of(base + "[[inclusion]]\ndepth = 100\n[[inclusion]]\ndepth = 4\nradius = 2\n"),
             Contains("key 'inclusion[2].depth'") && Contains("touches the surface rows"));
  CHECK_THAT(error_of(base + "[[inclusion]]\ndepth = 495\nradius = 5\n"),
             Contains("key 'inclusion[1].depth'") && Contains("below the column's deepest free grain"));
  CHECK_THAT(error_of(base + "[[inclusion]]\ndepth = 100\nmass_ratio = -1\n"), Contains("key 'inclusion[1].mass_ratio'"));
  CHECK_THAT(error_of(base + "[[inclusion]]\ndepth = 100\nvoid = true\n"),
             Contains("key 'inclusion[1].void'") && Contains("holds no cavity"));
  CHECK_THAT(error_of(base + "[[inclusion]]\ndepth = 100\nstiffness_ratio = 2\n"),
             Contains("key 'inclusion[1].stiffness_ratio'") && Contains("per-contact prefactors"));
  CHECK_THAT(error_of(base + "[[inclusion]]\ndepth = 100.5\n"), Contains("whole number"));
  CHECK_THAT(error_of("inclusion = 3\n" + base), Contains("key 'inclusion'") && Contains("[[inclusion]]"));
  CHECK_THAT(error_of(base + "[[sensor]]\ndepth = 500\n"), Contains("key 'sensor[1].depth'"));
  CHECK_THAT(error_of("[column]\ndimension = 2\ngrains = 100\nwidth = 8\n[[sensor]]\nwidth = 9\n"),
             Contains("key 'sensor[1].width'"));
  CHECK_THAT(error_of("[column]\ndimension = 2\ngrains = 100\nwidth = 8\n[[inclusion]]\ndepth = 50\nx = 8\n"),
             Contains("key 'inclusion[1].x'") && Contains("outside the column"));
}

TEST_CASE("Overlapping or touching inclusions are refused by the builder, naming the later one and the one it meets") {
  const std::string base = "[column]\ndimension = 1\ngrains = 500\n";
  CHECK_THAT(build_error_of(base + "[[inclusion]]\ndepth = 100\nradius = 5\n[[inclusion]]\ndepth = 108\nradius = 3\n"),
             Contains("scene.toml: key 'inclusion[2].depth': overlaps inclusion[1]"));
  CHECK_THAT(build_error_of(base + "[[inclusion]]\ndepth = 100\n[[inclusion]]\ndepth = 101\n"),
             Contains("key 'inclusion[2].depth': touches inclusion[1]"));
  CHECK(build_error_of(base + "[[inclusion]]\ndepth = 100\n[[inclusion]]\ndepth = 102\n").empty());  // one grain between
  // In 2D the disk's own rows decide: rows are √3/2 − δ apart, so radius 7 reaches 8 rows up (8 × 0.866 = 6.93 ≤ 7):
  // from depth 10 into depth 2, one of the top 3, though depth − radius = 3 passed the scene's check.
  CHECK_THAT(build_error_of("[column]\ndimension = 2\ngrains = 100\nwidth = 8\n[[inclusion]]\ndepth = 10\nradius = 7\n"),
             Contains("key 'inclusion[1].depth'") && Contains("into the top 3 rows"));
}
