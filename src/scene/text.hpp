// Small text helpers the scene parser shares with the sweep parser and the UI script driver.
#pragma once

#include <cstddef>
#include <string>

namespace gp {

// A TOML basic string: quotes, backslashes and control characters escaped (a raw control
// character would make a written scene unreadable).
std::string toml_string(const std::string& x);

// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace gp
