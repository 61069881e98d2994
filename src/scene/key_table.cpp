#include "scene/key_table.hpp"

#include "scene/scene.hpp"

namespace gp {

namespace {

// A table cell: '|' would end it early.
std::string cell(const std::string& text) {
  std::string out;
  for (char ch : text) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

}  // namespace

std::string scene_keys_markdown() {
  std::string t = "| key | type | default | meaning |\n|---|---|---|---|\n";
  for (const auto* keys : {&scene_keys(), &scene_list_keys()})  // the tables, then the [[list]] entries' keys
    for (const auto& k : *keys)
      t += "| `" + k.key + "` | " + cell(k.type) + " | `" + cell(k.default_value) + "` | " + cell(k.doc) + " |\n";
  return t;
}

}  // namespace gp
