// `grainpulse figures`: the paper's Figs. 1–11 regenerated from fresh runs.
//
// Each figure_* function reads finished runs from the RunSet, draws one PNG
// and returns the numbers that go into figures.json beside the paper's.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "figures/common.hpp"
#include "observers/snapshot.hpp"

namespace gp::figures {

// A column at rest, drawn by the project's renderer (render/) for Figs. 1 and 10.
struct ColumnPicture {
  ColumnSnapshot snapshot;
  std::string title;
};
// Draws the top `rows` rows of each column side by side into one PNG. The CLI
// supplies it when grainpulse is built with render/ (the figures library does
// not link GL); when empty, the pictures are drawn as PLplot discs instead.
using ColumnRenderer = std::function<void(const std::vector<ColumnPicture>&, int rows, const std::filesystem::path&)>;

FigureResult figure_void_picture(const FigureConfig&, const RunSet&, const std::filesystem::path& dir,
                                 const ColumnRenderer& renderer);                                       // Fig. 1
FigureResult figure_ke_profile(const FigureConfig&, const RunSet&, const std::filesystem::path& dir);    // Fig. 2
FigureResult figure_speed(int fig, int dim, double n, const FigureConfig&, const RunSet&,
                          const std::filesystem::path& dir);                                             // Figs. 3–6
FigureResult figure_shock(const FigureConfig&, const RunSet&, const std::filesystem::path& dir);         // Fig. 7
FigureResult figure_spectra(const FigureConfig&, const RunSet&, const std::filesystem::path& dir);       // Fig. 8
FigureResult figure_void_prefactor(const FigureConfig&, const RunSet&, const std::filesystem::path& dir); // Fig. 9
FigureResult figure_mass_picture(const FigureConfig&, const RunSet&, const std::filesystem::path& dir,
                                 const ColumnRenderer& renderer);                                       // Fig. 10
FigureResult figure_mass_collapse(const FigureConfig&, const RunSet&, const std::filesystem::path& dir); // Fig. 11
// Beyond the paper's figures (issue 19): Figs. 3–6 in one unit of distance; weak-pulse slopes for
// n = 5/2, 3, 6, 10; Figs. 5, 6 and 9 with sideways noise; light and heavy mass defects.
FigureResult figure_speed_same_units(const FigureConfig&, const RunSet&, const std::filesystem::path& dir);
FigureResult figure_slopes(const FigureConfig&, const RunSet&, const std::filesystem::path& dir);
FigureResult figure_noise_2d(const FigureConfig&, const RunSet&, const std::filesystem::path& dir);
FigureResult figure_voids_noise(const FigureConfig&, const RunSet&, const std::filesystem::path& dir);
FigureResult figure_mass_ratios(const FigureConfig&, const RunSet&, const std::filesystem::path& dir);
// Beyond the paper (issue 14): 3D c(z) for n = 5/2 and 6, the c0 prefactors of 1D/2D/3D, 3D voids.
FigureResult figure_3d(const FigureConfig&, const RunSet&, const std::filesystem::path& dir);

struct FiguresOptions {
  std::filesystem::path out = "figures";
  bool quick = false;
  int jobs = 2;
  bool quiet = false;
  ColumnRenderer render_columns;  // empty: PLplot discs for the column pictures
};

// Runs everything, writes DIR/fig*.png and DIR/figures.json. Returns the process exit code.
int figures_command(const FiguresOptions& opt);

}  // namespace gp::figures
