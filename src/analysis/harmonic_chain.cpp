#include "analysis/harmonic_chain.hpp"

#include <cmath>
#include <random>

namespace gp {

PowerSpectrum thermal_harmonic_chain_spectrum(double omega0, int N, int probes, double duration, std::uint64_t seed) {
  const double w2 = omega0 * omega0;
  const double dt = 0.05 / omega0;  // ω_max dt = 0.1: phase error negligible for the shape
  const int steps = int(std::ceil(duration / dt));
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<double> u(N, 0.0), v(N), a(N, 0.0);
  for (double& x : v) x = gauss(rng);
  std::vector<std::vector<double>> rec(probes);
  auto accel = [&] {
    for (int i = 0; i < N; ++i) a[i] = w2 * (u[(i + 1) % N] + u[(i + N - 1) % N] - 2.0 * u[i]);
  };
  accel();
  for (int s = 0; s < steps; ++s) {
    for (int p = 0; p < probes; ++p) rec[p].push_back(v[(p * N) / probes]);
    for (int i = 0; i < N; ++i) v[i] += 0.5 * dt * a[i], u[i] += dt * v[i];
    accel();
    for (int i = 0; i < N; ++i) v[i] += 0.5 * dt * a[i];
  }
  PowerSpectrum avg;
  for (int p = 0; p < probes; ++p) {
    PowerSpectrum s = velocity_power_spectrum(rec[p], dt);
    if (avg.power.empty()) avg = s;
    else
      for (std::size_t k = 0; k < s.power.size(); ++k) avg.power[k] += s.power[k];
  }
  avg.normalise();
  return avg;
}

}  // namespace gp
