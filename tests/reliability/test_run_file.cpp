// validate_run_file: a corrupt or foreign run.h5 is named and explained, and
// checkpoint slots torn by a kill fall back to the intact one.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>

#include <csignal>
#include <sys/resource.h>

#include <hdf5.h>

#include "child_process.hpp"
#include "run/checkpoint.hpp"
#include "run/simulation.hpp"
#include "sinks/checkpoint_io.hpp"
#include "sinks/h5_util.hpp"
#include "sinks/run_file.hpp"

using namespace gp;
using namespace gp::test;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// A small, complete run.h5 made by the real binary.
fs::path real_run_file(const std::string& name) {
  const fs::path dir = fresh_dir(name);
  auto r = run_child({{"run", "--quiet", "--out", dir.string(), "--set", "column.grains=300", "--set", "run.until_depth=250",
                       "--set", "analysis.fit_from=20", "--set", "analysis.fit_to=200"}});
  REQUIRE(r.code == 0);
  return dir / "run.h5";
}

std::string error_of(const fs::path& p, bool unfinished = false) {
  try {
    validate_run_file(p, unfinished);
  } catch (const RunFileError& e) {
    return e.what();
  }
  return "";
}

// An H5MD-looking file written by someone else.
void write_foreign_h5md(const fs::path& p, const char* creator) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  h5::Id f(H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  h5::Id g(H5Gcreate2(f, "h5md", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  int version[2] = {1, 1};
  hsize_t two = 2;
  h5::Id space(H5Screate_simple(1, &two, nullptr));
  h5::Id a(H5Acreate2(g, "version", H5T_NATIVE_INT, space, H5P_DEFAULT, H5P_DEFAULT));
  H5Awrite(a, H5T_NATIVE_INT, version);
  h5::Id c(H5Gcreate2(g, "creator", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  h5::Id type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type, std::strlen(creator) + 1);
  h5::Id scalar(H5Screate(H5S_SCALAR));
  h5::Id n(H5Acreate2(c, "name", type, scalar, H5P_DEFAULT, H5P_DEFAULT));
  H5Awrite(n, type, creator);
}

}  // namespace

TEST_CASE("validate_run_file accepts a complete run.h5 and reports what it holds") {
  const fs::path p = real_run_file("rf_ok");
  RunFileInfo info = validate_run_file(p);
  CHECK(info.status == "completed");
  CHECK(info.dimension == 1);
  CHECK(info.grains == 300);
  CHECK_FALSE(info.has_checkpoint);
  CHECK_THAT(info.scene_toml, Contains("grains = 300"));
}

TEST_CASE("validate_run_file names the file and the reason for every kind of bad run.h5") {
  const fs::path dir = fresh_dir("rf_bad");
  SECTION("missing") { CHECK_THAT(error_of(dir / "nope.h5"), Contains("nope.h5") && Contains("no such file")); }
  SECTION("a folder") { CHECK_THAT(error_of(dir), Contains("is a folder")); }
  SECTION("not HDF5 at all") {
    std::ofstream(dir / "text.h5") << "[column]\ngrains = 10\n";
    CHECK_THAT(error_of(dir / "text.h5"), Contains("text.h5") && Contains("not an HDF5 file"));
  }
  SECTION("truncated") {
    const fs::path good = real_run_file("rf_trunc_src");
    fs::copy_file(good, dir / "cut.h5");
    fs::resize_file(dir / "cut.h5", fs::file_size(good) / 2);
    CHECK_THAT(error_of(dir / "cut.h5"), Contains("cut.h5") && (Contains("truncated or corrupt") || Contains("damaged")));
  }
  SECTION("HDF5 but not H5MD") {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    { h5::Id f(H5Fcreate((dir / "plain.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT)); }
    CHECK_THAT(error_of(dir / "plain.h5"), Contains("not an H5MD file"));
  }
  SECTION("H5MD from another program") {
    write_foreign_h5md(dir / "lammps.h5", "LAMMPS");
    CHECK_THAT(error_of(dir / "lammps.h5"), Contains("written by 'LAMMPS', not grainpulse"));
  }
  SECTION("grainpulse's, with a dataset missing") {
    const fs::path p = dir / "holed.h5";
    fs::copy_file(real_run_file("rf_hole_src"), p);
    {
      h5::Id f(H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
      REQUIRE(H5Ldelete(f, "/particles/column/mass", H5P_DEFAULT) >= 0);
    }
    CHECK_THAT(error_of(p), Contains("missing /particles/column/mass"));
  }
  SECTION("a run that never closed its file") {
    const fs::path p = dir / "open.h5";
    fs::copy_file(real_run_file("rf_open_src"), p);
    {
      h5::Id f(H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
      REQUIRE(H5Adelete(f, "status") >= 0);
    }
    CHECK_THAT(error_of(p), Contains("no run status"));
    CHECK(error_of(p, /*unfinished=*/true) == "");
  }
}

TEST_CASE("A damaged checkpoint file is refused, and a failed checkpoint write keeps the previous one") {
  const Scene s = parse_scene(default_scene_text(), "<test>", {"column.grains=800", "run.until_depth=700", "analysis.fit_to=600"});
  Simulation sim(s);
  const fs::path dir = fresh_dir("ckfile"), file = dir / ".checkpoint.h5";
  sim.advance(2000);
  const std::int64_t first_step = sim.state().step;
  write_checkpoint_file(file, s, sim.checkpoint(), 0);

  SECTION("a write that fails (file-size limit) leaves the previous checkpoint in place") {
    sim.advance(2000);
    struct rlimit old {};
    getrlimit(RLIMIT_FSIZE, &old);
    auto previous = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit tiny = old;
    tiny.rlim_cur = 4096;
    REQUIRE(setrlimit(RLIMIT_FSIZE, &tiny) == 0);
    std::string err;
    try {
      write_checkpoint_file(file, s, sim.checkpoint(), 0);
    } catch (const std::exception& e) {
      err = e.what();
    }
    setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, previous);
    CHECK_THAT(err, Contains(".checkpoint.h5") && Contains("the previous one is kept") && Contains("File too large"));
    CHECK(read_checkpoint_file(file).checkpoint.checkpoint.state.step == first_step);
    CHECK_FALSE(fs::exists(dir / ".checkpoint.h5.tmp"));
  }
  SECTION("a flipped value is caught by the stored hash") {
    {
      h5::Id f(H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
      std::vector<double> uz = h5::read_vector<double>(f, "/checkpoint/uz");
      uz.back() += 1e-3;
      h5::Id ds(H5Dopen2(f, "/checkpoint/uz", H5P_DEFAULT));
      REQUIRE(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, uz.data()) >= 0);
    }
    CHECK_THROWS_WITH(read_checkpoint_file(file), Contains(".checkpoint.h5") && Contains("does not match its stored hash"));
  }
  SECTION("a truncated file") {
    fs::resize_file(file, fs::file_size(file) / 2);
    CHECK_THROWS_WITH(read_checkpoint_file(file), Contains(".checkpoint.h5") && Contains("truncated or corrupt"));
  }
}
