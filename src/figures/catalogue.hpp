// Every run the figures need, named once, so figures share runs (the
// pristine 2D defect-size column is ε = 0 in Fig. 9 and m̄ = 1 in Fig. 11).
#pragma once

#include <string>
#include <vector>

#include "figures/config.hpp"
#include "figures/runs.hpp"

namespace gp::figures {

std::string speed_run(int dim, double n, double v);        // Figs. 3–6 (dim 3: the 3D figure)
// The 3D figure's void columns (eps = 0: the pristine column of that cross-section, whatever the seed).
std::string void_3d_run(double eps, int seed);
std::string shock_run(int dim, double n, double a, double v);  // Figs. 7, 7b–d; v = 0 is the weak reference
std::string spectra_run(int dim);                              // Figs. 8 (1D), 8b (2D)
std::string void_run(double eps);                          // Figs. 1, 9 (eps = 0: pristine)
// Fig. 9's void study: column `column` of c.void_columns at void fraction eps, placement seed
// (eps = 0: the column's pristine run, whatever the seed). The first column's seed-1 runs are void_run(eps).
std::string void_study_run(const FigureConfig& c, std::size_t column, double eps, int seed);
std::string zero_mass_run(double eps);                     // Fig. 9: the zero-mass-defect model of voids
std::string ke_profile_run();                              // Fig. 2
std::string ke_profile_pristine_run();                     // Fig. 2, the pristine column for comparison
// Figs. 10, 11 and the mass-ratio study (fraction 0: pristine; ratio 2 keeps the names of Figs. 10, 11).
std::string mass_run(int dim, double fraction, double ratio = 2.0);
// Figs. 5, 6 with sideways noise (2D, weak kick): `rows` tells the short comparison column apart;
// amplitude 0 names the symmetric run of that column (for rows_2d: speed_run(2, n, kWeakV)).
std::string speed_noise_run(double n, double amplitude, int rows, const FigureConfig& c);
// Fig. 9's void columns with sideways noise (eps = 0: the pristine defect-size column).
std::string void_noise_run(double eps, double amplitude);

// The a of the weak-pulse runs for each n: 1e4 for n = 5/2 and 3 (the project's scenes), 1e8 for
// n = 6, 1e13 for n = 10. Larger n needs a larger a to keep the compaction δ_max = (m g N/(a n))^(1/(n−1))
// of a 10^4-grain column ≪ r_c/2: n = 6 at 1e8 and n = 10 at 1e13 both compact by δ_max ≈ 0.045 r_c
// (n = 5/2 at 1e4: 0.025). For n = 10 a smaller a is a stronger kick relative to the static load
// (the surface contact's ½ m v² = a δ^n against δ_max), a larger one a weaker, i.e. less compacted,
// column whose kick is relatively stronger: Π = v² a^(1/(n−1)) / g^(n/(n−1)) = 0.46 at 1e13. a = 1e11
// draws the scene's warning (δ_max + δ_impact = 0.107 r_c ≥ 0.1 r_c); 1e12 is 0.083.
double speed_a(double n);
// Fig. 7: a = 3.6e5 reproduces Eq. (14) (physics.md: Π = v² a^(1/(n−1)) / g^(n/(n−1)) ≈ 6e5 at v = 1);
// the paper does not state a, so this is a calibration, not a check.
constexpr double kShockN = 3.0, kShockA = 3.6e5, kShockAProject = 1e4, kWeakV = 0.01;
// The a of the shock runs for law n: a^(1/n) the same as n = 3's calibrated a = 3.6e5. A kick v into an
// uncompressed chain makes contact forces ~ a^(1/n) v^(2(n−1)/n) (m = 1), so the depth at which the
// static load m g z reaches the pulse's force, Φ = a^(1/n) v^(2(n−1)/n) / g grains, is the same for
// every n at a given v (7.1e3 at v = 1). At equal Π instead the n = 10 pulse would outweigh the static
// load to z ~ 1e5 and the v = 0.01 reference itself would be 17 % faster than c0 at z = 100 (measured).
double shock_a(double n);

std::vector<RunSpec> all_runs(const FigureConfig& c);

}  // namespace gp::figures
