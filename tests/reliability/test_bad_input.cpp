// Bad input of every kind, through the real binary: one clear message naming
// the file, line or key and the reason, a non-zero exit, and no output
// written (the refusal comes before any work).
#include <catch2/catch.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sys/mount.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "h5_compare.hpp"
#include "scenes.hpp"
#include "skip.hpp"

using namespace gp::test;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

constexpr uid_t kNobody = 65534;

fs::path write_scene(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// Runs `grainpulse run SCENE --out DIR/out`; checks the refusal left nothing behind.
Finished refuse(const fs::path& dir, std::vector<std::string> args) {
  const fs::path out = dir / "out";
  std::vector<std::string> full = {"run", "--quiet", "--out", out.string()};
  full.insert(full.end(), args.begin(), args.end());
  Finished r = run_child({full});
  INFO(r.err);
  CHECK(r.code != 0);
  CHECK_FALSE(fs::exists(out / "run.h5"));
  CHECK_FALSE(fs::exists(out / ".run.h5.tmp"));
  CHECK_FALSE(fs::exists(out / "summary.json"));
  return r;
}

// One line of error, starting with the program's name.
void check_one_clear_line(const std::string& err) {
  CHECK_THAT(err, Contains("grainpulse: "));
  CHECK(err.find("terminate called") == std::string::npos);
}

}  // namespace

TEST_CASE("Malformed TOML is refused naming the file and the line") {
  const fs::path d = fresh_dir("bad_toml");
  auto p = write_scene(d, "broken.toml", "[column]\ngrains = 300\n[physics\nn = 3\n");
  auto r = refuse(d, {p.string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("broken.toml:3") && Contains("malformed TOML"));
  check_one_clear_line(r.err);
}

TEST_CASE("A scene that is not UTF-8 is refused naming the line and byte") {
  const fs::path d = fresh_dir("bad_utf8");
  auto p = write_scene(d, "latin1.toml", "[render]\nmovie = 'caf\xe9.mp4'\n");
  auto r = refuse(d, {p.string()});
  CHECK_THAT(r.err, Contains("latin1.toml:2") && Contains("not valid UTF-8") && Contains("0xe9"));
}

TEST_CASE("An unknown key is refused with a did-you-mean") {
  const fs::path d = fresh_dir("bad_key");
  auto p = write_scene(d, "typo.toml", "[column]\ngrians = 300\n");
  auto r = refuse(d, {p.string()});
  CHECK_THAT(r.err, Contains("typo.toml:2") && Contains("column.grians") && Contains("unknown key") &&
                        Contains("did you mean 'column.grains'"));
  auto r2 = refuse(d, {"--set", "physics.exponent=3"});
  CHECK_THAT(r2.err, Contains("--set physics.exponent=3") && Contains("unknown key"));
}

TEST_CASE("A value of the wrong type is refused naming the key and the type") {
  const fs::path d = fresh_dir("bad_type");
  auto p = write_scene(d, "types.toml", "[physics]\nn = \"five halves\"\n");
  auto r = refuse(d, {p.string()});
  CHECK_THAT(r.err, Contains("types.toml:2") && Contains("physics.n") && Contains("must be a number"));
  auto r2 = refuse(d, {"--set", "column.grains=10.5"});
  CHECK_THAT(r2.err, Contains("column.grains") && Contains("must be an integer"));
  auto r3 = refuse(d, {"--set", "run.active_region=maybe"});
  CHECK_THAT(r3.err, Contains("run.active_region") && Contains("true or false"));
}

TEST_CASE("An out-of-range value is refused naming the key and the range") {
  const fs::path d = fresh_dir("bad_range");
  auto r = refuse(d, {"--set", "physics.n=1.5"});
  CHECK_THAT(r.err, Contains("physics.n") && Contains("[2, 64]") && Contains("1.5"));
  auto r2 = refuse(d, {"--set", "impulse.velocity=-0.1"});
  CHECK_THAT(r2.err, Contains("impulse.velocity") && Contains("(0, 1000]"));
  auto r3 = refuse(d, {"--set", "run.until_depth=20000"});
  CHECK_THAT(r3.err, Contains("run.until_depth") && Contains("deeper than the column"));
  auto r4 = refuse(d, {"--set", "physics.a=1"});
  CHECK_THAT(r4.err, Contains("physics.a") && Contains("r_c/2"));
}

TEST_CASE("Impossible combinations are refused naming the key and the reason") {
  const fs::path d = fresh_dir("bad_combo");
  SECTION("voids in 1D") {
    auto r = refuse(d, {"--set", "defects.void_fraction=0.05"});
    CHECK_THAT(r.err, Contains("defects.void_fraction") && Contains("1D chain holds no voids"));
  }
  SECTION("width below 3") {
    auto r = refuse(d, with_sets({}, {"column.dimension=2", "column.width=2", "column.grains=300", "run.until_depth=250",
                                     "analysis.fit_from=20", "analysis.fit_to=200"}));
    CHECK_THAT(r.err, Contains("column.width") && Contains("≥ 3"));
  }
  SECTION("a void fraction above what the column holds") {
    // A 12-wide column holds one void per row (one per 8 grains of a row): ε ≤ 1/12.
    auto r = refuse(d, with_sets({}, {"column.dimension=2", "column.width=12", "column.grains=300", "run.until_depth=250",
                                     "analysis.fit_from=20", "analysis.fit_to=200", "defects.void_fraction=0.1"}));
    CHECK_THAT(r.err, Contains("defects.void_fraction") && Contains("12 grains per row") && Contains("ε ≤ 0.08333"));
  }
  SECTION("voids placed more sparsely than the column is tall") {
    auto r = refuse(d, with_sets({}, {"column.dimension=2", "column.width=8", "column.grains=300", "run.until_depth=250",
                                     "analysis.fit_from=20", "analysis.fit_to=200", "defects.void_every_rows=500"}));
    CHECK_THAT(r.err, Contains("defects.void_every_rows") && Contains("places none"));
  }
  SECTION("voids placed so densely that epsilon exceeds 12.5 %") {
    auto r = refuse(d, with_sets({}, {"column.dimension=2", "column.width=3", "column.grains=300", "run.until_depth=250",
                                     "analysis.fit_from=20", "analysis.fit_to=200", "defects.void_every_rows=1"}));
    CHECK_THAT(r.err, Contains("defects.void_every_rows") && Contains("ε = 0.3333") && Contains("at least 3 rows"));
  }
  SECTION("a fit range upside down") {
    auto r = refuse(d, {"--set", "analysis.fit_from=5000", "--set", "analysis.fit_to=100"});
    CHECK_THAT(r.err, Contains("analysis.fit_from") && Contains("below analysis.fit_to"));
  }
}

TEST_CASE("An unreadable scene file is refused with the path and the system's reason") {
  const fs::path d = fresh_dir("bad_read");
  SECTION("missing") {
    auto r = refuse(d, {(d / "absent.toml").string()});
    CHECK_THAT(r.err, Contains("absent.toml") && Contains("cannot read scene file") && Contains("No such file"));
  }
  SECTION("a folder") {
    fs::create_directories(d / "adir.toml");
    auto r = refuse(d, {(d / "adir.toml").string()});
    CHECK_THAT(r.err, Contains("adir.toml") && Contains("cannot read"));
  }
  SECTION("no permission") {
    auto p = write_scene(d, "secret.toml", "[column]\ngrains = 300\n");
    fs::permissions(p, fs::perms::none);
    fs::permissions(d, fs::perms::all);  // the folder is open; the file is not
    ChildOptions o{{"run", "--quiet", "--out", (d / "out").string(), p.string()}};
    if (::geteuid() == 0) o.uid = kNobody;  // root reads anything: ask as an ordinary user
    auto r = run_child(o);
    CHECK(r.code != 0);
    CHECK_THAT(r.err, Contains("secret.toml") && Contains("Permission denied"));
  }
}

TEST_CASE("An output folder that cannot be written is refused before any work") {
  const fs::path d = fresh_dir("bad_out");
  SECTION("under a regular file") {
    std::ofstream(d / "afile") << "x";
    auto r = run_child({{"run", "--quiet", "--out", (d / "afile" / "out").string()}});
    CHECK(r.code != 0);
    CHECK_THAT(r.err, Contains("afile/out") && Contains("cannot create output folder"));
  }
  SECTION("read-only folder") {
    fs::create_directories(d / "ro");
    fs::permissions(d / "ro", fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read | fs::perms::group_exec |
                                  fs::perms::others_read | fs::perms::others_exec);
    fs::permissions(d, fs::perms::all);
    ChildOptions o{{"run", "--quiet", "--out", (d / "ro").string()}};
    if (::geteuid() == 0) o.uid = kNobody;  // root writes anywhere: ask as an ordinary user
    auto r = run_child(o);
    CHECK(r.code != 0);
    CHECK_THAT(r.err, Contains((d / "ro").string()) && Contains("not writable"));
    CHECK(fs::is_empty(d / "ro"));
  }
}

TEST_CASE("A full disk under run.h5 mid-run is reported by name, leaves no half-written run.h5, and summary.json is still complete, naming run.h5 as failed") {
  // RLIMIT_FSIZE makes every write past the limit fail with EFBIG, as a full disk fails with ENOSPC.
  const fs::path out = fresh_dir("full_mid");
  ChildOptions o{with_sets({"run", "--quiet", "--out", out.string()},
                           {"column.grains=3000", "run.until_depth=2900", "analysis.fit_to=2500", "render.snapshots=true"})};
  o.file_limit = 200 * 1024;
  auto r = run_child(o);
  INFO(r.err);
  CHECK(r.code == 1);  // an error exit, not a crash
  CHECK_THAT(r.err, Contains((out / "run.h5").string()) && Contains("File too large"));
  CHECK_FALSE(fs::exists(out / "run.h5"));
  CHECK_FALSE(fs::exists(out / ".run.h5.tmp"));
  // The run went on without run.h5: its numbers are in summary.json, which says what failed.
  REQUIRE(fs::exists(out / "summary.json"));
  std::ifstream in(out / "summary.json");
  const auto j = nlohmann::json::parse(in);
  CHECK(j["status"] == "completed");
  CHECK(j["front_depth"].get<double>() >= 2900);
  REQUIRE(j["output_errors"].size() == 1);
  CHECK(j["output_errors"][0]["output"] == "run.h5");
  CHECK_THAT(j["output_errors"][0]["error"].get<std::string>(), Contains("File too large"));
}

TEST_CASE("A full disk after a periodic checkpoint keeps it, says how to resume, and resuming gives the same results") {
  const std::vector<std::string> sets = {"column.grains=3000", "run.until_depth=2900", "analysis.fit_to=2500",
                                         "run.checkpoint_every=2"};
  const fs::path ref = fresh_dir("full_ref"), out = fresh_dir("full_ckpt");
  REQUIRE(run_child({with_sets({"run", "--quiet", "--out", ref.string()}, sets)}).code == 0);
  // Early checkpoints fit under the limit; the final observables (or a later, larger checkpoint) do not.
  ChildOptions o{with_sets({"run", "--quiet", "--out", out.string()}, sets)};
  o.file_limit = 150 * 1024;
  auto r = run_child(o);
  INFO(r.err);
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Contains("File too large") && Contains("the last checkpoint is kept in") && Contains("--resume"));
  CHECK_FALSE(fs::exists(out / "run.h5"));
  REQUIRE(fs::exists(out / ".checkpoint.h5"));
  CHECK(fs::exists(out / "summary.json"));  // the run's numbers, standing alone
  // With room again, the run continues from it to the uninterrupted results.
  auto resumed = run_child({{"run", "--quiet", "--resume", out.string()}});
  INFO(resumed.err);
  REQUIRE(resumed.code == 0);
  CHECK(stored_state_hash(out / "run.h5") == stored_state_hash(ref / "run.h5"));
  CHECK(compare_datasets(ref / "run.h5", out / "run.h5") == "");
}

TEST_CASE("A file system too small for run.h5 is refused before any stepping") {
  // A real 64 kB file system: mounting one needs root (CI runs as root). Elsewhere the test is
  // skipped, not passed; the RLIMIT_FSIZE tests above cover a disk that fills mid-run.
  if (::geteuid() != 0) GP_SKIP("not root: cannot mount a 64 kB tmpfs (the RLIMIT_FSIZE tests cover a full disk)");
  const fs::path mnt = fresh_dir("tiny_fs");
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=64k") != 0)
    GP_SKIP("mount(tmpfs) not permitted here: " << std::strerror(errno) << " (the RLIMIT_FSIZE tests cover a full disk)");
  struct Unmount {
    const fs::path& at;
    ~Unmount() { ::umount(at.c_str()); }
  } unmount{mnt};
  // The mount took: the folder really is a file system of 64 kB.
  struct statvfs sv {};
  REQUIRE(::statvfs(mnt.c_str(), &sv) == 0);
  REQUIRE(static_cast<unsigned long long>(sv.f_blocks) * sv.f_frsize <= 64 * 1024);
  auto r = run_child({{"run", "--quiet", "--out", (mnt / "out").string()}});
  INFO(r.err);
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Contains("not enough free space for run.h5") && Contains("MB free"));
  CHECK_FALSE(fs::exists(mnt / "out" / "run.h5"));
  CHECK_FALSE(fs::exists(mnt / "out" / ".run.h5.tmp"));
}
