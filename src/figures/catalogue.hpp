// Every run the figures need, named once, so figures share runs (the
// pristine 2D defect-size column is ε = 0 in Fig. 9 and m̄ = 1 in Fig. 11).
#pragma once

#include <string>
#include <vector>

#include "figures/config.hpp"
#include "figures/runs.hpp"

namespace gp::figures {

std::string speed_run(int dim, double n, double v);        // Figs. 3–6
std::string shock_run(double a, double v);                 // Fig. 7; v = 0 is the weak reference
std::string spectra_run();                                 // Fig. 8
std::string void_run(double eps);                          // Figs. 1, 9 (eps = 0: pristine)
// Fig. 9's void study: column `column` of c.void_columns at void fraction eps, placement seed
// (eps = 0: the column's pristine run, whatever the seed). The first column's seed-1 runs are void_run(eps).
std::string void_study_run(const FigureConfig& c, std::size_t column, double eps, int seed);
std::string zero_mass_run(double eps);                     // Fig. 9: the zero-mass-defect model of voids
std::string ke_profile_run();                              // Fig. 2
std::string ke_profile_pristine_run();                     // Fig. 2, the pristine column for comparison
std::string mass_run(int dim, double fraction);            // Figs. 10, 11 (fraction 0: pristine)

// The a of Figs. 3–6 for each n (the project's scenes): 1e4 for n = 5/2, 1e8 for n = 6.
double speed_a(double n);
// Fig. 7: a = 3.6e5 reproduces Eq. (14) (physics.md: Π = v² a^(1/(n−1)) / g^(n/(n−1)) ≈ 6e5).
constexpr double kShockN = 3.0, kShockA = 3.6e5, kShockAProject = 1e4, kWeakV = 0.01;

std::vector<RunSpec> all_runs(const FigureConfig& c);

}  // namespace gp::figures
