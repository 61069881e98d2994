// Small text helpers the scene parser shares with the sweep parser and the UI script driver.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace gp {

// A TOML basic string: quotes, backslashes and control characters escaped (a raw control
// character would make a written scene unreadable).
std::string toml_string(const std::string& x);

// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);

// 16 hex digits of the 64-bit FNV-1a hash (scene hashes: summary.json, sweeps' skip-if-done).
std::string fnv1a_hex(std::string_view bytes);

}  // namespace gp
