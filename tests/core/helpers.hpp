// Small helpers shared by the core tests.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace gp::test {

// The default scene with overrides (key=value strings).
inline Scene scene_with(std::vector<std::string> overrides) {
  return parse_scene(default_scene_text(), "<test>", overrides);
}

}  // namespace gp::test
