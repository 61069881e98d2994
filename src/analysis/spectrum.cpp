#include "analysis/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>

#include <fftw3.h>

namespace gp {

namespace {
// FFTW's planner is not thread-safe; execution of distinct plans is.
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

double PowerSpectrum::integral() const {
  double s = 0.0;
  for (double p : power) s += p;
  return s * d_omega;
}

void PowerSpectrum::normalise() {
  const double a = integral();
  if (a > 0)
    for (double& p : power) p /= a;
}

PowerSpectrum velocity_power_spectrum(const std::vector<double>& v, double dt, std::size_t from, std::size_t count) {
  PowerSpectrum out;
  if (from >= v.size()) return out;
  const std::size_t N = count ? std::min(count, v.size() - from) : v.size() - from;
  if (N < 4) return out;
  double* in = fftw_alloc_real(N);
  fftw_complex* spec = fftw_alloc_complex(N / 2 + 1);
  fftw_plan plan;
  {
    std::lock_guard<std::mutex> lock(planner_mutex());
    plan = fftw_plan_dft_r2c_1d(int(N), in, spec, FFTW_ESTIMATE);
  }
  double w2 = 0.0;
  for (std::size_t j = 0; j < N; ++j) {
    const double w = 0.5 * (1.0 - std::cos(2.0 * M_PI * double(j) / double(N - 1)));  // Hann
    in[j] = w * v[from + j];
    w2 += w * w;
  }
  fftw_execute(plan);
  out.d_omega = 2.0 * M_PI / (double(N) * dt);
  // Parseval: Σ_k |V_k|² Δω over all N frequencies = 2π Δt Σ_j (w_j v_j)², so the
  // one-sided P_k = 2 |V_k|² / (2π Δt Σ w²) (k = 0 and Nyquist not doubled) has
  // Σ_k P_k Δω = Σ (w v)² / Σ w², the windowed mean of v².
  const double norm = dt * dt / (2.0 * M_PI * dt * w2);
  for (std::size_t k = 0; k <= N / 2; ++k) {
    double p = (spec[k][0] * spec[k][0] + spec[k][1] * spec[k][1]) * norm;
    if (k > 0 && 2 * k < N) p *= 2.0;  // fold the negative frequencies
    out.omega.push_back(double(k) * out.d_omega);
    out.power.push_back(p);
  }
  {
    std::lock_guard<std::mutex> lock(planner_mutex());
    fftw_destroy_plan(plan);
  }
  fftw_free(in);
  fftw_free(spec);
  return out;
}

PowerSpectrum band_average(const PowerSpectrum& p, double width) {
  PowerSpectrum out;
  if (p.power.empty()) return out;
  const std::size_t m = std::max<std::size_t>(1, std::size_t(std::ceil(width / p.d_omega)));
  out.d_omega = p.d_omega * double(m);
  for (std::size_t k = 0; k + m <= p.power.size(); k += m) {
    double sum = 0.0, w = 0.0;
    for (std::size_t j = k; j < k + m; ++j) sum += p.power[j], w += p.omega[j];
    out.omega.push_back(w / double(m));
    out.power.push_back(sum / double(m));
  }
  return out;
}

double harmonic_chain_spectrum(double omega, double omega0) {
  const double c = 4.0 * omega0 * omega0 - omega * omega;
  return (omega >= 0 && c > 0) ? (2.0 / M_PI) / std::sqrt(c) : 0.0;
}

double power_fraction_above(const PowerSpectrum& p, double omega) {
  double total = 0.0, above = 0.0;
  for (std::size_t k = 0; k < p.power.size(); ++k) {
    total += p.power[k];
    if (p.omega[k] > omega) above += p.power[k];
  }
  return total > 0 ? above / total : 0.0;
}

double frequency_containing(const PowerSpectrum& p, double fraction) {
  double total = 0.0;
  for (double x : p.power) total += x;
  double acc = 0.0;
  for (std::size_t k = 0; k < p.power.size(); ++k) {
    acc += p.power[k];
    if (acc >= fraction * total) return p.omega[k];
  }
  return p.omega.empty() ? 0.0 : p.omega.back();
}

std::size_t first_significant_sample(const std::vector<double>& v, double threshold) {
  double vmax = 0.0;
  for (double x : v) vmax = std::max(vmax, std::fabs(x));
  for (std::size_t j = 0; j < v.size(); ++j)
    if (std::fabs(v[j]) > threshold * vmax) return j;
  return v.size();
}

}  // namespace gp
