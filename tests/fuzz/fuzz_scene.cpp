// libFuzzer target for the scene parser, gp::parse_scene.
//
// Input: TOML text, optionally followed by a NUL byte and "key=value"
// overrides, one per line (the `--set` path). The oracle:
//   * bad input may only ever raise gp::SceneError (one clear message); any
//     other exception escapes and libFuzzer reports it as a crash, as do
//     ASan/UBSan findings;
//   * a scene that parses must survive scene_to_toml → parse_scene unchanged,
//     because run.h5 stores the canonical TOML and `--resume` re-parses it.
//
// Built by -DGRAINPULSE_FUZZ=ON with clang (libFuzzer); without it the same
// file is linked with replay_main.cpp into a plain program that replays the
// corpus and regression inputs under ctest.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace {

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    std::size_t end = s.find('\n', start);
    if (end == std::string::npos) end = s.size();
    if (end > start) out.push_back(s.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

[[noreturn]] void broken(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_scene: %s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return 0;  // scenes are small; keep iterations fast
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string text = input.substr(0, nul);
  const std::vector<std::string> overrides =
      nul == std::string::npos ? std::vector<std::string>{} : split_lines(input.substr(nul + 1));

  gp::Scene scene;
  try {
    scene = gp::parse_scene(text, "fuzz.toml", overrides);
  } catch (const gp::SceneError&) {
    return 0;  // the promised outcome for bad input
  }
  const std::string canonical = gp::scene_to_toml(scene);
  try {
    gp::Scene again = gp::parse_scene(canonical, "canonical.toml");
    if (gp::scene_to_toml(again) != canonical) broken("canonical TOML does not round-trip", canonical);
  } catch (const gp::SceneError& e) {
    broken("canonical TOML of a valid scene is rejected", std::string(e.what()) + "\n---\n" + canonical);
  }
  return 0;
}
