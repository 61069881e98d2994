// UTF-8 validation for scene text.
//
// TOML files must be UTF-8. We check before handing text to toml11 because
// toml11 3.7 reads past its buffer while reporting invalid UTF-8 inside a
// literal string (found by tests/fuzz/fuzz_scene; regression input in
// tests/fuzz/scene_regressions/), and because our own message can name the line.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace gp {

struct Utf8Error {
  std::size_t offset;  // byte offset of the first bad byte
  std::size_t line;    // 1-based
  std::size_t column;  // 1-based, in bytes
  unsigned char byte;  // the offending byte
};

// The first invalid sequence (overlong forms, surrogates and code points above
// U+10FFFF count as invalid), or nothing when the text is valid UTF-8.
std::optional<Utf8Error> find_invalid_utf8(std::string_view text);

}  // namespace gp
