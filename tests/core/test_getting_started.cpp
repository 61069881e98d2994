// What a new user meets first: --version, the README's key table, and the provenance a
// summary.json carries (which program, which scene, when, in which units).
#include <catch2/catch.hpp>

#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "scene/key_table.hpp"
#include "scene/scene.hpp"
#include "sinks/h5md_reader.hpp"

namespace fs = std::filesystem;
using namespace gp;

namespace {

// What `program args` prints (stdout and stderr), and its exit code.
std::string output_of_program(const std::string& program, const std::string& args, int* rc = nullptr) {
  std::string out;
  FILE* p = ::popen((program + " " + args + " 2>&1").c_str(), "r");
  REQUIRE(p != nullptr);
  std::array<char, 4096> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int status = ::pclose(p);
  if (rc) *rc = WEXITSTATUS(status);
  return out;
}
std::string output_of(const std::string& args, int* rc = nullptr) { return output_of_program(GP_BINARY, args, rc); }

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// FNV-1a 64, written out here rather than taken from the program.
std::string fnv1a_64_hex(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", (unsigned long long)h);
  return buf;
}

}  // namespace

TEST_CASE("The README's scene-key table is the key registry's, row for row (scripts/update-readme-keys.sh rewrites it)") {
  const std::string readme = read_text(fs::path(GP_SOURCE_DIR) / "README.md");
  const auto begin = readme.find(kKeyTableBegin), end = readme.find(kKeyTableEnd);
  REQUIRE(begin != std::string::npos);
  REQUIRE(end != std::string::npos);
  REQUIRE(end > begin);
  const auto from = begin + std::string(kKeyTableBegin).size() + 1;  // past the marker's line end
  const std::string table = readme.substr(from, end - from);
  CHECK(table == scene_keys_markdown());
  // Every registered key has its row (a looser check that names the missing key).
  for (const auto* keys : {&scene_keys(), &scene_list_keys()})
    for (const auto& k : *keys) {
      INFO(k.key);
      CHECK(table.find("| `" + k.key + "` |") != std::string::npos);
    }
}

TEST_CASE("grainpulse --version names the release and the commit it was built from, from the lean front and the full program alike") {
  int rc = -1;
  const std::string front = output_of("--version", &rc);
  CHECK(rc == 0);
  INFO(front);
  const std::regex shape(R"(^grainpulse (\d+\.\d+\.\d+) \(commit ([0-9a-f]{7,40}(-dirty)?|unknown \(not a git checkout\))\)\n$)");
  std::smatch m;
  REQUIRE(std::regex_match(front, m, shape));
  CHECK(m[1] == GP_PROJECT_VERSION);
  // The drawing commands' program answers the same (the front hands nothing over for --version).
  const fs::path pictures = fs::path(GP_BINARY).parent_path() / "grainpulse-pictures";
  REQUIRE(fs::exists(pictures));  // built beside the front, always
  CHECK(output_of_program(pictures.string(), "--version", &rc) == front);
  CHECK(rc == 0);
}

TEST_CASE("summary.json names the program, the scene's hash, the time it was written and the units of its numbers") {
  const fs::path out = fs::temp_directory_path() / "gp_test_provenance";
  fs::remove_all(out);
  const auto before = std::time(nullptr);
  int rc = -1;
  output_of("run --set column.grains=300 --set analysis.fit_from=20 --set analysis.fit_to=200 --quiet --out " + out.string(), &rc);
  REQUIRE(rc == 0);
  std::ifstream in(out / "summary.json");
  const auto j = nlohmann::json::parse(in);

  CHECK(j["program"]["name"] == "grainpulse");
  CHECK(j["program"]["version"] == GP_PROJECT_VERSION);
  CHECK_FALSE(j["program"]["commit"].get<std::string>().empty());
  CHECK(output_of("--version").find(j["program"]["commit"].get<std::string>()) != std::string::npos);

  // The hash is of the complete canonical scene the run stored in run.h5, recomputed here; that
  // scene is the one the command line asked for.
  REQUIRE(fnv1a_64_hex("") == "cbf29ce484222325");  // the published FNV-1a 64 test vectors
  REQUIRE(fnv1a_64_hex("a") == "af63dc4c8601ec8c");
  const std::string stored = RunFile(out / "run.h5").scene_text();
  CHECK(j["scene_hash"] == fnv1a_64_hex(stored));
  const Scene asked = parse_scene(default_scene_text(), "<default>",
                                  {"column.grains=300", "analysis.fit_from=20", "analysis.fit_to=200"});
  CHECK(stored == scene_to_toml(asked));
  // Equal scenes written differently hash equal; a changed key does not.
  CHECK(scene_hash(parse_scene(default_scene_text(), "a", {"physics.n=2.5"})) ==
        scene_hash(parse_scene(default_scene_text(), "b", {"physics.n=2.50"})));
  CHECK(scene_hash(parse_scene(default_scene_text(), "a", {"physics.n=2.5"})) !=
        scene_hash(parse_scene(default_scene_text(), "b", {"physics.n=3"})));

  // written_utc: ISO 8601 in UTC, between the start of this test and now.
  const std::string when = j["written_utc"];
  std::tm tm{};
  REQUIRE(strptime(when.c_str(), "%Y-%m-%dT%H:%M:%SZ", &tm) != nullptr);
  const auto written = timegm(&tm);
  CHECK(written >= before - 1);
  CHECK(written <= std::time(nullptr) + 1);

  for (const char* unit : {"length", "mass", "time", "depth", "velocity", "energy", "force", "wall_s"}) {
    INFO(unit);
    CHECK(j["units"].contains(unit));
  }
  CHECK(j["units"]["depth"].get<std::string>().find("grains below the surface") != std::string::npos);
  fs::remove_all(out);
}
