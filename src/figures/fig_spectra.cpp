// Fig. 8: velocity power spectra of single grains during and after the
// passage of a pulse (1D, n = 5/2, v = 0.05), against the harmonic-chain
// form 1/sqrt(4ω0² − ω²) (Eq. 16) with ω0 = sqrt(k(δ(z))/m) from the local
// static stiffness, and against an independently simulated thermal chain.
#include "figures/figures.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "analysis/harmonic_chain.hpp"
#include "analysis/spectrum.hpp"
#include "builder/ground_state.hpp"
#include "figures/catalogue.hpp"

namespace gp::figures {

FigureResult figure_spectra(const FigureConfig& cfg, const RunSet& runs, const std::filesystem::path& dir) {
  FigureResult out;
  out.key = "fig8";
  out.file = "fig8_spectra_1d_n2.5.png";
  const Simulation& sim = runs.sim(spectra_run());
  const auto& sc = sim.scene();
  const ContactLaw law{sc.physics.n, sc.physics.a};

  plot::Panel a, b;
  a.vx0 = 0.08, a.vx1 = 0.48, b.vx0 = 0.57, b.vx1 = 0.97;
  a.vy0 = b.vy0 = 0.22, a.vy1 = b.vy1 = 0.89;
  a.logy = true;
  a.xlabel = "ω (1 / time)";
  a.ylabel = "|v(ω)|#u2#d (unit area)";
  a.title = "(a) spectra; dashes: 2ω#d0#u(z)";
  b.xlabel = "ω / 2ω#d0#u(z)";
  b.ylabel = "2ω#d0#u |v(ω)|#u2#d";
  b.title = "(b) in units of the local cutoff";
  b.logy = true;
  b.ymin = 1e-5, b.ymax = 30, b.xmin = 0, b.xmax = 1.5;
  json per_depth = json::array();
  double w_hi = 0, p_lo = 1e-7, p_hi = 0;
  int k = 0;
  for (const auto& tr : sim.velocity_traces()) {
    const std::size_t from = first_significant_sample(tr.vz, 1e-3);
    PowerSpectrum ps = velocity_power_spectrum(tr.vz, tr.interval, from);
    if (ps.power.empty()) continue;
    ps.normalise();
    const double w0 = c0_pristine(1, law, sc.physics.g, sc.physics.mass, tr.depth);  // sqrt(k/m) at depth z
    const double cut = 2.0 * w0;
    // Drawn smoothed over bands of 1 % of the cutoff; the numbers use the raw periodogram.
    const PowerSpectrum shown = band_average(ps, 0.01 * cut);
    const auto colour = plot::nth_colour(k);
    plot::Series s, sb, mark;
    s.label = fmt::format("z = {:g}", tr.depth);
    s.colour = sb.colour = mark.colour = colour;
    s.line_width = sb.line_width = 1.5;
    for (std::size_t i = 0; i < shown.omega.size(); ++i) {
      if (shown.omega[i] > 2.5 * cut) break;
      s.x.push_back(shown.omega[i]), s.y.push_back(shown.power[i]);
      sb.x.push_back(shown.omega[i] / cut), sb.y.push_back(shown.power[i] * cut);
      p_hi = std::max(p_hi, shown.power[i]);
    }
    w_hi = std::max(w_hi, 1.3 * cut);
    mark.line_style = 2;
    mark.x = {cut, cut};
    mark.y = {1e-30, 1e30};  // clipped to the window
    a.series.push_back(s), a.series.push_back(mark), b.series.push_back(sb);
    const double w99 = frequency_containing(ps, 0.99), w90 = frequency_containing(ps, 0.90);
    per_depth.push_back({{"z", tr.depth},
                         {"omega0", w0},
                         {"cutoff_2omega0", cut},
                         {"record_time", double(tr.vz.size() - from) * tr.interval},
                         {"fraction_above_2omega0", power_fraction_above(ps, cut)},
                         {"omega_90", w90},
                         {"omega_99", w99},
                         {"omega_99_over_2omega0", w99 / cut}});
    ++k;
  }
  // Eq. (16) in units of the cutoff, and the independently simulated thermal chain.
  {
    plot::Series eq, th;
    eq.label = "Eq. (16), unit area";
    eq.colour = plot::Black;
    eq.line_width = 2.5;
    for (int i = 0; i <= 200; ++i) {
      const double u = 0.995 * i / 200.0;
      eq.x.push_back(u), eq.y.push_back(harmonic_chain_spectrum(2.0 * u, 1.0) * 2.0);
    }
    const PowerSpectrum chain = thermal_harmonic_chain_spectrum(1.0, 8192, 64);
    const PowerSpectrum chain_shown = band_average(chain, 0.01 * 2.0);
    th.label = "thermal harmonic chain (simulated)";
    th.colour = plot::Grey;
    th.line_style = 2;
    for (std::size_t i = 0; i < chain_shown.omega.size() && chain_shown.omega[i] < 3.2; ++i)
      th.x.push_back(chain_shown.omega[i] / 2.0), th.y.push_back(chain_shown.power[i] * 2.0);
    b.series.push_back(eq), b.series.push_back(th);
    out.numbers["thermal_chain_fraction_above_2omega0"] = power_fraction_above(chain, 2.0);
  }
  a.xmin = 0, a.xmax = w_hi, a.ymin = p_lo, a.ymax = 3 * p_hi;
  // What the picture shows, in numbers (on the caption: inside the panel it would sit on the curves).
  std::string cutoff_line;
  if (!per_depth.empty()) {
    double w99_lo = INFINITY, w99_hi = 0, cut_lo = INFINITY, cut_hi = 0;
    for (const auto& d : per_depth) {
      w99_lo = std::min(w99_lo, d["omega_99"].get<double>()), w99_hi = std::max(w99_hi, d["omega_99"].get<double>());
      cut_lo = std::min(cut_lo, d["cutoff_2omega0"].get<double>()), cut_hi = std::max(cut_hi, d["cutoff_2omega0"].get<double>());
    }
    cutoff_line = fmt::format("\n99 % of the power lies below ω = {:.0f}–{:.0f} at every depth, while the local 2ω0 grows "
                              "{:.0f} → {:.0f}: the cutoff does not follow the depth",
                              w99_lo, w99_hi, cut_lo, cut_hi);
  }
  a.legend_at = plot::Panel::Corner::TopRight;
  b.legend_at = plot::Panel::Corner::TopRight;
  a.text_scale = b.text_scale = 0.85;
  plot::Figure f;
  f.width = 1400, f.height = 760;
  f.panels = {a, b};
  f.caption = fmt::format("Fig. 8: 1D, n = 5/2, a = {:g}, v_impact = 0.05, {} grains;\nHann-windowed periodogram from the pulse's "
                          "arrival to the end of the run{}",
                          sc.physics.a, sim.model().rows, cutoff_line);
  write_png(f, dir, out.file);
  out.numbers["file"] = out.file;
  out.numbers["depths"] = per_depth;
  out.numbers["normalisation"] =
      "Hann window; one-sided periodogram P = |dt Σ w v e^{-iωt}|² / (π dt Σ w²), divided by its integral (unit area)";
  out.numbers["paper"] = "spectra approach Eq. (16) (cutoff at 2ω0) as z → ∞";
  return out;
}

}  // namespace gp::figures
