// Figs. 8 (1D) and 8b (2D, W = 8): velocity power spectra of single grains as a pulse
// (n = 5/2, v = 0.05) passes them, measured on the pulse and on the wake it leaves, against the
// harmonic-chain form 1/sqrt(4ω0² − ω²) (Eq. 16) with ω0 = sqrt(k(δ(z))/m) from the local static
// stiffness (2D: ω0 = sqrt(K/m), K the per-grain plane-wave stiffness, since a whole-row plane
// wave is a chain of rows with spring K), and against an independently simulated thermal chain.
//
// Panels: (a) each trace around its passage, in units of the pulse's width, with the passage
// window; (b) the pulse's and the wake's spectra; (c) the pulse's spectra in units of the local
// cut-off 2ω0(z) beside Eq. (16); (d) the frequencies below which 99 % of the power lies, against
// depth, beside 2ω0(z) and 2ω0 at the surface — the 2ω0 question in one picture.
#include "figures/figures.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "analysis/harmonic_chain.hpp"
#include "analysis/spectrum.hpp"
#include "builder/ground_state.hpp"
#include "figures/catalogue.hpp"
#include "observers/speed_profile.hpp"

namespace gp::figures {

namespace {

json spectrum_numbers(const PowerSpectrum& p, double w0, double surface_cut) {
  const double w99 = frequency_containing(p, 0.99);
  return {{"omega_50", frequency_containing(p, 0.5)},
          {"omega_90", frequency_containing(p, 0.9)},
          {"omega_99", w99},
          {"omega_999", frequency_containing(p, 0.999)},
          {"omega_99_over_2omega0", w99 / (2 * w0)},
          {"omega_99_over_surface_2omega0", w99 / surface_cut},
          {"fraction_above_2omega0", power_fraction_above(p, 2 * w0)},
          {"fraction_above_omega0", power_fraction_above(p, w0)}};
}

// Drawn smoothed over bands of 1 % of the local cut-off (the numbers use the unsmoothed spectra),
// clipped to [floor, ∞) so a log axis shows the decades that carry power.
plot::Series spectrum_line(const PowerSpectrum& p, double band, double x_scale, double y_scale, double x_max, plot::Colour c,
                           int style, const std::string& label) {
  plot::Series s;
  s.label = label, s.colour = c, s.line_style = style, s.line_width = style == 1 ? 1.8 : 1.3;
  const PowerSpectrum shown = band_average(p, band);
  for (std::size_t i = 0; i < shown.omega.size(); ++i) {
    if (shown.omega[i] > x_max) break;
    s.x.push_back(shown.omega[i] * x_scale), s.y.push_back(shown.power[i] * y_scale);
  }
  return s;
}

struct SpectraResult {
  json depths = json::array();
  json verdict;
  json run;
};

SpectraResult spectra_figure(int dim, const Simulation& sim, const PowerSpectrum& chain, const std::filesystem::path& dir,
                             const std::string& file, const std::string& fig_name) {
  SpectraResult out;
  const auto& sc = sim.scene();
  const ContactLaw law{sc.physics.n, sc.physics.a};
  const char* unit = dim == 1 ? "grains" : "rows";
  // ω0 at the surface: the contact below the top grain (row) carries one grain (row).
  const double surface_cut = 2.0 * c0_pristine(dim, law, sc.physics.g, sc.physics.mass, 1.0);

  plot::Panel tr, sp, rel, edge;
  tr.vx0 = rel.vx0 = 0.07, tr.vx1 = rel.vx1 = 0.47;
  sp.vx0 = edge.vx0 = 0.57, sp.vx1 = edge.vx1 = 0.97;
  tr.vy0 = sp.vy0 = 0.66, tr.vy1 = sp.vy1 = 0.95;
  rel.vy0 = edge.vy0 = 0.23, rel.vy1 = edge.vy1 = 0.53;
  tr.text_scale = sp.text_scale = rel.text_scale = edge.text_scale = 0.7;
  tr.xlabel = "(t − t#dpeak#u) / τ    (τ: the pulse's FWHM in time)";
  tr.ylabel = "v#dz#u / |v#dz#u(t#dpeak#u)|";
  tr.title = "(a) traces; grey: window flat to ±4τ, zero at ±6τ";
  tr.xmin = -8, tr.xmax = 30, tr.ymin = -1.1, tr.ymax = 0.6;
  sp.logy = true;
  sp.xlabel = "ω (rad per unit time)";
  sp.ylabel = "|v(ω)|#u2#d (unit area)";
  sp.title = "(b) solid: pulse; dashes: wake; black: 2ω#d0#u(z = 1)";
  rel.logy = true;
  rel.xlabel = "ω / 2ω#d0#u(z)";
  rel.ylabel = "2ω#d0#u |v(ω)|#u2#d";
  rel.title = "(c) pulse; black: Eq. (16), grey dashes: thermal chain";
  rel.xmin = 0, rel.xmax = 1.3, rel.ymin = 1e-6, rel.ymax = 30;
  edge.logx = edge.logy = true;
  edge.xlabel = fmt::format("depth z ({} below the surface)", unit);
  edge.ylabel = "ω (rad per unit time)";
  edge.title = "(d) ω#d99#u (99 % of the power below it)";

  std::vector<double> zs, w99_pulse, w99_wake, ratio_pulse;
  double w_hi = 0, p_hi = 0;
  int k = 0;
  for (const auto& t : sim.velocity_traces()) {
    const PassageSpectra ps = passage_spectra(t.vz, t.interval);
    if (!ps.passage.found || ps.pulse.power.empty()) continue;
    const double w0 = c0_pristine(dim, law, sc.physics.g, sc.physics.mass, t.depth);  // sqrt(k/m) (2D: sqrt(K/m)) at depth z
    const double cut = 2.0 * w0, dt = t.interval;
    const auto colour = plot::nth_colour(k);
    const auto& pass = ps.passage;
    const double vpeak = t.vz[pass.peak], tau = pass.fwhm;
    // (a)
    plot::Series trace;
    trace.label = fmt::format("z = {:g}", t.depth), trace.colour = colour, trace.line_width = 1.3;
    for (std::size_t j = 0; j < t.vz.size(); ++j) {
      const double x = (double(j) - double(pass.peak)) * dt / tau;
      if (x >= -8 && x <= 30) trace.x.push_back(x), trace.y.push_back(t.vz[j] / std::fabs(vpeak));
    }
    tr.series.push_back(trace);
    // (b), (c)
    const double x_max = 1.3 * cut;
    const plot::Series pulse_line = spectrum_line(ps.pulse, 0.01 * cut, 1.0, 1.0, x_max, colour, 1, "");
    for (double y : pulse_line.y) p_hi = std::max(p_hi, y);
    sp.series.push_back(pulse_line);
    if (!ps.wake.power.empty()) sp.series.push_back(spectrum_line(ps.wake, 0.01 * cut, 1.0, 1.0, x_max, colour, 2, ""));
    rel.series.push_back(spectrum_line(ps.pulse, 0.01 * cut, 1.0 / cut, cut, x_max, colour, 1, ""));
    w_hi = std::max(w_hi, 1.3 * cut);
    plot::Series mark;
    mark.colour = colour, mark.line_style = 2, mark.line_width = 1.0;
    mark.x = {cut, cut}, mark.y = {1e-30, 1e30};  // clipped to the window
    sp.series.push_back(mark);
    // The numbers, and the window's sensitivity: the pulse's ω99 with the passage ±4τ and ±8τ.
    auto w99_for = [&](double half_widths) {
      const PulsePassage q = locate_pulse(t.vz, dt, half_widths);
      PowerSpectrum s = windowed_power_spectrum(t.vz, dt, SpectrumWindow{q.begin, q.end - q.begin, kPassageTaper, false, 16});
      return frequency_containing(s, 0.99);
    };
    // The previous method (Hann from where |v| first exceeds 1e-3 of its peak to the end, mean kept), for comparison.
    const PowerSpectrum old = velocity_power_spectrum(t.vz, dt, first_significant_sample(t.vz, 1e-3));
    json pulse = spectrum_numbers(ps.pulse, w0, surface_cut);
    pulse["t_peak"] = double(pass.peak) * dt, pulse["v_peak"] = vpeak, pulse["fwhm"] = tau;
    pulse["window"] = {double(pass.begin) * dt, double(pass.end) * dt};
    pulse["clipped"] = pass.clipped;
    pulse["energy"] = ps.pulse_energy;
    pulse["omega_99_window_4tau_8tau"] = {w99_for(4.0), w99_for(8.0)};
    json wake = nullptr;
    if (!ps.wake.power.empty()) {
      wake = spectrum_numbers(ps.wake, w0, surface_cut);
      wake["window"] = {double(pass.end) * dt, double(t.vz.size()) * dt};
      wake["energy"] = ps.wake_energy;
      wake["energy_over_pulse"] = ps.wake_energy / ps.pulse_energy;
      wake["mean_removed"] = ps.wake_mean;
      w99_wake.push_back(wake["omega_99"].get<double>());
    } else {
      w99_wake.push_back(NAN);
    }
    zs.push_back(t.depth);
    w99_pulse.push_back(pulse["omega_99"].get<double>());
    ratio_pulse.push_back(pulse["omega_99_over_2omega0"].get<double>());
    out.depths.push_back({{"z", t.depth},
                          {"omega0", w0},
                          {"cutoff_2omega0", cut},
                          {"record_time", double(t.vz.size()) * dt},
                          {"pulse", pulse},
                          {"wake", wake},
                          {"previous_method", {{"omega_90", frequency_containing(old, 0.9)}, {"omega_99", frequency_containing(old, 0.99)}}}});
    ++k;
  }
  // Passage window edges in (a).
  for (double x : {-6.0, -4.0, 4.0, 6.0}) {
    plot::Series m;
    m.colour = plot::Grey, m.line_style = std::fabs(x) > 5 ? 1 : 2, m.line_width = 1.0;
    m.x = {x, x}, m.y = {-1.1, 0.6};
    tr.series.push_back(m);
  }
  // (b): the surface cut-off.
  {
    plot::Series m;
    m.colour = plot::Black, m.line_style = 1, m.line_width = 1.0;
    m.x = {surface_cut, surface_cut}, m.y = {1e-30, 1e30};
    sp.series.push_back(m);
  }
  sp.xmin = 0, sp.xmax = w_hi, sp.ymin = 1e-8 * p_hi, sp.ymax = 3 * p_hi;
  // (c): Eq. (16) and the thermal chain, in units of the cut-off.
  {
    plot::Series eq, th;
    eq.colour = plot::Black, eq.line_width = 2.5;
    for (int i = 0; i <= 200; ++i) {
      const double u = 0.995 * i / 200.0;
      eq.x.push_back(u), eq.y.push_back(harmonic_chain_spectrum(2.0 * u, 1.0) * 2.0);
    }
    const PowerSpectrum chain_shown = band_average(chain, 0.01 * 2.0);
    th.colour = plot::Grey, th.line_style = 2;
    for (std::size_t i = 0; i < chain_shown.omega.size() && chain_shown.omega[i] < 2.6; ++i)
      th.x.push_back(chain_shown.omega[i] / 2.0), th.y.push_back(chain_shown.power[i] * 2.0);
    rel.series.push_back(eq), rel.series.push_back(th);
  }
  // (d): the edges against depth.
  {
    plot::Series pp, ww, c2, cs;
    pp.label = "pulse ω#d99#u", pp.style = plot::Style::Markers, pp.colour = plot::Blue, pp.marker = "●";
    ww.label = "wake ω#d99#u", ww.style = plot::Style::Markers, ww.colour = plot::Vermilion, ww.marker = "■";
    for (std::size_t i = 0; i < zs.size(); ++i) {
      pp.x.push_back(zs[i]), pp.y.push_back(w99_pulse[i]);
      if (std::isfinite(w99_wake[i])) ww.x.push_back(zs[i]), ww.y.push_back(w99_wake[i]);
    }
    c2.label = "2ω#d0#u(z) (Eq. 16's cut-off)", c2.colour = plot::Black, c2.line_width = 2;
    cs.label = "2ω#d0#u(z = 1)", cs.colour = plot::Grey, cs.line_style = 2, cs.line_width = 1.5;
    if (!zs.empty())
      for (double z : log_spaced_depths(0.8 * zs.front(), 1.25 * zs.back(), 20)) {
        c2.x.push_back(z), c2.y.push_back(2.0 * c0_pristine(dim, law, sc.physics.g, sc.physics.mass, z));
        cs.x.push_back(z), cs.y.push_back(surface_cut);
      }
    edge.series = {c2, cs, pp, ww};
    edge.legend_at = plot::Panel::Corner::BottomRight;
    edge.ymin = 2, edge.ymax = 300;  // room below the data for the legend
  }
  // The verdict, from the numbers: does the pulse's (or the wake's) ω99 follow 2ω0(z)?
  std::vector<double> zw, ww;
  for (std::size_t i = 0; i < zs.size(); ++i)
    if (std::isfinite(w99_wake[i])) zw.push_back(zs[i]), ww.push_back(w99_wake[i]);
  const PowerLawFit fp = fit_power_law(zs, w99_pulse), fw = fit_power_law(zw, ww);
  const double cutoff_exponent = (1.0 - 1.0 / (law.n - 1.0)) / 2.0;
  // Eq. (16)'s edge grows as 2ω0 ∝ z^((1 − 1/(n−1))/2): the spectra approach it only if an edge
  // frequency grows at least as fast (within two standard errors of its log–log slope).
  const bool approaches = (fp.points >= 3 && fp.slope + 2 * fp.slope_err >= cutoff_exponent) ||
                          (fw.points >= 3 && fw.slope + 2 * fw.slope_err >= cutoff_exponent);
  std::string verdict_text =
      ratio_pulse.empty()
          ? "no traces"
          : fmt::format("{}: the pulse's ω99/2ω0(z) goes {:.2f} → {:.2f} from z = {:g} to {:g};\n"
                        "its ω99 ∝ z^({:.3f} ± {:.3f}) while 2ω0 ∝ z^{:.3f};\nthe wake's ω99 ∝ z^({:.3f} ± {:.3f}), {:.2f}–{:.2f} × the surface's 2ω0(z = 1) = {:.1f}",
                        approaches ? "the spectra approach Eq. (16)'s cut-off 2ω0(z)" : "the spectra do not approach Eq. (16)'s cut-off 2ω0(z)",
                        ratio_pulse.front(), ratio_pulse.back(), zs.front(), zs.back(), fp.slope, fp.slope_err, cutoff_exponent, fw.slope,
                        fw.slope_err, ww.empty() ? NAN : *std::min_element(ww.begin(), ww.end()) / surface_cut,
                        ww.empty() ? NAN : *std::max_element(ww.begin(), ww.end()) / surface_cut, surface_cut);
  std::string one_line = verdict_text;
  std::replace(one_line.begin(), one_line.end(), '\n', ' ');
  out.verdict = {{"approaches_2omega0", approaches},
                 {"text", one_line},
                 {"pulse_omega99_exponent", num(fp.slope)},
                 {"pulse_omega99_exponent_err", num(fp.slope_err)},
                 {"wake_omega99_exponent", num(fw.slope)},
                 {"wake_omega99_exponent_err", num(fw.slope_err)},
                 {"cutoff_exponent", cutoff_exponent},
                 {"surface_2omega0", surface_cut}};
  const auto st = sim.stats();
  out.run = {{"dimension", dim}, {"rows", sim.model().rows}, {"width", sim.model().width}, {"sideways_ke_max", st.sideways_ke_max},
             {"symmetry_broken_time", st.symmetry_broken_time}, {"energy_drift_max", st.energy_drift_max}};

  tr.legend_at = plot::Panel::Corner::BottomRight;
  plot::Figure f;
  f.width = 1500, f.height = 1250;
  f.panels = {tr, sp, rel, edge};
  f.caption = fmt::format(
      "{}: {}, n = 5/2, a = {:g}, v_impact = 0.05, {} {}; ω0 = sqrt({}/m).\n{}"
      "Pulse: Tukey window around the peak of |v|, flat over ±4τ, zero at ±6τ, mean kept. Wake: the rest of the record, mean removed.\n{}",
      fig_name, dim == 1 ? "1D chain, single-grain v#dz#u" : "2D, W = 8, whole top row kicked", sc.physics.a, sim.model().rows, unit,
      dim == 1 ? "k(δ(z))" : "K(z)",
      dim == 2 ? fmt::format("v#dz#u of the grain in column 0 of each row; sideways kinetic energy ≤ {:.1e} (the plane wave stays one).\n", st.sideways_ke_max) : "",
      verdict_text);
  write_png(f, dir, file);
  return out;
}

}  // namespace

FigureResult figure_spectra(const FigureConfig& cfg, const RunSet& runs, const std::filesystem::path& dir) {
  FigureResult out;
  out.key = "fig8";
  out.file = "fig8_spectra_1d_n2.5.png";
  const std::string file_2d = "fig8b_spectra_2d_n2.5.png";
  const PowerSpectrum chain = thermal_harmonic_chain_spectrum(1.0, 8192, 64);
  const SpectraResult one = spectra_figure(1, runs.sim(spectra_run(1)), chain, dir, out.file, "Fig. 8");
  out.numbers["file"] = out.file;
  out.numbers["files"] = {out.file, file_2d};
  out.numbers["depths"] = one.depths;
  out.numbers["verdict"] = one.verdict;
  out.numbers["run"] = one.run;
  if (runs.ok(spectra_run(2))) {
    const SpectraResult two = spectra_figure(2, runs.sim(spectra_run(2)), chain, dir, file_2d, "Fig. 8b");
    out.numbers["depths_2d"] = two.depths;
    out.numbers["verdict_2d"] = two.verdict;
    out.numbers["run_2d"] = two.run;
  }
  out.numbers["thermal_chain_fraction_above_2omega0"] = power_fraction_above(chain, 2.0);
  out.numbers["normalisation"] =
      "one-sided periodogram P = |dt Σ w v e^{-iωt}|² / (π dt Σ w²), divided by its integral (unit area); pulse: Tukey window "
      "(taper 1/3) over t_peak ± 6 FWHM, zero-padded 16×; wake: the rest of the record, mean removed, Tukey taper 0.1";
  out.numbers["paper"] = "spectra approach Eq. (16) (cutoff at 2ω0) as z → ∞";
  return out;
}

}  // namespace gp::figures
