// Finding an echo in a surface signal, and turning its round-trip time into a depth (grainpulse sound).
//
// Both methods look at a residual r(t) and find the echo as its first lobe — a run of samples of one sign
// above the detection threshold — whose peak reaches kLobeFraction of the largest |r|; the echo's time
// is that lobe's peak, its polarity that lobe's sign. A heavy object sends the velocity back with the
// opposite sign of the incident (r_v = (1 − √μ)/(1 + √μ) < 0, physics.md): the incident moves the surface
// down (v < 0), so a heavy echo's first lobe is positive, a light one's negative.
//
//   difference: r = v − v_ref, the same column without its objects (same dt, same samples): exact, zero
//               until something the objects did reaches the sensor.
//   raw:        r = v − trend, the trend a running median over [t (1 − kTrendSpan), t (1 + kTrendSpan)]: the
//               direct signal's tail is self-similar, varying on time scales of the order of t itself, while
//               an echo lasts its pulse's duration, a small fraction of its arrival time.
//
// Threshold: the noise floor measured on the residual itself, σ = 1.4826 · median |r − median r|, times the
// k at which Gaussian noise of that σ crosses it with probability kFalseAlarm in the window's samples.
//   difference: σ over the whole listening window (robust to the echo, which fills a small part of it). A
//               residual exactly zero over most of it (a column less itself) has σ = 0: the floor is then
//               the signal's own round-off, kRoundOff ε max|v|.
//   raw:        σ over the trailing window [kTrailFrom t, kTrailTo t] before each sample: the direct signal's
//               ringing decays, so what it was a little earlier bounds what it is now (measured: a pristine
//               column's raw residual is ringing, ~6e-3 of the kick at t = 0.2, which a σ over the whole
//               window — set by the quiet late part — would call an echo).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace gp::echo {

inline constexpr double kLobeFraction = 0.1;  // the dispersive precursor ahead of a pulse stays below this
inline constexpr double kTrendSpan = 0.25;
inline constexpr double kFalseAlarm = 1e-3;
inline constexpr double kTrailFrom = 0.5, kTrailTo = 0.9;
inline constexpr double kRoundOff = 64.0;
// The raw method listens from twice the time of the shot's last ringing extremum — the first extremum of v
// after which v stays monotone kRingingGap times as long as it took to get there (a receiver's blanking
// after the shot; before it, the direct motion is all it hears). Measured in 1D (v = 0.01): the ringing's
// extrema at t = 0.12, 0.27, 0.39, each gap under 2.4× the last time, then a monotone tail until the echo.
inline constexpr double kRingingGap = 4.0;

struct Pick {
  bool detected = false;
  double time = 0;          // the echo's first lobe's peak
  double amplitude = 0;     // r there (signed)
  int polarity = 0;         // +1 / −1: the lobe's sign
  double onset = 0;         // the lobe's first sample above threshold
  double noise = 0;         // σ of the residual
  double threshold = 0;     // what a sample had to exceed
  double listen_from = 0;   // start of the window searched
  double peak_residual = 0; // largest |r| in the window (≤ threshold: nothing detected)
};

// k with N erfc(k/√2) = p: the threshold (in σ) that N Gaussian samples cross with probability ≈ p.
double gaussian_threshold(std::size_t samples, double p = kFalseAlarm);

// The first lobe of r over samples with t ≥ t_from; floor_abs is the least threshold (the round-off floor).
Pick first_lobe(const std::vector<double>& t, const std::vector<double>& r, double t_from, double floor_abs);

// The two methods on a sensor's velocity v (and the reference's v_ref) sampled at times t.
Pick in_difference(const std::vector<double>& t, const std::vector<double>& v, const std::vector<double>& v_ref,
                   double t_from);
Pick in_raw(const std::vector<double>& t, const std::vector<double>& v, std::vector<double>* trend_out = nullptr);

// The raw method's trend (running median over t (1 ± kTrendSpan), on a log-spaced grid, interpolated).
std::vector<double> median_trend(const std::vector<double>& t, const std::vector<double>& v);

// One-way travel time from the surface to each integer depth 0..max_depth for the speed c(z) (depth per time),
// c ∝ z^p near z = 0 (p the power-law exponent): the first grain analytically, then Simpson's rule.
std::vector<double> travel_times(const std::function<double(double)>& c, int max_depth, double p);

// The depth whose round trip 2 T(D) takes t_echo, with T the one-way times by integer depth (linear between
// depths; NaN entries — depths the reference front has not timed — end the table). NaN if t_echo is beyond it.
double depth_for_round_trip(const std::vector<double>& one_way, double t_echo);

}  // namespace gp::echo
