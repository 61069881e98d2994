// Tables declared once per enum (colourings, colour maps, panels) are indexed by the enum's value:
// this checks, at compile time, that row i describes enumerator i.
#pragma once

#include <cstddef>

namespace gp {

template <class Row, std::size_t N, class E>
constexpr bool rows_follow_enum(const Row (&rows)[N], E Row::*field) {
  for (std::size_t i = 0; i < N; ++i)
    if (std::size_t(rows[i].*field) != i) return false;
  return true;
}

}  // namespace gp
