#include <catch2/catch.hpp>

#include "colour_map.hpp"

using namespace gp::render;

namespace {
bool near(Rgba c, int r, int g, int b, int tol = 1) {
  return std::abs(c.r - r) <= tol && std::abs(c.g - g) <= tol && std::abs(c.b - b) <= tol;
}
}  // namespace

TEST_CASE("viridis and inferno reproduce matplotlib's published colours", "[colour]") {
  // matplotlib: viridis(0) = #440154, viridis(0.5) ≈ #21918c, viridis(1) = #fde725.
  CHECK(near(sample(ColourMapId::Viridis, 0.0), 0x44, 0x01, 0x54));
  CHECK(near(sample(ColourMapId::Viridis, 0.5), 0x21, 0x91, 0x8c));
  CHECK(near(sample(ColourMapId::Viridis, 1.0), 0xfd, 0xe7, 0x25));
  // inferno(0) = #000004, inferno(0.5) ≈ #bc3754, inferno(1) = #fcffa4.
  CHECK(near(sample(ColourMapId::Inferno, 0.0), 0x00, 0x00, 0x04));
  CHECK(near(sample(ColourMapId::Inferno, 0.5), 0xbc, 0x37, 0x54));
  CHECK(near(sample(ColourMapId::Inferno, 1.0), 0xfc, 0xff, 0xa4));
}

TEST_CASE("colour maps clamp out-of-range and NaN inputs", "[colour]") {
  CHECK(sample(ColourMapId::Viridis, -3) == sample(ColourMapId::Viridis, 0));
  CHECK(sample(ColourMapId::Viridis, 7) == sample(ColourMapId::Viridis, 1));
  CHECK(sample(ColourMapId::Viridis, std::nan("")) == sample(ColourMapId::Viridis, 0));
  CHECK(sample(ColourMapId::Inferno, 0.3, 77).a == 77);
}

TEST_CASE("the diverging map is dark at zero and warm for compression, cool for unloading", "[colour]") {
  const Rgba zero = sample(ColourMapId::Diverging, 0.5);
  CHECK(zero.r + zero.g + zero.b < 3 * 80);
  const Rgba comp = sample(ColourMapId::Diverging, 0.9), unload = sample(ColourMapId::Diverging, 0.1);
  CHECK(comp.r > comp.b);
  CHECK(unload.b > unload.r);
}
