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
// (then look at tests/render/golden/*.png before committing them). That run writes the images and
// reports these tests Skipped, not passed; the next plain run checks them, and only reads.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

#include "frame_renderer.hpp"
#include "png_writer.hpp"
#include "synthetic_snapshot.hpp"
#include "skip.hpp"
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

// 3D: W = B = 4, 60 layers, cut open along y = B/2; a void and a heavy grain in the slab's front
// row (y-row B/2 − 1) near the front, so the close-up shows both markings on spheres.
SyntheticColumn golden_spec_3d() {
  SyntheticColumn spec = golden_spec();
  spec.dimension = 3;
  spec.width = 4;
  spec.breadth = 4;
  const auto at = [&](int depth, int col) { return ((spec.rows - 1 - depth) * 4 + 1) * 4 + col; };
  spec.voids = {at(23, 1)};
  spec.masses = {{at(27, 2), 3.0}};
  return spec;
}

RgbaImage golden_render(const SyntheticColumn& spec, gp::Colouring c) {
  return render_image(synthetic_snapshot(spec), golden_view(c));
}

// GP_UPDATE_GOLDEN=1: writes the golden image, which that run then does not check (see the test cases).
void update_golden(const std::string& name, gp::Colouring c, const SyntheticColumn& spec = golden_spec()) {
  const std::filesystem::path golden = std::filesystem::path(GP_GOLDEN_DIR) / name;
  std::filesystem::create_directories(golden.parent_path());
  write_png(golden, golden_render(spec, c));
}

bool matches(const test::ImageDiff& d) {
  return d.same_size && d.bad_fraction <= kBadFraction && d.mean_abs <= kMeanTol;
}

// Only reads the golden image.
void check_golden(const std::string& name, gp::Colouring c, const SyntheticColumn& spec = golden_spec()) {
  const std::filesystem::path golden = std::filesystem::path(GP_GOLDEN_DIR) / name;
  if (!std::filesystem::exists(golden))
    FAIL("missing golden image " << golden.string() << " (generate it with GP_UPDATE_GOLDEN=1)");
  const RgbaImage img = golden_render(spec, c);
  const test::ImageDiff d = test::compare(img, read_png(golden), kPixelTol);
  INFO("rendering against golden " << name << ": " << d.bad_pixels << " pixels differ (" << 100 * d.bad_fraction
                                   << " %), mean diff " << d.mean_abs);
  const bool same = matches(d);
  if (!same) {
    const auto actual = test::scratch_dir("golden_actual") / name;
    write_png(actual, img);
    UNSCOPED_INFO("actual image: " << actual.string());
  }
  CHECK(same);
}

}  // namespace

// A run that writes a golden image is not the run that checks it: with GP_UPDATE_GOLDEN=1 these tests
// write the images and are reported skipped ("golden updated, not checked"); the next plain run checks.
static std::string updated(const std::string& name) {
  return "golden updated, not checked: wrote " + (std::filesystem::path(GP_GOLDEN_DIR) / name).string() +
         "; look at it, then run the test without GP_UPDATE_GOLDEN";
}

TEST_CASE("golden image: tiny 2D column, dynamic force", "[golden]") {
  const std::string name = "column_dynamic_480x270.png";
  if (update_requested()) {
    update_golden(name, gp::Colouring::ForceDynamic);
    GP_SKIP(updated(name));
  }
  check_golden(name, gp::Colouring::ForceDynamic);
}

TEST_CASE("golden image: tiny 2D column, kinetic energy", "[golden]") {
  const std::string name = "column_kinetic_480x270.png";
  if (update_requested()) {
    update_golden(name, gp::Colouring::Kinetic);
    GP_SKIP(updated(name));
  }
  check_golden(name, gp::Colouring::Kinetic);
}

TEST_CASE("golden image: tiny 3D column cut open, kinetic energy and total force", "[golden]") {
  for (auto [name, c] : {std::pair{"column3d_kinetic_480x270.png", gp::Colouring::Kinetic},
                         std::pair{"column3d_force_480x270.png", gp::Colouring::ForceTotal}}) {
    if (update_requested())
      update_golden(name, c, golden_spec_3d());
    else
      check_golden(name, c, golden_spec_3d());
  }
  if (update_requested()) GP_SKIP(updated("column3d_*_480x270.png"));
}

TEST_CASE("golden comparison fails when one grain of the scene changes", "[golden]") {
  if (update_requested()) GP_SKIP("GP_UPDATE_GOLDEN=1: the golden images are being rewritten, not compared against");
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
