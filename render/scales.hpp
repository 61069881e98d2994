// Colour scales: a physical value → t ∈ [0, 1] for a colour map, plus the
// tick marks a colour bar or axis shows for it.
#pragma once

#include <string>
#include <vector>

#include "draw_list.hpp"

namespace gp::render {

enum class ScaleKind {
  Log10,     // lo, hi are log10 of the value; values ≤ 0 map to 0
  Linear,    // lo → 0, hi → 1
  Symmetric  // [−hi, hi] → [0, 1], zero at 0.5 (lo ignored)
};

struct ColourScale {
  ScaleKind kind = ScaleKind::Linear;
  double lo = 0, hi = 1;

  double to_t(double value) const;  // clamped to [0, 1]
  // Ticks inside the range, at most about max_ticks of them, t in [0, 1].
  std::vector<ColourBarTick> ticks(int max_ticks) const;
};

// 1, 2 or 5 × 10^k, the smallest such step giving at most max_ticks steps over span.
double nice_step(double span, int max_ticks);

// Short human label: "0", "12.5", "1e-05" style with about `digits` significant digits.
std::string format_number(double v, int digits = 3);
// "1e-5" for a decade exponent (and "1", "10" for 0 and 1).
std::string format_decade(int exponent);

}  // namespace gp::render
