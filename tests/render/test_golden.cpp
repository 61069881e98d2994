// Golden images of tiny scenes (480×270, all panels and text).
//
// Tolerance: llvmpipe is deterministic on one machine, but another Mesa/LLVM
// or CPU may resolve multisampled edges slightly differently. A pixel counts
// as different when a channel differs by more than 24; the image matches when
// at most 0.05 % of pixels differ (64 of 129 600) and the mean channel
// difference is at most 0.5. One grain changed in the close-up (~150 pixels)
// fails that, which the "perturbed" test below checks.
//
// Regenerate after an intended change:  GP_UPDATE_GOLDEN=1 ctest --test-dir build -R golden
// (then look at tests/render/golden/*.png before committing them).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

#include "frame_renderer.hpp"
#include "png_writer.hpp"
#include "synthetic_snapshot.hpp"
#include "test_util.hpp"

using namespace gp::render;

namespace {

constexpr int kPixelTol = 24;
constexpr double kBadFraction = 0.0005;
constexpr double kMeanTol = 0.5;

SyntheticColumn golden_spec() {
  SyntheticColumn spec;
  spec.width = 6;
  spec.rows = 60;
  spec.pulse_depth = 25;
  spec.pulse_width = 4;
  spec.time = 42.5;
  const auto at = [&](int depth, int col) { return (spec.rows - 1 - depth) * spec.width + col; };
  spec.voids = {at(22, 1), at(30, 4)};
  spec.masses = {{at(24, 2), 3.0}, {at(27, 5), 0.3}};
  return spec;
}

ViewOptions golden_view(gp::Colouring c) {
  ViewOptions v;
  v.width = 480;
  v.height = 270;
  v.colouring = c;
  v.window_rows = 40;  // close-up: 8 rows
  return v;
}

bool update_requested() {
  const char* e = std::getenv("GP_UPDATE_GOLDEN");
  return e && std::string(e) == "1";
}

test::ImageDiff diff_against(const std::string& name, const RgbaImage& img) {
  const std::filesystem::path golden = std::filesystem::path(GP_GOLDEN_DIR) / name;
  if (update_requested()) {
    std::filesystem::create_directories(golden.parent_path());
    write_png(golden, img);
    WARN("updated golden image " << golden.string());
  }
  if (!std::filesystem::exists(golden))
    FAIL("missing golden image " << golden.string() << " (generate it with GP_UPDATE_GOLDEN=1)");
  return test::compare(img, read_png(golden), kPixelTol);
}

bool matches(const test::ImageDiff& d) {
  return d.same_size && d.bad_fraction <= kBadFraction && d.mean_abs <= kMeanTol;
}

void check_golden(const std::string& name, gp::Colouring c) {
  const RgbaImage img = render_image(synthetic_snapshot(golden_spec()), golden_view(c));
  const test::ImageDiff d = diff_against(name, img);
  if (!matches(d)) {
    const auto actual = test::scratch_dir("golden_actual") / name;
    write_png(actual, img);
    FAIL_CHECK("rendering differs from golden " << name << ": " << d.bad_pixels << " pixels ("
                                                << 100 * d.bad_fraction << " %), mean diff " << d.mean_abs
                                                << "; actual image: " << actual.string());
  }
}

}  // namespace

TEST_CASE("golden image: tiny 2D column, dynamic force", "[golden]") {
  check_golden("column_dynamic_480x270.png", gp::Colouring::ForceDynamic);
}

TEST_CASE("golden image: tiny 2D column, kinetic energy", "[golden]") {
  check_golden("column_kinetic_480x270.png", gp::Colouring::Kinetic);
}

TEST_CASE("golden comparison fails when one grain of the scene changes", "[golden]") {
  if (update_requested()) return;  // compares against the goldens, not meant to write them
  for (auto [name, c] : {std::pair{"column_dynamic_480x270.png", gp::Colouring::ForceDynamic},
                         std::pair{"column_kinetic_480x270.png", gp::Colouring::Kinetic}}) {
    SyntheticColumn spec = golden_spec();
    spec.voids.push_back((spec.rows - 1 - 25) * spec.width + 3);  // one more void, inside the close-up
    const RgbaImage img = render_image(synthetic_snapshot(spec), golden_view(c));
    const std::filesystem::path golden = std::filesystem::path(GP_GOLDEN_DIR) / name;
    REQUIRE(std::filesystem::exists(golden));
    const test::ImageDiff d = test::compare(img, read_png(golden), kPixelTol);
    INFO(name << ": " << d.bad_pixels << " differing pixels, mean " << d.mean_abs);
    CHECK_FALSE(matches(d));
  }
}
