// With the renderer (and the UI): `grainpulse render` given a corrupt or
// foreign run.h5, and `grainpulse ui` given a script with errors, stop with
// one message naming the file (and line) and the reason, before drawing.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <hdf5.h>

#include "child_process.hpp"
#include "skip.hpp"
#include "sinks/h5_util.hpp"

using namespace gp::test;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

Finished render(const fs::path& run_h5, const fs::path& dir) {
  return run_child({{"render", run_h5.string(), "--frames", (dir / "frames").string(), "--quiet"}});
}

}  // namespace

TEST_CASE("render refuses a corrupt, truncated or foreign run.h5, naming it and saying why") {
  const fs::path d = fresh_dir("render_bad");
  SECTION("text, not HDF5") {
    std::ofstream(d / "run.h5") << "not hdf5\n";
    auto r = render(d / "run.h5", d);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Contains((d / "run.h5").string()) && Contains("not an HDF5 file"));
  }
  SECTION("truncated") {
    const fs::path src = fresh_dir("render_trunc_src");
    REQUIRE(run_child({{"run", "--quiet", "--out", src.string(), "--set", "column.dimension=2", "--set", "column.grains=200",
                        "--set", "run.until_depth=150", "--set", "analysis.fit_from=20", "--set", "analysis.fit_to=100",
                        "--set", "render.snapshots=true"}})
                .code == 0);
    fs::copy_file(src / "run.h5", d / "cut.h5");
    fs::resize_file(d / "cut.h5", fs::file_size(src / "run.h5") * 2 / 3);
    auto r = render(d / "cut.h5", d);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Contains("cut.h5") && (Contains("truncated or corrupt") || Contains("damaged")));
  }
  SECTION("HDF5 written by another program") {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    {
      gp::h5::Id f(H5Fcreate((d / "other.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
      gp::h5::Id g(H5Gcreate2(f, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    }
    auto r = render(d / "other.h5", d);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Contains("other.h5") && Contains("not an H5MD file"));
  }
  CHECK_FALSE(fs::exists(d / "frames"));
}

TEST_CASE("A UI script with errors is refused naming FILE:LINE before anything is drawn") {
  // Whether the build has the UI is known to CMake (GP_HAVE_UI). Probing the binary cannot tell:
  // `grainpulse ui --help` exits 0 with or without a `ui` command (the top-level help answers).
  // Built with the UI, the checks below fail when `ui` is missing or broken.
  if (!GP_HAVE_UI) GP_SKIP("this build has no UI (no grainpulse_ui target), so grainpulse has no `ui` command");
  const fs::path d = fresh_dir("ui_bad");
  std::ofstream(d / "bad.gpscript") << "# a comment\nclick \"Run\"\nframes many\n";
  auto r = run_child({{"ui", "--script", (d / "bad.gpscript").string(), "--out", (d / "out").string(), "--quiet"}});
  CHECK(r.code != 0);
  CHECK_THAT(r.err, Contains("bad.gpscript:3:"));
  CHECK_FALSE(fs::exists(d / "out" / "run.h5"));
  auto missing = run_child({{"ui", "--script", (d / "absent.gpscript").string(), "--out", (d / "out").string()}});
  CHECK(missing.code != 0);
  CHECK_THAT(missing.err, Contains("absent.gpscript"));
}
