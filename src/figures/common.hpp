// Helpers shared by the figure builders.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "figures/config.hpp"
#include "figures/plot.hpp"
#include "figures/runs.hpp"
#include "run/simulation.hpp"

namespace gp::figures {

using json = nlohmann::json;

// JSON has no NaN: unknown numbers are written as null.
json num(double x);

// UTF-8 marker glyph number i (cycles).
std::string marker(int i);

// Measured c(z) of a run as markers.
plot::Series speed_points(const Simulation& sim, const std::string& label, plot::Colour colour, const std::string& glyph,
                          double scale = 1.0);

// A z^p over [z0, z1] as a line.
plot::Series power_line(double A, double p, double z0, double z1, const std::string& label, plot::Colour colour,
                        int line_style = 1);

// Depths of sim's speed profile inside [from, to], and c there.
void profile_in_range(const Simulation& sim, double from, double to, std::vector<double>& z, std::vector<double>& c);

// s cut into pieces at the points a panel cannot draw (NaN, or y ≤ 0 on a log axis), so that no
// line joins across them; the first piece keeps the label.
std::vector<plot::Series> split_at_gaps(const plot::Series& s, bool logy);

// Multiplies the y values (and error bars) of a panel's series by the power of ten that brings the
// largest |y| into 1–10, and writes the factor into the y label, "(quantity) × 10^k" (PLplot would
// otherwise print its own "×10^k" above the axis, over the panel's title).
void scale_to_decade(plot::Panel& p, const std::string& quantity);

// One figure's output: its PNG and the numbers that go into figures.json.
struct FigureResult {
  std::string key;   // "fig3"
  std::string file;  // "fig3_c_vs_z_1d_n2.5.png"
  json numbers;
};

void write_png(const plot::Figure& f, const std::filesystem::path& dir, const std::string& file);

}  // namespace gp::figures
