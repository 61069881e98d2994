#include "figures/common.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace gp::figures {

json num(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

std::string marker(int i) {
  static const char* glyphs[] = {"●", "■", "▲", "◆", "▼", "○", "□", "△"};
  return glyphs[((i % 8) + 8) % 8];
}

plot::Series speed_points(const Simulation& sim, const std::string& label, plot::Colour colour, const std::string& glyph,
                          double scale) {
  plot::Series s;
  s.label = label;
  s.style = plot::Style::Markers;
  s.colour = colour;
  s.marker = glyph;
  for (const auto& p : sim.speed_profile()) {
    s.x.push_back(p.depth);
    s.y.push_back(scale * p.c);
  }
  return s;
}

plot::Series power_line(double A, double p, double z0, double z1, const std::string& label, plot::Colour colour,
                        int line_style) {
  plot::Series s;
  s.label = label;
  s.colour = colour;
  s.line_style = line_style;
  for (int i = 0; i <= 50; ++i) {
    const double z = z0 * std::pow(z1 / z0, i / 50.0);
    s.x.push_back(z);
    s.y.push_back(A * std::pow(z, p));
  }
  return s;
}

void profile_in_range(const Simulation& sim, double from, double to, std::vector<double>& z, std::vector<double>& c) {
  z.clear(), c.clear();
  for (const auto& p : sim.speed_profile())
    if (p.depth >= from * 0.999 && p.depth <= to * 1.001 && std::isfinite(p.c)) z.push_back(p.depth), c.push_back(p.c);
}

std::vector<plot::Series> split_at_gaps(const plot::Series& s, bool logy) {
  std::vector<plot::Series> pieces;
  plot::Series piece = s;
  piece.x.clear(), piece.y.clear();
  auto flush = [&] {
    if (!piece.x.empty()) pieces.push_back(piece), piece.label.clear();
    piece.x.clear(), piece.y.clear();
  };
  for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && (!logy || s.y[i] > 0)) piece.x.push_back(s.x[i]), piece.y.push_back(s.y[i]);
    else flush();
  }
  flush();
  return pieces;
}

void scale_to_decade(plot::Panel& p, const std::string& quantity) {
  double big = 0;
  for (const auto& s : p.series)
    for (double y : s.y)
      if (std::isfinite(y)) big = std::max(big, std::fabs(y));
  const int k = big > 0 ? int(std::floor(std::log10(big))) : 0;
  const double f = std::pow(10.0, -k);
  for (auto& s : p.series) {
    for (auto& y : s.y) y *= f;
    for (auto& e : s.y_err) e *= f;
  }
  p.ylabel = k == 0 ? quantity : fmt::format("({}) × 10#u{}#d", quantity, -k);
}

void write_png(const plot::Figure& f, const std::filesystem::path& dir, const std::string& file) {
  plot::save_png(f, dir / file);
}

}  // namespace gp::figures
