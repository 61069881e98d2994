// Small fits behind the void and mass-defect figures.
#pragma once

#include <vector>

namespace gp {

// c = A z^p with the exponent p held fixed: ln A = mean(ln c − p ln z), with
// its standard error. Holding p fixed keeps A comparable between columns (a
// free exponent trades off against the prefactor).
struct FixedExponentPrefactor {
  double A = 0, A_err = 0;
  int points = 0;
};
FixedExponentPrefactor prefactor_at_fixed_exponent(const std::vector<double>& z, const std::vector<double>& c, double p);

// Ordinary least squares y = intercept + slope x, with R² and standard errors.
struct LinearFit {
  double slope = 0, intercept = 0, r2 = 0, slope_err = 0, intercept_err = 0;
  int points = 0;
};
LinearFit linear_fit(const std::vector<double>& x, const std::vector<double>& y);

// Spread of several curves sampled at the same depths: at each depth,
// (max − min)/mean over the curves; returns the largest and the RMS over depths.
struct CurveSpread {
  double max_rel = 0, rms_rel = 0;
  int depths = 0;
};
CurveSpread curve_spread(const std::vector<std::vector<double>>& curves);

}  // namespace gp
