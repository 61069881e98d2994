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

// Tukey window at sample j of N: cosine tapers over a fraction r of the length.
double tukey(std::size_t j, std::size_t N, double r) {
  if (N < 2 || r <= 0) return 1.0;
  const double x = double(j) / double(N - 1), h = 0.5 * std::min(1.0, r);
  if (x < h) return 0.5 * (1.0 - std::cos(M_PI * x / h));
  if (x > 1.0 - h) return 0.5 * (1.0 - std::cos(M_PI * (1.0 - x) / h));
  return 1.0;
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

PowerSpectrum windowed_power_spectrum(const std::vector<double>& v, double dt, const SpectrumWindow& win) {
  PowerSpectrum out;
  if (win.from >= v.size()) return out;
  const std::size_t N = win.count ? std::min(win.count, v.size() - win.from) : v.size() - win.from;
  if (N < 4) return out;
  const std::size_t M = N * std::size_t(std::max(1, win.pad));
  std::vector<double> w(N);
  double w2 = 0.0, wsum = 0.0, mean = 0.0;
  for (std::size_t j = 0; j < N; ++j) {
    w[j] = tukey(j, N, win.taper);
    w2 += w[j] * w[j], wsum += w[j], mean += w[j] * v[win.from + j];
  }
  mean = win.remove_mean && wsum > 0 ? mean / wsum : 0.0;
  double* in = fftw_alloc_real(M);
  fftw_complex* spec = fftw_alloc_complex(M / 2 + 1);
  fftw_plan plan;
  {
    std::lock_guard<std::mutex> lock(planner_mutex());
    plan = fftw_plan_dft_r2c_1d(int(M), in, spec, FFTW_ESTIMATE);
  }
  for (std::size_t j = 0; j < M; ++j) in[j] = j < N ? w[j] * (v[win.from + j] - mean) : 0.0;
  fftw_execute(plan);
  out.d_omega = 2.0 * M_PI / (double(M) * dt);
  // Parseval: Σ_k |V_k|² Δω over all M frequencies = 2π Δt Σ_j (w_j v_j)², so the
  // one-sided P_k = 2 |V_k|² / (2π Δt Σ w²) (k = 0 and Nyquist not doubled) has
  // Σ_k P_k Δω = Σ (w v)² / Σ w², the windowed mean of v², whatever the padding.
  const double norm = dt * dt / (2.0 * M_PI * dt * w2);
  for (std::size_t k = 0; k <= M / 2; ++k) {
    double p = (spec[k][0] * spec[k][0] + spec[k][1] * spec[k][1]) * norm;
    if (k > 0 && 2 * k < M) p *= 2.0;  // fold the negative frequencies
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

PowerSpectrum velocity_power_spectrum(const std::vector<double>& v, double dt, std::size_t from, std::size_t count) {
  return windowed_power_spectrum(v, dt, SpectrumWindow{from, count, 1.0, false, 1});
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
  const double target = fraction * total;
  double acc = 0.0;
  for (std::size_t k = 0; k < p.power.size(); ++k) {
    if (acc + p.power[k] >= target && p.power[k] > 0) {
      // Bin k holds ω_k ± Δω/2 (bin 0 only its upper half): interpolate inside it.
      const double lo = k == 0 ? 0.0 : p.omega[k] - 0.5 * p.d_omega, hi = p.omega[k] + 0.5 * p.d_omega;
      return lo + (hi - lo) * (target - acc) / p.power[k];
    }
    acc += p.power[k];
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

PulsePassage locate_pulse(const std::vector<double>& v, double dt, double half_widths) {
  PulsePassage p;
  if (v.size() < 8) return p;
  for (std::size_t j = 1; j < v.size(); ++j)
    if (std::fabs(v[j]) > std::fabs(v[p.peak])) p.peak = j;
  const double half = 0.5 * std::fabs(v[p.peak]);
  if (!(half > 0)) return p;
  // Half-maximum crossings on either side, interpolated linearly between samples.
  auto crossing = [&](int step) {
    std::size_t j = p.peak;
    while (true) {
      const std::size_t k = j + step;
      if (k >= v.size()) return double(j);  // ran off the record (k wrapped or passed the end)
      if (std::fabs(v[k]) < half) return double(j) + step * (std::fabs(v[j]) - half) / (std::fabs(v[j]) - std::fabs(v[k]));
      j = k;
    }
  };
  const double lo = crossing(-1), hi = crossing(+1);
  p.fwhm = (hi - lo) * dt;
  const double H = half_widths * std::max(hi - lo, 1.0);  // samples
  const double b = double(p.peak) - H, e = double(p.peak) + H + 1;
  p.clipped = b < 0 || e > double(v.size());
  p.begin = std::size_t(std::max(0.0, std::floor(b)));
  p.end = std::size_t(std::min(double(v.size()), std::ceil(e)));
  p.found = p.end > p.begin + 4;
  return p;
}

PassageSpectra passage_spectra(const std::vector<double>& v, double dt, int pad) {
  PassageSpectra out;
  out.passage = locate_pulse(v, dt);
  const auto& ps = out.passage;
  if (!ps.found) return out;
  // The pulse: no mean removed — its ω → 0 limit, |∫v dt|², is the grain's net displacement, a
  // property of the pulse; the window is flat where the pulse is and ~0 at its ends.
  out.pulse = windowed_power_spectrum(v, dt, SpectrumWindow{ps.begin, ps.end - ps.begin, kPassageTaper, false, pad});
  out.pulse.normalise();
  for (std::size_t j = ps.begin; j < ps.end; ++j) out.pulse_energy += v[j] * v[j] * dt;
  const double tau = std::max(ps.fwhm, dt), wake_time = double(v.size() - ps.end) * dt;
  if (v.size() > ps.end && wake_time >= kWakeMinWidths * tau) {
    double mean = 0.0;
    for (std::size_t j = ps.end; j < v.size(); ++j) mean += v[j];
    out.wake_mean = mean / double(v.size() - ps.end);
    for (std::size_t j = ps.end; j < v.size(); ++j) out.wake_energy += (v[j] - out.wake_mean) * (v[j] - out.wake_mean) * dt;
    out.wake = windowed_power_spectrum(v, dt, SpectrumWindow{ps.end, 0, 2.0 * kWakeTaperWidths * tau / wake_time, true, 1});
    out.wake.normalise();
  }
  return out;
}

}  // namespace gp
