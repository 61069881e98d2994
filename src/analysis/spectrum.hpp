// Velocity power spectra |v(ω)|² of single grains (paper Sec. III A 3), by FFTW.
//
// Normalisation (stated once, used everywhere): the trace v_j, j = 0..N−1,
// sampled every Δt, is multiplied by a Hann window w_j, transformed,
// V(ω_k) = Δt Σ_j w_j v_j e^{−i ω_k t_j}, ω_k = 2π k/(N Δt), and the
// one-sided periodogram P(ω_k) = |V(ω_k)|² / (π Σ_j w_j² Δt) is returned, so
// that ∫_0^{ω_Nyquist} P dω equals the windowed mean of v² (Parseval). Shape
// comparisons use P divided by its integral (unit area).
//
// The harmonic-chain form (Eq. 16) with ω0 = sqrt(k/m) is 1/sqrt(4ω0² − ω²)
// on 0 < ω < 2ω0 and zero above; unit-area form (2/π)/sqrt(4ω0² − ω²).
#pragma once

#include <cstddef>
#include <vector>

namespace gp {

struct PowerSpectrum {
  std::vector<double> omega, power;  // ω_k and P(ω_k), k = 0..N/2
  double d_omega = 0;
  double integral() const;           // ∫ P dω (trapezoid-free sum P Δω)
  void normalise();                  // to unit area
};

// Spectrum of v[from, from+count) sampled every dt (count = 0: to the end).
PowerSpectrum velocity_power_spectrum(const std::vector<double>& v, double dt, std::size_t from = 0,
                                      std::size_t count = 0);

// Unit-area harmonic-chain spectrum (2/π)/sqrt(4ω0² − ω²), 0 above 2ω0.
double harmonic_chain_spectrum(double omega, double omega0);

// Daniell smoothing: the mean of P over consecutive bands of width ≥ `width`
// (a raw periodogram scatters ~100 % from bin to bin); keeps unit area.
PowerSpectrum band_average(const PowerSpectrum& p, double width);

// Fraction of the power at ω > omega.
double power_fraction_above(const PowerSpectrum& p, double omega);
// Smallest ω below which `fraction` of the power lies.
double frequency_containing(const PowerSpectrum& p, double fraction);

// First index where |v| exceeds threshold × max |v| (the pulse's arrival).
std::size_t first_significant_sample(const std::vector<double>& v, double threshold = 1e-3);

}  // namespace gp
