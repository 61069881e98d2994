#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "camera.hpp"
#include "scales.hpp"

using namespace gp::render;

TEST_CASE("log scale maps decades linearly and zero energy to the bottom", "[scales]") {
  const ColourScale s{ScaleKind::Log10, -6, -2};
  CHECK(s.to_t(1e-4) == Approx(0.5));
  CHECK(s.to_t(1e-6) == Approx(0.0));
  CHECK(s.to_t(1e-2) == Approx(1.0));
  CHECK(s.to_t(0.0) == 0.0);
  CHECK(s.to_t(1.0) == 1.0);
  const auto ticks = s.ticks(10);
  REQUIRE(ticks.size() == 5);
  CHECK(ticks.front().label == "1e-6");
  CHECK(ticks.back().label == "1e-2");
}

TEST_CASE("symmetric scale puts zero in the middle with signed tick labels", "[scales]") {
  const ColourScale s{ScaleKind::Symmetric, 0, 2.0};
  CHECK(s.to_t(0) == Approx(0.5));
  CHECK(s.to_t(-2) == Approx(0.0));
  CHECK(s.to_t(1) == Approx(0.75));
  bool has_zero = false, has_plus = false;
  for (const auto& t : s.ticks(5)) {
    has_zero |= t.label == "0";
    has_plus |= t.label == "+1" || t.label == "+2";
  }
  CHECK(has_zero);
  CHECK(has_plus);
}

TEST_CASE("nice steps are 1, 2 or 5 times a power of ten", "[scales]") {
  CHECK(nice_step(120, 6) == Approx(20));
  CHECK(nice_step(10000, 8) == Approx(2000));
  CHECK(nice_step(0.003, 3) == Approx(0.001));
  CHECK(format_number(1234.6, 4) == "1235");
  CHECK(format_number(0.0012345, 3) == "0.00123");
  CHECK(format_number(2.5e-7, 3) == "2.5e-07");
}

TEST_CASE("camera converges smoothly onto a resting front", "[camera]") {
  Camera cam;
  cam.follow(500, 120, 2000);  // first frame snaps
  CHECK(cam.depth == Approx(500));
  double last = cam.depth, highest = cam.depth;
  for (int k = 0; k < 200; ++k) {
    const double d = cam.follow(540, 120, 2000);  // the front jumped 40 rows and rests there
    CHECK(std::fabs(d - last) <= 15);  // no jumps: a smooth glide
    highest = std::max(highest, d);
    last = d;
  }
  CHECK(highest - 540 <= 0.15 * 40);  // little overshoot
  CHECK(last == Approx(540).margin(0.1));
}

TEST_CASE("camera follows a steadily moving front without lagging behind", "[camera]") {
  Camera cam;
  double front = 100;
  for (int k = 0; k < 300; ++k) {
    front += 7.0;  // rows per frame
    const double d = cam.follow(front, 120, 100000);
    CHECK(std::fabs(d - front) <= 0.5 * 0.7 * 120 + 1e-9);  // front stays inside the window
  }
  CHECK(cam.depth == Approx(front).margin(1.0));  // no steady-state lag
}

TEST_CASE("camera keeps the window inside the column", "[camera]") {
  Camera cam;
  CHECK(cam.follow(0, 120, 2000) == Approx(59.5));     // window top at the surface
  Camera deep;
  CHECK(deep.follow(1999, 120, 2000) == Approx(1939.5));  // window bottom at the floor
  CHECK(clamp_camera_depth(10, 120, 50) == Approx(24.5));  // short column: centred
}

TEST_CASE("peak tracker rises at once and falls back slowly", "[camera]") {
  PeakTracker t;
  CHECK(t.update(1.0) == 1.0);
  CHECK(t.update(3.0) == 3.0);
  const double after = t.update(1.0);
  CHECK(after < 3.0);
  CHECK(after > 2.5);
}
