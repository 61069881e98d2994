// Velocity power spectra |v(ω)|² of single grains (paper Sec. III A 3), by FFTW.
//
// Normalisation (stated once, used everywhere): the trace v_j, j = 0..N−1,
// sampled every Δt, is multiplied by a window w_j (optionally after removing
// its w-weighted mean), zero-padded to M ≥ N samples, transformed,
// V(ω_k) = Δt Σ_j w_j v_j e^{−i ω_k t_j}, ω_k = 2π k/(M Δt), and the
// one-sided periodogram P(ω_k) = |V(ω_k)|² / (π Σ_j w_j² Δt) is returned, so
// that Σ_k P Δω equals the windowed mean of v² (Parseval; padding only
// samples the same transform more finely). Shape comparisons use P divided
// by its integral (unit area).
//
// Windows are Tukey windows: flat in the middle, cosine tapers over a
// fraction `taper` of the length (split between the two ends); taper = 1 is
// the Hann window, taper = 0 the rectangle.
//
// The harmonic-chain form (Eq. 16) with ω0 = sqrt(k/m) is 1/sqrt(4ω0² − ω²)
// on 0 < ω < 2ω0 and zero above; unit-area form (2/π)/sqrt(4ω0² − ω²).
#pragma once

#include <cstddef>
#include <vector>

namespace gp {

struct PowerSpectrum {
  std::vector<double> omega, power;  // ω_k and P(ω_k), k = 0..M/2
  double d_omega = 0;
  double integral() const;           // ∫ P dω (the sum P Δω)
  void normalise();                  // to unit area
};

// Which samples of a trace, and how they are weighted.
struct SpectrumWindow {
  std::size_t from = 0, count = 0;  // v[from, from + count); count = 0: to the end
  double taper = 1.0;               // Tukey taper fraction: 1 = Hann, 0 = rectangle
  bool remove_mean = false;         // subtract the window-weighted mean first (P(0) = 0)
  int pad = 1;                      // transform length ≥ pad × count (zero padding)
};

// Spectrum of one window of v sampled every dt.
PowerSpectrum windowed_power_spectrum(const std::vector<double>& v, double dt, const SpectrumWindow& w);

// Hann-windowed spectrum of v[from, from+count) (count = 0: to the end), no padding.
PowerSpectrum velocity_power_spectrum(const std::vector<double>& v, double dt, std::size_t from = 0,
                                      std::size_t count = 0);

// Unit-area harmonic-chain spectrum (2/π)/sqrt(4ω0² − ω²), 0 above 2ω0.
double harmonic_chain_spectrum(double omega, double omega0);

// Daniell smoothing: the mean of P over consecutive bands of width ≥ `width`
// (a raw periodogram scatters ~100 % from bin to bin); keeps unit area.
PowerSpectrum band_average(const PowerSpectrum& p, double width);

// Fraction of the power at ω > omega.
double power_fraction_above(const PowerSpectrum& p, double omega);
// Smallest ω below which `fraction` of the power lies (linear within the bin
// where the cumulative sum crosses it, each bin's power spread over its width).
double frequency_containing(const PowerSpectrum& p, double fraction);

// First index where |v| exceeds threshold × max |v| (the pulse's arrival).
std::size_t first_significant_sample(const std::vector<double>& v, double threshold = 1e-3);

// --- A pulse passing one grain, and the wake it leaves ---------------------
//
// The pulse is the lobe of largest |v| and what travels with it: its peak at
// t_peak, its full width at half maximum τ, and the passage
// [t_peak − H, t_peak + H] with H = kPassageHalfWidths τ. In a gravity-
// compacted chain the main lobe is followed by an overshoot of the opposite
// sign (measured at z = 100–1600, n = 5/2, v = 0.05: ±4τ around the peak hold
// 98.2–99.3 % of the trace's Σ v², ±6τ 99.3–99.5 %), so the passage window is
// flat over ±4τ and tapers to zero at ±6τ (Tukey, taper 1/3): the pulse sits
// where the window's weight is 1. The wake is everything after the passage,
// to the end of the record, with its mean removed (a slow settling of the
// column, ~1e-3 of the pulse's velocity, would otherwise hold most of its
// power below ω ~ 0.1) and tapered over 2τ at each end against leakage; a
// wake shorter than 20τ is not analysed (its spectrum would be the taper's).
inline constexpr double kPassageHalfWidths = 6.0;
inline constexpr double kPassageTaper = 1.0 / 3.0;
inline constexpr double kWakeTaperWidths = 2.0, kWakeMinWidths = 20.0;

struct PulsePassage {
  bool found = false;
  std::size_t peak = 0;          // sample of the largest |v|
  double fwhm = 0;               // time between the half-maximum crossings around the peak
  std::size_t begin = 0, end = 0;  // the passage window [begin, end), clamped to the record
  bool clipped = false;          // the record does not hold the whole passage window
};

PulsePassage locate_pulse(const std::vector<double>& v, double dt, double half_widths = kPassageHalfWidths);

struct PassageSpectra {
  PulsePassage passage;
  PowerSpectrum pulse;     // the passage window, unit area
  PowerSpectrum wake;      // after the passage to the end of the record, mean removed, unit area (empty if < 20τ)
  double pulse_energy = 0; // Σ v² dt inside the passage window (unweighted)
  double wake_energy = 0;  // Σ (v − mean)² dt after it
  double wake_mean = 0;    // the removed mean velocity of the wake (the column's slow settling)
};

// The pulse's and the wake's spectra of one grain's trace; `pad` zero-pads
// the pulse window (short: a few τ) for a finer frequency grid.
PassageSpectra passage_spectra(const std::vector<double>& v, double dt, int pad = 16);

}  // namespace gp
