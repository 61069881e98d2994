#include <catch2/catch.hpp>

#include "text.hpp"

using namespace gp::render;

namespace {
std::size_t triangles(const std::string& s) {
  std::vector<Vec2> tris;
  text_triangles({{0, 0}, s, {}, 2}, tris);
  return tris.size();
}
}  // namespace

TEST_CASE("text keeps every glyph stroke, however many quads a label needs", "[text]") {
  // Regression: a short buffer silently dropped the last strokes of "8000".
  CHECK(triangles("8000") == triangles("8") + 3 * triangles("0"));
  CHECK(triangles("8888888888") == 10 * triangles("8"));
}

TEST_CASE("text width grows with the string and the scale, and alignment moves the anchor", "[text]") {
  CHECK(text_width("00", 1) > text_width("0", 1));
  CHECK(text_width("abc", 3) == Approx(3 * text_width("abc", 1)));
  std::vector<Vec2> left, right;
  text_triangles({{100, 0}, "abc", {}, 1, Align::Left}, left);
  text_triangles({{100, 0}, "abc", {}, 1, Align::Right}, right);
  float max_left = 0, max_right = 0;
  for (auto p : left) max_left = std::max(max_left, p.x);
  for (auto p : right) max_right = std::max(max_right, p.x);
  CHECK(max_left > 100);
  CHECK(max_right <= 100.01f);
  CHECK(fit_text({"a long caption", "short"}, text_width("short", 1) + 1, 1) == "short");
  CHECK(fit_text({"a long caption"}, 3, 1).empty());
}
