#include "scales.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gp::render {

double ColourScale::to_t(double v) const {
  double t = 0;
  switch (kind) {
    case ScaleKind::Log10:
      if (!(v > 0)) return 0;
      t = (std::log10(v) - lo) / (hi - lo);
      break;
    case ScaleKind::Linear:
      t = (v - lo) / (hi - lo);
      break;
    case ScaleKind::Symmetric:
      t = 0.5 + 0.5 * v / hi;
      break;
  }
  if (!(t > 0)) return 0;  // NaN too
  return std::min(t, 1.0);
}

double nice_step(double span, int max_ticks) {
  if (!(span > 0) || max_ticks < 1) return 1;
  const double raw = span / max_ticks;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw * (1 - 1e-9)) return m * mag;
  return 10 * mag;
}

std::string format_decade(int e) {
  if (e == 0) return "1";
  if (e == 1) return "10";
  return "1e" + std::to_string(e);
}

std::string format_number(double v, int digits) {
  if (v == 0) return "0";
  if (!std::isfinite(v)) return "n/a";
  char buf[32];
  const double a = std::fabs(v);
  if (a >= 1e-3 && a < 1e5) {
    // Fixed notation with `digits` significant digits, trailing zeros trimmed.
    const int decimals = std::max(0, digits - 1 - static_cast<int>(std::floor(std::log10(a))));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    std::string s = buf;
    if (s.find('.') != std::string::npos) {
      while (s.back() == '0') s.pop_back();
      if (s.back() == '.') s.pop_back();
    }
    return s;
  }
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::vector<ColourBarTick> ColourScale::ticks(int max_ticks) const {
  std::vector<ColourBarTick> out;
  switch (kind) {
    case ScaleKind::Log10: {
      const int first = static_cast<int>(std::ceil(lo - 1e-9));
      const int last = static_cast<int>(std::floor(hi + 1e-9));
      const int step = std::max(1, static_cast<int>(std::ceil((last - first + 1) / double(std::max(1, max_ticks)))));
      for (int e = first; e <= last; e += step)
        out.push_back({static_cast<float>((e - lo) / (hi - lo)), format_decade(e)});
      break;
    }
    case ScaleKind::Linear: {
      const double step = nice_step(hi - lo, max_ticks);
      for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
        out.push_back({static_cast<float>(to_t(v)), format_number(std::fabs(v) < 1e-9 * step ? 0.0 : v)});
      break;
    }
    case ScaleKind::Symmetric: {
      const double step = nice_step(2 * hi, max_ticks);
      for (double v = -std::floor(hi / step + 1e-9) * step; v <= hi + 1e-9 * step; v += step) {
        const double vv = std::fabs(v) < 1e-9 * step ? 0.0 : v;
        std::string label = vv > 0 ? "+" : "";  // (not "+" + str: GCC 12 -Wrestrict false positive)
        label += format_number(vv);
        out.push_back({static_cast<float>(to_t(vv)), std::move(label)});
      }
      break;
    }
  }
  return out;
}

}  // namespace gp::render
