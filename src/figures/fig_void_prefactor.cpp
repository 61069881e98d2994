// Fig. 9: the pulse speed c(z) in 2D columns with voids and its prefactor
// against 1 − ε, decided over void placements, widths, depths and fit ranges
// (void_study.hpp), with the zero-mass-defect model of a void beside it and
// the kinetic energy the voids send sideways.
#include "figures/figures.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <fmt/format.h>

#include "builder/defects.hpp"
#include "figures/catalogue.hpp"
#include "figures/void_study.hpp"
#include "observers/speed_profile.hpp"

namespace gp::figures {

namespace {

constexpr double kPaperK = 1.0;        // the paper: c ∝ (1 − ε) z^(1/6)
constexpr double kIndependentK = 1.2;  // physics.md: one placement per ε, exponent held

using VoidColumn = FigureConfig::VoidColumn;

struct VoidRun {
  const Simulation* sim;
  double eps_nominal;
  int seed;
};
// One column shape of the study: its pristine run and every void run that completed.
struct ColumnRuns {
  const VoidColumn* col = nullptr;
  std::size_t index = 0;
  const Simulation* pristine = nullptr;
  std::vector<VoidRun> voids;
};

VoidRangeStudy study(const ColumnRuns& c, double from, double to) {
  std::vector<VoidSample> samples;
  std::vector<double> nominal;
  for (const auto& v : c.voids)
    samples.push_back({v.sim->defects().void_fraction, v.seed, fit_over(*v.sim, from, to)}), nominal.push_back(v.eps_nominal);
  return study_range(fit_over(*c.pristine, from, to), samples, nominal, from, to);
}

// c at the given depths (NaN where the front did not cover a depth's window).
std::vector<double> speeds_at(const Simulation& s, const std::vector<double>& depths) {
  std::vector<double> c;
  for (double z : depths) c.push_back(local_speed(s.front_track(), z, s.scene().analysis.window));
  return c;
}

// Per depth, mean and standard error over placements.
struct Profile {
  std::vector<double> z, mean, se;
};
Profile over_placements(const std::vector<double>& z, const std::vector<std::vector<double>>& per_seed) {
  Profile p;
  for (std::size_t i = 0; i < z.size(); ++i) {
    std::vector<double> v;
    for (const auto& s : per_seed)
      if (i < s.size() && std::isfinite(s[i])) v.push_back(s[i]);
    if (v.empty()) continue;
    const MeanSe m = mean_se(v);
    p.z.push_back(z[i]), p.mean.push_back(m.mean), p.se.push_back(m.se);
  }
  return p;
}

// c(z) of a column's runs at one void fraction, and c/c_pristine at the same depths, over placements.
struct Speeds {
  Profile c, ratio;
};
Speeds speeds_over_placements(const ColumnRuns& cr, double eps, const std::vector<double>& z) {
  const auto c0 = speeds_at(*cr.pristine, z);
  std::vector<std::vector<double>> c, ratio;
  for (const auto& v : cr.voids) {
    if (v.eps_nominal != eps) continue;
    c.push_back(speeds_at(*v.sim, z));
    ratio.push_back(c.back());
    for (std::size_t i = 0; i < z.size(); ++i) ratio.back()[i] /= c0[i];
  }
  return {over_placements(z, c), over_placements(z, ratio)};
}

// Depths of the c(z) panels: 16 per decade from half the first fit start (at least z = 10: the
// shallowest rows are the kick itself) to where every run of the column has c.
std::vector<double> profile_depths(const ColumnRuns& cr) {
  const double from = std::max(10.0, 0.5 * cr.col->fit_ranges.front().first);
  return study_depths(from, int(0.9 * cr.col->rows) / (1.0 + cr.pristine->scene().analysis.window) - 4);
}

json relaxation_json(const DefectReport& d) {
  const auto& r = d.relaxation;
  return {{"voids", d.voids},
          {"void_fraction", d.void_fraction},
          {"relaxation_time", r.hold_time + r.ramp_time},
          {"row_corrections", r.row_corrections},
          {"net_force_after", r.force_residual},
          {"ke_at_damping_off", r.ke_at_damping_off},
          {"residual_ke_watch", r.ke_watch_max},
          {"max_bond_change", r.max_bond_change},
          {"min_void_gap", num(r.min_void_gap < 1e299 ? r.min_void_gap : NAN)},
          {"void_closed", r.void_closed},
          {"reorganised", r.reorganised}};
}

// Sideways kinetic energy per void fraction, mean ± s.e. over placements.
json sideways_json(const ColumnRuns& cr) {
  json out = json::array();
  auto entry = [](double eps, const std::vector<SidewaysEnergy>& v) {
    std::vector<double> mx, fin, side, vert, near_frac, near_share, ratio;
    for (const auto& e : v) {
      mx.push_back(e.max_rel), fin.push_back(e.final_rel), side.push_back(e.behind_sideways_rel), vert.push_back(e.behind_vertical_rel);
      if (std::isfinite(e.near_over_away))
        near_frac.push_back(e.near_void_grain_fraction), near_share.push_back(e.near_void_share), ratio.push_back(e.near_over_away);
    }
    return json{{"eps_nominal", eps},
                {"placements", int(v.size())},
                {"max_rel", to_json(mean_se(mx))},
                {"final_rel", to_json(mean_se(fin))},
                {"behind_sideways_rel", to_json(mean_se(side))},
                {"behind_vertical_rel", to_json(mean_se(vert))},
                {"near_void_grain_fraction", to_json(mean_se(near_frac))},
                {"near_void_share", to_json(mean_se(near_share))},
                {"near_over_away", to_json(mean_se(ratio))}};
  };
  out.push_back(entry(0.0, {sideways_energy(*cr.pristine)}));
  for (double e : cr.col->void_fractions) {
    std::vector<SidewaysEnergy> v;
    for (const auto& r : cr.voids)
      if (r.eps_nominal == e) v.push_back(sideways_energy(*r.sim));
    out.push_back(entry(e, v));
  }
  return out;
}

std::string column_label(const VoidColumn& col) { return fmt::format("W = {}, H = {}", col.width, col.rows); }
std::string short_label(const VoidColumn& col) { return fmt::format("W {}, H {}", col.width, col.rows); }

// Distance of a measured k from a claimed one, in standard errors.
double sigmas(const MeanSe& k, double claim) { return (k.mean - claim) / k.se; }

// Inverse-variance weighted mean of several k, with its standard error and χ² per degree of freedom;
// se_scaled = se·√(χ²/dof) where the k disagree by more than their errors (χ²/dof > 1).
struct Pooled {
  double mean = NAN, se = NAN, chi2_dof = NAN, se_scaled = NAN;
  int n = 0;
};
Pooled pooled(const std::vector<MeanSe>& ks) {
  Pooled p;
  double sw = 0, swx = 0;
  for (const auto& k : ks)
    if (std::isfinite(k.se) && k.se > 0) sw += 1 / (k.se * k.se), swx += k.mean / (k.se * k.se), ++p.n;
  if (p.n == 0) return p;
  p.mean = swx / sw, p.se = 1 / std::sqrt(sw);
  if (p.n > 1) {
    double chi2 = 0;
    for (const auto& k : ks)
      if (std::isfinite(k.se) && k.se > 0) chi2 += std::pow((k.mean - p.mean) / k.se, 2);
    p.chi2_dof = chi2 / (p.n - 1);
  }
  p.se_scaled = p.se * (p.chi2_dof > 1 ? std::sqrt(p.chi2_dof) : 1.0);
  return p;
}
json to_json(const Pooled& p) {
  return {{"mean", num(p.mean)}, {"se", num(p.se)}, {"chi2_per_dof", num(p.chi2_dof)}, {"se_scaled", num(p.se_scaled)}, {"n", p.n}};
}

}  // namespace

FigureResult figure_void_prefactor(const FigureConfig& cfg, const RunSet& runs, const std::filesystem::path& dir) {
  FigureResult out;
  out.key = "fig9";
  out.file = "fig9_voids_c_vs_z_2d.png";

  // --- the runs ---
  json refused = json::array(), relax_base = json::array();
  double worst_residual_ke = 0, worst_net_force = 0;
  int relaxed = 0;
  std::vector<ColumnRuns> columns;
  for (std::size_t k = 0; k < cfg.void_columns.size(); ++k) {
    const auto& col = cfg.void_columns[k];
    const std::string pname = void_study_run(cfg, k, 0, 1);
    if (!runs.ok(pname)) {
      refused.push_back({{"run", pname}, {"error", runs.at(pname).error}});
      continue;
    }
    ColumnRuns cr{&col, k, &runs.sim(pname), {}};
    for (double e : col.void_fractions)
      for (int seed = 1; seed <= col.seeds; ++seed) {
        const std::string name = void_study_run(cfg, k, e, seed);
        if (!runs.ok(name)) {
          refused.push_back({{"run", name}, {"error", runs.at(name).error}});
          continue;
        }
        const Simulation& s = runs.sim(name);
        cr.voids.push_back({&s, e, seed});
        const auto& rx = s.defects().relaxation;
        ++relaxed;
        worst_residual_ke = std::max(worst_residual_ke, rx.ke_watch_max);
        worst_net_force = std::max(worst_net_force, rx.force_residual);
        if (k == 0 && seed == 1) relax_base.push_back(relaxation_json(s.defects()));
      }
    columns.push_back(cr);
  }
  if (columns.empty() || columns.front().index != 0)
    throw std::runtime_error("Fig. 9: the paper's void column has no pristine run");
  const ColumnRuns& base = columns.front();
  const VoidColumn& col0 = *base.col;

  // --- the study: every column over its fit ranges; the paper's column also over a scan of fit starts ---
  json columns_json = json::array();
  std::vector<std::vector<VoidRangeStudy>> studies;
  for (const auto& cr : columns) {
    studies.emplace_back();
    json ranges = json::array();
    for (const auto& [from, to] : cr.col->fit_ranges) {
      studies.back().push_back(study(cr, from, to));
      ranges.push_back(to_json(studies.back().back()));
    }
    json ratio = json::array();
    const auto z = profile_depths(cr);
    for (double e : cr.col->void_fractions) {
      const Profile p = speeds_over_placements(cr, e, z).ratio;
      ratio.push_back({{"eps_nominal", e}, {"z", p.z}, {"mean", p.mean}, {"se", p.se}});
    }
    columns_json.push_back({{"width", cr.col->width}, {"rows", cr.col->rows}, {"placements", cr.col->seeds},
                            {"void_fractions", cr.col->void_fractions}, {"ranges", ranges},
                            {"c_over_pristine", ratio}, {"sideways_kinetic_energy", sideways_json(cr)}});
  }
  const VoidRangeStudy& headline = studies.front().front();  // the paper's column and range
  const double scan_to = col0.fit_ranges.front().second;
  std::vector<VoidRangeStudy> scan;
  for (double from : {30.0, 50.0, 70.0, 100.0, 150.0, 200.0})
    if (from * 3 <= scan_to) scan.push_back(study(base, from, scan_to));
  json scan_json = json::array();
  for (const auto& v : scan)
    scan_json.push_back({{"fit_range", {v.from, v.to}}, {"mean_ln_z", num(v.mean_ln_z)}, {"pristine_b", num(v.pristine.b)},
                         {"k_fixed", to_json(v.k_fixed)}, {"k_free", to_json(v.k_free)}, {"db_deps", to_json(v.beta)}});

  // --- the zero-mass-defect model beside the voids: the paper's column, c against the pristine one ---
  json zero_mass = json::array();
  std::vector<std::pair<double, std::vector<double>>> zero_ratio;
  const auto z_base = profile_depths(base);
  const auto c_base = speeds_at(*base.pristine, z_base);
  for (double e : cfg.zero_mass_fractions) {
    const std::string name = zero_mass_run(e);
    if (!runs.ok(name)) {
      zero_mass.push_back({{"mass_fraction", e}, {"mass_ratio", cfg.zero_mass_ratio}, {"run", name}, {"error", runs.at(name).error}});
      continue;
    }
    const Simulation& s = runs.sim(name);
    auto ratio = speeds_at(s, z_base);
    for (std::size_t i = 0; i < ratio.size(); ++i) ratio[i] /= c_base[i];
    zero_ratio.push_back({e, ratio});
    json fits = json::array();
    for (const auto& [from, to] : col0.fit_ranges) {
      const RangeFit f = fit_over(s, from, to), f0 = fit_over(*base.pristine, from, to);
      fits.push_back({{"fit_range", {from, to}}, {"A_rel_fixed", num(f.A_fixed / f0.A_fixed)}, {"A_rel_free", num(f.A_free / f0.A_free)},
                      {"b", num(f.b)}, {"b0", num(f0.b)}});
    }
    const auto st = s.stats();
    // Eq. (18) for grains of mean mass m̄: c ∝ (m̄ z)^(1/6)/√m̄ = m̄^(−1/3) z^(1/6) (n = 5/2): faster with lighter grains.
    zero_mass.push_back({{"mass_fraction", e},
                         {"mass_ratio", cfg.zero_mass_ratio},
                         {"mean_mass", s.defects().mean_mass},
                         {"predicted_A_rel", std::pow(s.defects().mean_mass, -1.0 / 3.0)},
                         {"fits", fits},
                         {"run", name},
                         {"status", status_name(s.status())},
                         {"dt", s.time_step().dt},
                         {"dt_pristine", base.pristine->time_step().dt},
                         {"energy_drift_max", st.energy_drift_max}});
  }

  // --- the verdict, from the numbers ---
  // By the identity of void_study.hpp the free prefactor is the fixed one carried from the data
  // back to z = 1 along the fitted exponent: ln(A/A0)_free = ln(A/A0)_fixed − (b − b0) L. The
  // protocols therefore measure the same k only if b does not move with ε, and a protocol whose k
  // moves when the analyst moves the fit start, on the same runs, measures the range, not the voids.
  auto spread = [&](bool fixed) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& v : scan) {
      const double k = fixed ? v.k_fixed.mean : v.k_free.mean;
      if (std::isfinite(k)) lo = std::min(lo, k), hi = std::max(hi, k);
    }
    return hi - lo;
  };
  const double spread_fixed = spread(true), spread_free = spread(false);
  std::vector<MeanSe> deep_fixed, deep_free, paper_fixed, paper_free;
  json per_config = json::array();
  for (std::size_t c = 0; c < columns.size(); ++c)
    for (std::size_t r = 0; r < studies[c].size(); ++r) {
      const auto& v = studies[c][r];
      // The first range of every column is the paper's z = 30–740; the others start at z = 100.
      (r == 0 ? paper_fixed : deep_fixed).push_back(v.k_fixed);
      (r == 0 ? paper_free : deep_free).push_back(v.k_free);
      per_config.push_back({{"column", column_label(*columns[c].col)},
                            {"fit_range", {v.from, v.to}},
                            {"k_fixed", to_json(v.k_fixed)},
                            {"k_free", to_json(v.k_free)},
                            {"db_deps", to_json(v.beta)},
                            {"placements", v.k_fixed.n}});
    }
  const Pooled k_deep = pooled(deep_fixed), k_paper_range = pooled(paper_fixed), k_deep_free = pooled(deep_free),
               k_paper_free = pooled(paper_free);
  // Supported: the protocol whose k the choice of fit range leaves alone — measured here as the
  // spread of k over the scan of fit starts, and required three times smaller than the other's.
  const bool fixed_supported = spread_free > 3 * spread_fixed;
  double beta_lo = INFINITY, beta_hi = -INFINITY, shift_lo = INFINITY, shift_hi = -INFINITY;
  for (const auto& cs : studies)
    for (const auto& v : cs) {
      if (!std::isfinite(v.beta.mean)) continue;
      beta_lo = std::min(beta_lo, v.beta.mean), beta_hi = std::max(beta_hi, v.beta.mean);
      shift_lo = std::min(shift_lo, v.k_difference_from_beta), shift_hi = std::max(shift_hi, v.k_difference_from_beta);
    }
  const std::string why = fmt::format(
      "With the exponent free, A is c extrapolated to z = 1, e^L = {:.0f}–{:.0f} times shallower than the fits' pivot depth: "
      "ln(A/A0)_free = ln(A/A0)_fixed − (b − b0)·L with L = mean ln z = {:.1f}–{:.1f}, and A and b are correlated "
      "({:.3f} over placements, {:.3f} for one fit). The void columns' fitted exponents move with ε by db/dε = {:.3f} … "
      "{:.3f} over columns and ranges (the pristine b is {:.4f} at z = {:g}–{:g}, not 1/6), so k_held − k_free = −L·db/dε = "
      "{:.2f} … {:.2f}. On the same runs, moving the fit start from z = {:g} to {:g} moves k by {:.3f} with the exponent "
      "held and by {:.3f} with it free.",
      std::exp(scan.front().mean_ln_z), std::exp(scan.back().mean_ln_z), scan.front().mean_ln_z, scan.back().mean_ln_z,
      headline.corr_placements, headline.corr_fit, beta_lo, beta_hi, headline.pristine.b, headline.from, headline.to, shift_lo, shift_hi,
      scan.front().from, scan.back().from, spread_fixed, spread_free);
  double free_lo = INFINITY, free_hi = -INFINITY, deep_from = INFINITY;
  for (const auto& cs : studies)
    for (std::size_t r = 0; r < cs.size(); ++r) {
      if (std::isfinite(cs[r].k_free.mean)) free_lo = std::min(free_lo, cs[r].k_free.mean), free_hi = std::max(free_hi, cs[r].k_free.mean);
      if (r > 0) deep_from = std::min(deep_from, cs[r].from);
    }
  const std::string verdict_text =
      fixed_supported
          ? fmt::format("exponent held at 1/6: k = {:.3f} ± {:.3f} over the fits from z = {:g} ({:.3f} ± {:.3f} over "
                        "z = {:g}–{:g}; errors scaled by √(χ²/dof) across columns), {:.0f}σ from the paper's 1 and {:+.1f}σ "
                        "from 1.2; the free-exponent k ({:.2f} … {:.2f} over columns and ranges) follows the fit range, not the voids",
                        k_deep.mean, k_deep.se_scaled, deep_from, k_paper_range.mean, k_paper_range.se_scaled, headline.from, headline.to,
                        (k_deep.mean - kPaperK) / k_deep.se_scaled, (k_deep.mean - kIndependentK) / k_deep.se_scaled, free_lo, free_hi)
          : "undecided: the held and the free k move comparably with the fit range";
  json verdict = {{"supported_protocol", fixed_supported ? "exponent held at 1/6" : "undecided"},
                  {"statement", verdict_text},
                  {"why_the_protocols_differ", why},
                  {"later_ranges_start_at", deep_from},
                  {"k_fixed_later_ranges", to_json(k_deep)},
                  {"k_fixed_paper_range", to_json(k_paper_range)},
                  {"k_free_later_ranges", to_json(k_deep_free)},
                  {"k_free_paper_range", to_json(k_paper_free)},
                  {"k_free_lowest", free_lo},
                  {"k_free_highest", free_hi},
                  {"k_fixed_later_ranges_sigmas_from_paper", num((k_deep.mean - kPaperK) / k_deep.se_scaled)},
                  {"k_fixed_later_ranges_sigmas_from_independent", num((k_deep.mean - kIndependentK) / k_deep.se_scaled)},
                  {"paper_column", {{"fit_range", {headline.from, headline.to}},
                                    {"k_fixed", to_json(headline.k_fixed)},
                                    {"k_free", to_json(headline.k_free)},
                                    {"k_fixed_sigmas_from_paper", num(sigmas(headline.k_fixed, kPaperK))},
                                    {"k_free_sigmas_from_paper", num(sigmas(headline.k_free, kPaperK))},
                                    {"k_free_sigmas_from_independent", num(sigmas(headline.k_free, kIndependentK))},
                                    {"k_fixed_minus_free", to_json(headline.k_difference)},
                                    {"k_fixed_minus_free_from_db_deps", num(headline.k_difference_from_beta)},
                                    {"corr_lnA_b_over_placements", num(headline.corr_placements)},
                                    {"corr_lnA_b_one_fit", num(headline.corr_fit)}}},
                  {"range_scan_spread_fixed", spread_fixed},
                  {"range_scan_spread_free", spread_free},
                  {"range_scan", scan_json},
                  {"per_configuration", per_config}};

  // --- the figure ---
  plot::Panel a, b, c, d;
  a.vx0 = c.vx0 = 0.085, a.vx1 = c.vx1 = 0.475;
  b.vx0 = d.vx0 = 0.585, b.vx1 = d.vx1 = 0.975;
  a.vy0 = b.vy0 = 0.60, a.vy1 = b.vy1 = 0.95;
  c.vy0 = d.vy0 = 0.15, c.vy1 = d.vy1 = 0.50;
  a.text_scale = b.text_scale = c.text_scale = d.text_scale = 0.75;

  // (a) c(z) per ε, mean over placements ± s.e., the free-exponent fits (the paper's protocol), c0(z).
  a.logx = a.logy = true;
  a.xlabel = "depth z (rows)";
  a.ylabel = "c (rows per time unit)";
  a.title = fmt::format("(a) c(z), {}: mean of {} placements ± s.e.", column_label(col0), col0.seeds);
  a.legend_at = plot::Panel::Corner::BottomRight;
  a.notes_at = plot::Panel::Corner::TopLeft;  // c rises to the right: the top left is free
  {
    plot::Series c0;
    c0.label = "c#d0#u(z): long-wave, pristine";
    for (double z : z_base) c0.x.push_back(z), c0.y.push_back(base.pristine->c0_at_depth(z));
    c0.line_style = 2, c0.line_width = 1.5;
    a.series.push_back(c0);
    for (std::size_t i = 0; i <= col0.void_fractions.size(); ++i) {
      const auto colour = plot::nth_colour(int(i));
      Profile p;
      double eps = 0, A = headline.pristine.A_free, exponent = headline.pristine.b;
      if (i == 0) {
        p.z = z_base, p.mean = c_base, p.se.assign(z_base.size(), NAN);
      } else {
        p = speeds_over_placements(base, col0.void_fractions[i - 1], z_base).c;
        const auto& be = headline.by_eps[i - 1];
        eps = be.eps.mean, A *= be.rel_free.mean, exponent += be.db.mean;
      }
      plot::Series pts;
      pts.label = i == 0 ? std::string("ε = 0 (pristine)") : fmt::format("ε = {:.1f} %", 100 * eps);
      pts.style = plot::Style::Markers, pts.colour = colour, pts.marker = marker(int(i)), pts.marker_scale = 0.6;
      pts.x = p.z, pts.y = p.mean, pts.y_err = p.se;
      pts.line_width = 1.2;  // the error bars'
      a.series.push_back(pts);
      a.series.push_back(power_line(A, exponent, headline.from, headline.to, "", colour));
    }
    a.notes = {fmt::format("lines: c = A z#ub#d, b free (paper), z = {:g}–{:g}", headline.from, headline.to),
               fmt::format("pristine b = {:.4f} (Hertz: 1/6)", headline.pristine.b)};
    // The data in the upper half, the legend in the lower (log axis: a ratio of ranges).
    double lo = INFINITY, hi = 0;
    for (const auto& s : a.series)
      for (double y : s.y)
        if (y > 0 && std::isfinite(y)) lo = std::min(lo, y), hi = std::max(hi, y);
    a.ymax = hi * std::pow(hi / lo, 0.25), a.ymin = lo / std::pow(hi / lo, 1.3);
  }

  // (b) A/A0 against 1 − ε, both protocols, mean ± s.e. over placements, and the fitted k.
  b.xlabel = "1 − ε";
  b.ylabel = "A / A#d0#u";
  b.title = fmt::format("(b) prefactor A/A#d0#u, fit z = {:g}–{:g}", headline.from, headline.to);
  b.legend_at = plot::Panel::Corner::BottomRight;
  b.notes_at = plot::Panel::Corner::TopLeft;
  {
    const std::tuple<const char*, plot::Colour, const char*, bool, const MeanSe*> protocols[] = {
        {"exponent held at 1/6", plot::Blue, "●", true, &headline.k_fixed},
        {"exponent free (paper's)", plot::Vermilion, "■", false, &headline.k_free}};
    for (const auto& [name, colour, glyph, fixed, k] : protocols) {
      std::vector<double> x{1.0}, y{1.0}, err{NAN};
      for (const auto& be : headline.by_eps) {
        const MeanSe& m = fixed ? be.rel_fixed : be.rel_free;
        // The free points a little to the right, so that both sets of bars show.
        x.push_back(1.0 - be.eps.mean + (fixed ? 0.0 : 0.0015)), y.push_back(m.mean), err.push_back(m.se);
      }
      plot::Series pts;
      pts.label = fmt::format("{}: k = {:.3f} ± {:.3f}", name, k->mean, k->se);
      pts.style = plot::Style::Markers, pts.colour = colour, pts.marker = glyph;
      pts.x = x, pts.y = y, pts.y_err = err;
      b.series.push_back(pts);
      plot::Series line;
      line.colour = colour;
      for (double xx : {0.86, 1.0}) line.x.push_back(xx), line.y.push_back(1.0 - k->mean * (1.0 - xx));
      b.series.push_back(line);
    }
    plot::Series paper;
    paper.label = "paper: A/A#d0#u = 1 − ε";
    paper.line_style = 2;
    for (double xx : {0.86, 1.0}) paper.x.push_back(xx), paper.y.push_back(xx);
    b.series.push_back(paper);
    b.xmin = 0.86, b.xmax = 1.005, b.ymin = 0.70, b.ymax = 1.10;
    b.notes = {"lines: 1 − kε; k: mean ± s.e. over placements",
               fmt::format("held − free = {:.3f} ± {:.3f}; −L·db/dε = {:.3f}", headline.k_difference.mean, headline.k_difference.se,
                           headline.k_difference_from_beta)};
  }

  // (c) c(z)/c_pristine(z): voids against the zero-mass-defect model.
  c.logx = true;
  c.xlabel = "depth z (rows)";
  c.ylabel = "c / c#dpristine#u (same depth)";
  c.title = "(c) voids (± s.e.) and zero-mass defects";
  c.legend_at = plot::Panel::Corner::BottomLeft;
  c.notes_at = plot::Panel::Corner::TopRight;
  {
    int i = 0;
    auto add = [&](const ColumnRuns& cr, double e) {
      const Profile p = speeds_over_placements(cr, e, profile_depths(cr)).ratio;
      const auto colour = plot::nth_colour(i);
      plot::Series pts;
      pts.label = fmt::format("voids {:g} %, {}", 100 * e, short_label(*cr.col));
      pts.style = plot::Style::LineMarkers, pts.colour = colour, pts.marker = marker(i), pts.line_width = 1.0, pts.marker_scale = 0.5;
      pts.x = p.z, pts.y = p.mean, pts.y_err = p.se;
      c.series.push_back(pts);
      ++i;
    };
    add(base, col0.void_fractions.front());
    add(base, col0.void_fractions.back());
    for (std::size_t k = 1; k < columns.size(); ++k) add(columns[k], columns[k].col->void_fractions.back());
    for (const auto& [e, ratio] : zero_ratio) {
      plot::Series pts;
      pts.label = fmt::format("zero-mass {:g} % (m = {:g}), {}", 100 * e, cfg.zero_mass_ratio, short_label(col0));
      pts.style = plot::Style::LineMarkers, pts.colour = plot::Black, pts.marker = "◆", pts.line_width = 1.0, pts.marker_scale = 0.5;
      pts.x = z_base, pts.y = ratio;
      c.series.push_back(pts);
      const double predicted = std::pow(1.0 - e * (1.0 - cfg.zero_mass_ratio), -1.0 / 3.0);
      plot::Series pred;
      pred.line_style = 2, pred.line_width = 1.2;
      pred.x = {z_base.front(), z_base.back()}, pred.y = {predicted, predicted};
      c.series.push_back(pred);
      c.notes.push_back(fmt::format("dotted: m̄#u−1/3#d = {:.3f}, Eq. (18)", predicted));
    }
    c.ymin = 0.60, c.ymax = 1.10;
  }

  // (d) k for every column and fit range, both protocols, at the range's pivot depth e^L; the
  // paper's column over the scan of fit starts (same runs) as lines.
  d.logx = true;
  d.xlabel = "fit-range pivot depth exp(mean ln z) (rows)";
  d.ylabel = "k in A/A#d0#u = 1 − kε";
  d.title = "(d) k against the fit range (± s.e.)";
  d.legend_at = plot::Panel::Corner::TopLeft;
  d.notes_at = plot::Panel::Corner::BottomRight;
  d.room_top = 1.45, d.room_bottom = 0.15;  // the six-line legend clears the highest free-exponent k
  {
    double zlo = INFINITY, zhi = 0;
    for (int fixed = 1; fixed >= 0; --fixed) {
      plot::Series line;
      line.label = fmt::format("{}, {}, fits from z = {:g} … {:g}", fixed ? "held" : "free", short_label(col0), scan.front().from,
                               scan.back().from);
      line.style = plot::Style::LineMarkers, line.colour = fixed ? plot::Blue : plot::Vermilion, line.marker = "●", line.marker_scale = 0.5;
      std::vector<double> err;
      for (const auto& v : scan) {
        const MeanSe& k = fixed ? v.k_fixed : v.k_free;
        line.x.push_back(std::exp(v.mean_ln_z)), line.y.push_back(k.mean), err.push_back(k.se);
        zlo = std::min(zlo, line.x.back()), zhi = std::max(zhi, line.x.back());
      }
      line.y_err = err;
      d.series.push_back(line);
    }
    for (std::size_t k = 1; k < columns.size(); ++k)
      for (int fixed = 1; fixed >= 0; --fixed) {
        plot::Series pts;
        pts.label = fmt::format("{}, {}", fixed ? "held" : "free", short_label(*columns[k].col));
        pts.style = plot::Style::Markers, pts.colour = fixed ? plot::Blue : plot::Vermilion, pts.marker = marker(int(k) + 4);
        std::vector<double> err;
        for (const auto& v : studies[k]) {
          const MeanSe& kk = fixed ? v.k_fixed : v.k_free;
          // Columns a little apart at a shared pivot depth.
          pts.x.push_back(std::exp(v.mean_ln_z) * (1.0 + 0.05 * k)), pts.y.push_back(kk.mean), err.push_back(kk.se);
          zlo = std::min(zlo, pts.x.back()), zhi = std::max(zhi, pts.x.back());
        }
        pts.y_err = err;
        d.series.push_back(pts);
      }
    for (auto [k, style] : {std::pair{kPaperK, 2}, std::pair{kIndependentK, 3}}) {
      plot::Series line;
      line.line_style = style, line.colour = style == 2 ? plot::Black : plot::Grey, line.line_width = 1.2;
      line.x = {0.85 * zlo, 1.18 * zhi}, line.y = {k, k};  // short of the frame: it is no box edge
      d.series.push_back(line);
    }
    d.xmin = 0.8 * zlo, d.xmax = 1.25 * zhi;
    d.notes = {"dotted: k = 1 (paper); dashed: k = 1.2"};  // PLplot style 2 draws short dots, 3 long dashes
  }

  plot::Figure f;
  f.width = 1500, f.height = 1300;
  f.panels = {a, b, c, d};
  f.caption = fmt::format(
      "Fig. 9: 2D, n = 5/2, a = 1e4, v#dimpact#u = 0.01; m = r#dc#u = 1, g = 0.01: c in rows per time unit, z in rows below the surface\n"
      "voids semirandom, none touching, none in the top 3 rows; damped relaxation; placements defects.seed = 1 … {}\n"
      "verdict: {}",
      col0.seeds, fixed_supported ? fmt::format("exponent held at 1/6, k = {:.3f} ± {:.3f} (fits from z = {:g}, all columns)", k_deep.mean,
                                                k_deep.se_scaled, deep_from)
                                  : "undecided");
  write_png(f, dir, out.file);

  out.numbers = {{"file", out.file},
                 {"void_prefactor",
                  {{"protocols",
                    {{"fixed", "exponent held at 1/6: ln A = mean(ln c) − mean(ln z)/6 over the fit range's depths"},
                     {"free", "exponent free (the paper's protocol): least squares ln c = ln A + b ln z"},
                     {"identity", "ln(A/A0)_free = ln(A/A0)_fixed − (b − b0)·L, L = mean ln z of the range"},
                     {"k", "per placement, the slope of A/A0 against 1 − ε through (1, 1); mean ± s.e. over placements"}}},
                   {"verdict", verdict},
                   {"columns", columns_json},
                   {"zero_mass_defect", zero_mass},
                   {"paper", {{"claim", "c ∝ (1 − ε) z^(1/6), ε ≤ 12.5 %"}, {"k", kPaperK}}},
                   {"independent", {{"claim", "A/A0 ≈ 1 − 1.2 ε (one placement per ε, exponent held)"}, {"k", kIndependentK}}},
                   {"relaxation",
                    {{"columns_relaxed", relaxed},
                     {"worst_residual_ke_watch", worst_residual_ke},
                     {"worst_net_force", worst_net_force},
                     {"paper_column_seed1", relax_base}}},
                   {"refused", refused}}}};
  return out;
}

}  // namespace gp::figures
