#include <catch2/catch.hpp>

#include <fstream>
#include <set>

#include "helpers.hpp"
#include "scene/scene.hpp"

using namespace gp;
using Catch::Matchers::Contains;

namespace {
std::string error_of(const std::string& text, std::vector<std::string> overrides = {}) {
  try {
    parse_scene(text, "bad.toml", overrides);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("The embedded default scene is the paper's 1D Hertz column") {
  Scene s = parse_scene(default_scene_text(), "<default>");
  CHECK(s.column.dimension == 1);
  CHECK(s.column.grains == 10000);
  CHECK(s.physics.n == 2.5);
  CHECK(s.physics.a == 1e4);
  CHECK(s.impulse.velocity == 0.01);
  CHECK(s.run.until_depth == 9000);
  CHECK_FALSE(s.integrator.dt.has_value());
}

TEST_CASE("Command-line overrides set every documented key type") {
  Scene s = test::scene_with({"column.dimension=2", "column.width=6", "column.grains=900", "physics.n=6", "physics.a=1e8",
                              "impulse.velocity=0.3", "integrator.method=gear3", "integrator.dt=5e-4", "run.until_depth=800",
                              "run.max_time=50", "analysis.fit_from=50", "analysis.fit_to=700", "physics.g=0.02",
                              "physics.mass=2"});
  CHECK(s.column.dimension == 2);
  CHECK(s.column.width == 6);
  CHECK(s.physics.n == 6);
  CHECK(s.integrator.method == Method::Gear3);
  CHECK(*s.integrator.dt == 5e-4);
  CHECK(s.physics.mass == 2);
  Scene a = test::scene_with({"integrator.dt=auto"});
  CHECK_FALSE(a.integrator.dt.has_value());
}

TEST_CASE("Bad scenes are rejected with the file, the key and the reason") {
  const std::string base = default_scene_text();
  CHECK_THAT(error_of(base + "\n[physics2]\nn = 3\n"), Contains("bad.toml") && Contains("physics2.n") && Contains("unknown key"));
  CHECK_THAT(error_of("[physics]\nexponent = 3\n"), Contains("physics.exponent") && Contains("unknown key"));
  CHECK_THAT(error_of("[column]\ngrians = 10\n"), Contains("did you mean 'column.grains'"));
  CHECK_THAT(error_of("[physics]\nn = \"three\"\n"), Contains("physics.n") && Contains("must be a number"));
  CHECK_THAT(error_of("[physics]\nn = 1.5\n"), Contains("physics.n") && Contains("[2, 64]"));
  CHECK_THAT(error_of("[physics]\na = 0\n"), Contains("physics.a") && Contains("> 0"));
  CHECK_THAT(error_of("[column]\ndimension = 2\nwidth = 2\ngrains = 100\n[run]\nuntil_depth = 50\n[analysis]\nfit_to = 40\n"),
             Contains("column.width") && Contains("≥ 3"));
  CHECK_THAT(error_of("[physics]\na = 1\n"), Contains("physics.a") && Contains("r_c/2"));
  CHECK_THAT(error_of("[impulse]\nvelocity = 0\n"), Contains("impulse.velocity"));
  CHECK_THAT(error_of("[integrator]\nmethod = \"rk4\"\n"), Contains("integrator.method") && Contains("verlet|gear3"));
  CHECK_THAT(error_of("[integrator]\ndt = \"fast\"\n"), Contains("integrator.dt"));
  CHECK_THAT(error_of("[integrator]\ndt = -1\n"), Contains("integrator.dt"));
  CHECK_THAT(error_of("[run]\nuntil_depth = 20000\n"), Contains("run.until_depth") && Contains("deeper than the column"));
  CHECK_THAT(error_of("[column]\ngrains = 10.5\n"), Contains("column.grains") && Contains("integer"));
  CHECK_THAT(error_of("[column\ngrains = 10\n"), Contains("bad.toml:1") && Contains("malformed TOML"));
  CHECK_THAT(error_of(base, {"physics.q=3"}), Contains("--set physics.q=3") && Contains("unknown key"));
  CHECK_THAT(error_of(base, {"physics.n=1"}), Contains("--set physics.n=1") && Contains("physics.n"));
  CHECK_THAT(error_of(base, {"defects.void_fraction=0.05"}), Contains("defects.void_fraction") && Contains("1D chain holds no voids"));
}

TEST_CASE("Every shipped scene in assets/scenes parses") {
  for (const char* name : {"1d_hertz_weak", "1d_hertz_strong", "1d_n6_weak", "1d_n6_strong", "2d_hertz_weak",
                           "2d_hertz_strong", "2d_n6_weak", "2d_n6_strong", "2d_hertz_voids", "2d_hertz_mass_defects",
                           "1d_hertz_mass_defects"}) {
    INFO(name);
    CHECK_NOTHROW(load_scene(std::string(GP_SOURCE_DIR "/assets/scenes/") + name + ".toml"));
  }
}

TEST_CASE("An unreadable scene file is named in the error") {
  try {
    load_scene("/nonexistent/scene.toml");
    FAIL("no error");
  } catch (const SceneError& e) {
    CHECK_THAT(std::string(e.what()), Contains("/nonexistent/scene.toml") && Contains("cannot read"));
  }
}

TEST_CASE("scene_to_toml round-trips a scene") {
  Scene s = test::scene_with({"column.dimension=2", "column.grains=900", "run.until_depth=800", "analysis.fit_to=700",
                              "impulse.velocity=0.25", "integrator.dt=7e-4"});
  Scene t = parse_scene(scene_to_toml(s), "roundtrip");
  CHECK(t.column.dimension == 2);
  CHECK(t.impulse.velocity == 0.25);
  CHECK(*t.integrator.dt == 7e-4);
  CHECK(scene_to_toml(t) == scene_to_toml(s));
}

TEST_CASE("Every colouring of the one table is a render.colour value that survives the scene TOML, and nothing else is") {
  std::set<std::string> keys, labels;
  for (const auto& c : kColourings) {
    INFO(c.key);
    keys.insert(c.key), labels.insert(c.panel_label);
    const Scene s = parse_scene(default_scene_text(), "<test>", {std::string("render.colour=\"") + c.key + "\""});
    CHECK(s.render.colour == c.mode);
    CHECK(parse_scene(scene_to_toml(s), "<round trip>").render.colour == c.mode);
    CHECK(std::string(colouring_name(c.mode)) == c.key);
  }
  CHECK(keys.size() == kColouringCount);    // no two rows share a key
  CHECK(labels.size() == kColouringCount);  // or a panel label
  CHECK_THROWS_WITH(parse_scene(default_scene_text(), "<test>", {"render.colour=\"pressure\""}),
                    Contains("render.colour"));
  // The kinetic colouring needs no contact forces, the force colourings do: snapshots pay only for what is drawn.
  CHECK_FALSE(colouring_info(Colouring::Kinetic).needs_forces);
  CHECK(colouring_info(Colouring::ForceTotal).needs_forces);
  CHECK(colouring_info(Colouring::ForceDynamic).needs_forces);
}

TEST_CASE("The scene key registry is the one source of defaults and of a scene's TOML: each default is Scene{}'s, every key is written once and reads back") {
  const Scene defaults;
  const std::string default_toml = scene_to_toml(defaults);
  std::set<std::string> seen;
  for (const auto& k : scene_keys()) {
    INFO(k.key);
    CHECK(seen.insert(k.key).second);  // declared once
    // The listed default, given back as a --set, changes nothing.
    CHECK(scene_to_toml(parse_scene("", "<empty>", {k.key + "=" + k.default_value})) == default_toml);
    // It is written exactly once, under its table.
    const auto dot = k.key.find('.');
    const std::string line = "\n" + k.key.substr(dot + 1) + " = " + k.default_value + "\n";
    CHECK(default_toml.find(line) != std::string::npos);
    CHECK(default_toml.find("[" + k.key.substr(0, dot) + "]") != std::string::npos);
  }
  CHECK(scene_to_toml(parse_scene("", "<empty>")) == default_toml);
  // The embedded default scene is Scene{} written out short.
  CHECK(scene_to_toml(parse_scene(default_scene_text(), "<default>")) == default_toml);
  // A scene far from the defaults survives the round trip through its TOML (with and without the docs).
  const Scene far = parse_scene(default_scene_text(), "<far>",
                                {"column.dimension=2", "column.width=12", "physics.n=3", "physics.a=3.5e5", "impulse.velocity=0.3",
                                 "integrator.method=\"gear3\"", "integrator.dt=0.0125", "integrator.gear_start=\"zero\"",
                                 "run.until_depth=777.5", "run.active_region=false", "run.threads=3",
                                 "analysis.spectra_depths=[10, 20.5]", "render.movie=\"a \\\"quoted\\\" name.mp4\"",
                                 "render.size=[640, 480]", "render.colour=\"force_dynamic\"", "render.x264_preset=\"slow\"",
                                 "defects.seed=123456789012", "defects.mass_fraction=0.25", "defects.mass_ratio=0.1"});
  const std::string far_toml = scene_to_toml(far);
  CHECK(far_toml != default_toml);
  CHECK(scene_to_toml(parse_scene(far_toml, "<round trip>")) == far_toml);
  CHECK(scene_to_toml(parse_scene(scene_to_toml(far, true), "<documented>")) == far_toml);
  CHECK_THAT(far_toml, Contains("seed = 123456789012\n"));
  CHECK_THAT(far_toml, Contains("dt = 0.0125\n"));
  CHECK_THAT(far_toml, Contains("until_depth = 777.5\n"));
}
