// The render.colour_range key: its three forms and the errors that name it.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace {
gp::Scene with(const std::vector<std::string>& overrides) {
  return gp::parse_scene("[column]\ndimension = 2\ngrains = 200\nwidth = 8\n", "cr.toml", overrides);
}
}  // namespace

TEST_CASE("render.colour_range is \"run\" unless set, so a movie's frames share one scale", "[colour_range]") {
  CHECK(with({}).render.colour_range.kind == gp::ColourRangeKind::Run);
  CHECK(with({"render.colour_range=\"frame\""}).render.colour_range.kind == gp::ColourRangeKind::Frame);
  const gp::ColourRange fixed = with({"render.colour_range=[1e-9, 1e-3]"}).render.colour_range;
  CHECK(fixed.kind == gp::ColourRangeKind::Fixed);
  CHECK(fixed.lo == 1e-9);
  CHECK(fixed.hi == 1e-3);
}

TEST_CASE("render.colour_range survives the scene's round trip through TOML", "[colour_range]") {
  for (const char* value : {"\"frame\"", "\"run\"", "[2e-09, 0.001]"}) {
    const gp::Scene s = with({std::string("render.colour_range=") + value});
    const gp::Scene back = gp::parse_scene(gp::scene_to_toml(s), "back.toml");
    CHECK(back.render.colour_range.kind == s.render.colour_range.kind);
    CHECK(back.render.colour_range.lo == s.render.colour_range.lo);
    CHECK(back.render.colour_range.hi == s.render.colour_range.hi);
  }
}

TEST_CASE("bad render.colour_range values are refused with the key and the reason", "[colour_range]") {
  using Catch::Contains;
  auto error_of = [](const std::string& set) {
    try {
      with({set});
    } catch (const gp::SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string key = "key 'render.colour_range'";
  CHECK_THAT(error_of("render.colour_range=[1e-3, 1e-9]"), Contains(key) && Contains("lo < hi"));
  CHECK_THAT(error_of("render.colour_range=[1e-3, 1e-3]"), Contains(key) && Contains("lo < hi"));
  CHECK_THAT(error_of("render.colour_range=[0, 1e-3]"), Contains(key) && Contains("log scale") && Contains("> 0"));
  CHECK_THAT(error_of("render.colour_range=[-1, 1e-3]"), Contains(key) && Contains("log scale"));
  CHECK_THAT(error_of("render.colour_range=\"movie\""), Contains(key) && Contains("\"run\", \"frame\" or [lo, hi]"));
  CHECK_THAT(error_of("render.colour_range=3"), Contains(key) && Contains("[lo, hi]") && Contains("integer"));
  CHECK_THAT(error_of("render.colour_range=[1, 2, 3]"), Contains(key) && Contains("must be [lo, hi]"));
  CHECK_THAT(error_of("render.colour_range=[\"a\", 2]"), Contains(key) && Contains("number"));
  CHECK_THAT(error_of("render.colour_range=[0, 1e-3]"), Contains("cr.toml") || Contains("--set"));
}

TEST_CASE("a fixed force range must be one the force scales can show", "[colour_range]") {
  CHECK_NOTHROW(with({"render.colour=\"force_total\"", "render.colour_range=[0, 2.5]"}));
  CHECK_THROWS_WITH(with({"render.colour=\"force_total\"", "render.colour_range=[1, 2.5]"}),
                    Catch::Contains("render.colour_range") && Catch::Contains("[0, hi]"));
  CHECK_NOTHROW(with({"render.colour=\"force_dynamic\"", "render.colour_range=[-0.5, 0.5]"}));
  CHECK_THROWS_WITH(with({"render.colour=\"force_dynamic\"", "render.colour_range=[-0.2, 0.5]"}),
                    Catch::Contains("render.colour_range") && Catch::Contains("[-hi, hi]"));
}
