// `grainpulse figures`: the paper's Figs. 1–11 regenerated from fresh runs.
//
// Each figure_* function reads finished runs from the RunSet, draws one PNG
// and returns the numbers that go into figures.json beside the paper's.
#pragma once

#include <filesystem>

#include "figures/common.hpp"

namespace gp::figures {

FigureResult figure_void_picture(const FigureConfig&, const RunSet&, const std::filesystem::path& dir);   // Fig. 1
FigureResult figure_ke_profile(const FigureConfig&, const RunSet&, const std::filesystem::path& dir);    // Fig. 2
FigureResult figure_speed(int fig, int dim, double n, const FigureConfig&, const RunSet&,
                          const std::filesystem::path& dir);                                             // Figs. 3–6
FigureResult figure_shock(const FigureConfig&, const RunSet&, const std::filesystem::path& dir);         // Fig. 7
FigureResult figure_spectra(const FigureConfig&, const RunSet&, const std::filesystem::path& dir);       // Fig. 8
FigureResult figure_voids(const FigureConfig&, const RunSet&, const std::filesystem::path& dir);         // Fig. 9
FigureResult figure_mass_picture(const FigureConfig&, const RunSet&, const std::filesystem::path& dir);  // Fig. 10
FigureResult figure_mass_collapse(const FigureConfig&, const RunSet&, const std::filesystem::path& dir); // Fig. 11

struct FiguresOptions {
  std::filesystem::path out = "figures";
  bool quick = false;
  int jobs = 2;
  bool quiet = false;
};

// Runs everything, writes DIR/fig*.png and DIR/figures.json. Returns the process exit code.
int figures_command(const FiguresOptions& opt);

}  // namespace gp::figures
