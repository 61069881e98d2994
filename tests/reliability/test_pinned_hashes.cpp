// The results of the shipped scenes, pinned: the state hash (FNV-1a over every
// bit of the state, model/column.hpp) of the embedded default scene at the end
// of its run, and of every scene in assets/scenes after a fixed number of
// steps. A refactor of the core (column kinds, force law, kernels) must leave
// these unchanged: it is meant to move code, not results.
//
// If a change is *meant* to alter results (a better integrator, a corrected
// force), rerun with GP_PRINT_PINNED_HASHES=1 to print the new values, replace
// the table, and say in the commit which results changed and why.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "model/column.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

using namespace gp;
namespace fs = std::filesystem;

namespace {

constexpr std::int64_t kSteps = 3000;  // per asset scene: every kernel and integrator they use, a second or less

struct Pin {
  const char* scene;  // assets/scenes/<scene>.toml, or "default" (run to its end)
  const char* hash;
};

const Pin kPins[] = {
    {"default", "92a9c0a86d45223c"},
    {"1d_hertz_mass_defects", "8964391e973b2d7d"},
    {"1d_hertz_strong", "b161c2e264a8f44e"},
    {"1d_hertz_weak", "ff686598046c2f7d"},
    {"1d_n6_strong", "cc6723eb380e57fe"},
    {"1d_n6_weak", "c656bae6f97c5fad"},
    {"2d_hertz_mass_defects", "e9226f10c5cf9f52"},
    {"2d_hertz_strong", "aaeb54d1c8c2f42c"},
    {"2d_hertz_voids", "c067899d2aae52e0"},
    {"2d_hertz_weak", "346a710cadf4ddf1"},
    {"2d_movie", "8816b0101c926bec"},
    {"2d_n6_strong", "34af40d98413e28f"},
    {"2d_n6_weak", "265850284310e555"},
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string hash_of(const std::string& name) {
  if (name == "default") {
    Simulation sim(parse_scene(default_scene_text(), "<default>"));
    while (!sim.finished()) sim.advance(1 << 20);
    return fmt::format("{:016x}", state_hash(sim.state()));
  }
  const fs::path file = fs::path(GP_SOURCE_DIR) / "assets/scenes" / (name + ".toml");
  Simulation sim(parse_scene(read_text(file), file.string()));
  sim.advance(kSteps);
  return fmt::format("{:016x}", state_hash(sim.state()));
}

}  // namespace

TEST_CASE("The default scene's final state and every asset scene's state after 3000 steps have their pinned hashes") {
  const bool print = std::getenv("GP_PRINT_PINNED_HASHES") != nullptr;
  std::size_t assets = 0;
  for (const auto& e : fs::directory_iterator(fs::path(GP_SOURCE_DIR) / "assets/scenes")) assets += e.path().extension() == ".toml";
  CHECK(assets + 1 == std::size(kPins));  // a new asset scene gets its pin
  for (const auto& pin : kPins) {
    INFO(pin.scene);
    const std::string h = hash_of(pin.scene);
    if (print) std::printf("    {\"%s\", \"%s\"},\n", pin.scene, h.c_str());
    CHECK(h == pin.hash);
  }
}
