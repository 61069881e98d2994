#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "analysis/exponential_fit.hpp"
#include "observers/speed_profile.hpp"

using namespace gp;

namespace {
const double B0 = 0.04107, B[3] = {0.2519, 0.4527, 0.8019}, D[3] = {0.0003244, 0.001911, 0.01019};
double eq14(double z) {
  double v = B0;
  for (int k = 0; k < 3; ++k) v += B[k] * std::exp(-D[k] * z);
  return v;
}
}  // namespace

TEST_CASE("LM fit recovers the parameters of noise-free synthetic ξ(z) (Eq. 14, 100–10 000) to 1e-6") {
  const auto z = log_spaced_depths(100, 10000, 16);
  std::vector<double> y;
  for (double x : z) y.push_back(eq14(x));
  const auto f = fit_exponential_sum(z, y, 3);
  INFO(f.status);
  REQUIRE(f.ok);
  CHECK(f.b0 == Approx(B0).epsilon(1e-6));
  for (int k = 0; k < 3; ++k) {
    CHECK(f.b[k] == Approx(B[k]).epsilon(1e-6));
    CHECK(f.d[k] == Approx(D[k]).epsilon(1e-6));
  }
  CHECK(f.alpha[0] == Approx(B[1] / B[0]).epsilon(1e-6));
  CHECK(f.beta[1] == Approx(D[2] / D[1]).epsilon(1e-6));
}

TEST_CASE("LM fit with noise σ = 0.003: parameters within 4σ of their reported uncertainty, and the uncertainties are honest") {
  const auto z = log_spaced_depths(100, 10000, 16);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.003);
  int within_1sigma = 0, total = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> y;
    for (double x : z) y.push_back(eq14(x) + noise(rng));
    const auto f = fit_exponential_sum(z, y, 3);
    INFO("trial " << trial << ": " << f.status);
    REQUIRE(f.ok);
    CHECK(std::fabs(f.b0 - B0) < 4 * f.b0_err);
    within_1sigma += std::fabs(f.b0 - B0) < f.b0_err;
    ++total;
    for (int k = 0; k < 3; ++k) {
      CHECK(std::fabs(f.b[k] - B[k]) < 4 * f.b_err[k]);
      CHECK(std::fabs(f.d[k] - D[k]) < 4 * f.d_err[k]);
      within_1sigma += std::fabs(f.d[k] - D[k]) < f.d_err[k];
      ++total;
    }
    CHECK(f.rms == Approx(0.003).epsilon(0.35));
  }
  // For Gaussian errors 68 % lie within 1σ; a covariance off by 2× would give ~38 % or ~95 %.
  const double frac = double(within_1sigma) / total;
  INFO("fraction within 1σ: " << frac);
  CHECK(frac > 0.5);
  CHECK(frac < 0.85);
}
