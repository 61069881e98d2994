// A minimal log–log line plot to PNG (PLplot, pngcairo driver): one or more
// panels side by side, one line with markers per series, and a legend.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace gp {

struct PlotSeries {
  std::string label;
  std::array<int, 3> rgb{0, 0, 0};
  std::vector<double> x, y;  // positive values; non-positive or non-finite points are skipped
  std::string end_label;     // written next to the series' first usable point ("" = none)
};

enum class LegendCorner { LowerLeft, UpperLeft, LowerRight, UpperRight, None };

struct PlotPanel {
  std::string title, xlabel, ylabel;
  std::vector<PlotSeries> series;
  LegendCorner legend = LegendCorner::UpperRight;  // put it where the lines are not
};

// Writes the panels (left to right) to path atomically. Throws std::runtime_error on failure.
void write_loglog_png(const std::filesystem::path& path, const std::vector<PlotPanel>& panels, int width = 1500,
                      int height = 620);

}  // namespace gp
