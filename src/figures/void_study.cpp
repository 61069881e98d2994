#include "figures/void_study.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "analysis/scaling_fits.hpp"
#include "builder/defects.hpp"
#include "figures/common.hpp"
#include "observers/speed_profile.hpp"

namespace gp::figures {

MeanSe mean_se(const std::vector<double>& v) {
  MeanSe m;
  m.n = int(v.size());
  if (v.empty()) return m;
  m.mean = 0;
  for (double x : v) m.mean += x;
  m.mean /= m.n;
  if (m.n < 2) return m;
  double q = 0;
  for (double x : v) q += (x - m.mean) * (x - m.mean);
  m.sd = std::sqrt(q / (m.n - 1));
  m.se = m.sd / std::sqrt(double(m.n));
  return m;
}

json to_json(const MeanSe& m) { return {{"mean", num(m.mean)}, {"se", num(m.se)}, {"sd", num(m.sd)}, {"n", m.n}}; }

std::vector<double> study_depths(double from, double to) { return log_spaced_depths(from, to, 16); }

RangeFit fit_over(const Simulation& s, double from, double to) {
  RangeFit f;
  const auto z = study_depths(from, to);
  std::vector<double> ln_z, ln_c;
  for (double d : z) {
    const double c = local_speed(s.front_track(), d, s.scene().analysis.window);
    if (!(c > 0) || !std::isfinite(c)) return f;  // the front did not cover this depth's window
    ln_z.push_back(std::log(d)), ln_c.push_back(std::log(c));
  }
  if (ln_z.size() < 3) return f;
  const LinearFit line = linear_fit(ln_z, ln_c);
  double mean_ln_c = 0, mean_ln_z = 0;
  for (std::size_t i = 0; i < ln_z.size(); ++i) mean_ln_c += ln_c[i], mean_ln_z += ln_z[i];
  mean_ln_c /= ln_z.size(), mean_ln_z /= ln_z.size();
  f.complete = true;
  f.points = int(ln_z.size());
  f.mean_ln_z = mean_ln_z;
  f.var_ln_z = 0;
  for (double x : ln_z) f.var_ln_z += (x - mean_ln_z) * (x - mean_ln_z) / ln_z.size();
  f.A_fixed = std::exp(mean_ln_c - mean_ln_z / 6.0);
  f.A_free = std::exp(line.intercept);
  f.b = line.slope;
  return f;
}

VoidRangeStudy study_range(const RangeFit& pristine, const std::vector<VoidSample>& samples,
                           const std::vector<double>& eps_nominal, double from, double to) {
  VoidRangeStudy r;
  r.from = from, r.to = to, r.pristine = pristine, r.mean_ln_z = pristine.mean_ln_z;
  if (!pristine.complete) return r;
  std::vector<double> nominal = eps_nominal;
  std::sort(nominal.begin(), nominal.end());
  nominal.erase(std::unique(nominal.begin(), nominal.end()), nominal.end());
  struct Point {
    double eps, rel_fixed, rel_free, db;
  };
  std::map<int, std::map<double, Point>> by_seed;  // seed → nominal ε → point
  double sxy = 0, sxx = 0, syy = 0;                // pooled within-ε (co)variances of ln(A/A0)_free and b − b0
  for (double e : nominal) {
    VoidRangeStudy::ByEps b;
    b.eps_nominal = e;
    std::vector<double> eps, fixed, free, db;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const auto& s = samples[i];
      if (eps_nominal[i] != e || !s.fit.complete) continue;
      const Point p{s.eps, s.fit.A_fixed / pristine.A_fixed, s.fit.A_free / pristine.A_free, s.fit.b - pristine.b};
      eps.push_back(p.eps), fixed.push_back(p.rel_fixed), free.push_back(p.rel_free), db.push_back(p.db);
      by_seed[s.seed][e] = p;
    }
    b.eps = mean_se(eps), b.rel_fixed = mean_se(fixed), b.rel_free = mean_se(free), b.db = mean_se(db);
    r.by_eps.push_back(b);
    double ln_mean = 0;
    for (double x : free) ln_mean += std::log(x) / free.size();
    for (std::size_t i = 0; i < free.size(); ++i) {
      const double x = std::log(free[i]) - ln_mean, y = db[i] - b.db.mean;
      sxy += x * y, sxx += x * x, syy += y * y;
    }
  }
  std::vector<double> k_fixed, k_free, k_diff, beta;
  for (const auto& [seed, points] : by_seed) {
    if (points.size() != nominal.size()) continue;  // a placement missing an ε would bias its k
    std::vector<double> x{1.0}, y_fixed{1.0}, y_free{1.0}, e{0.0}, y_db{0.0};
    for (const auto& [en, p] : points)
      x.push_back(1.0 - p.eps), y_fixed.push_back(p.rel_fixed), y_free.push_back(p.rel_free), e.push_back(p.eps),
          y_db.push_back(p.db);
    const double kf = linear_fit(x, y_fixed).slope, kr = linear_fit(x, y_free).slope;
    k_fixed.push_back(kf), k_free.push_back(kr), k_diff.push_back(kf - kr), beta.push_back(linear_fit(e, y_db).slope);
    r.seeds_used.push_back(seed);
  }
  r.k_fixed_by_seed = k_fixed, r.k_free_by_seed = k_free;
  r.corr_fit = -pristine.mean_ln_z / std::sqrt(pristine.mean_ln_z * pristine.mean_ln_z + pristine.var_ln_z);
  if (sxx > 0 && syy > 0) r.corr_placements = sxy / std::sqrt(sxx * syy);
  r.k_fixed = mean_se(k_fixed), r.k_free = mean_se(k_free), r.k_difference = mean_se(k_diff), r.beta = mean_se(beta);
  r.k_difference_from_beta = -r.mean_ln_z * r.beta.mean;
  return r;
}

json to_json(const VoidRangeStudy& r) {
  json by = json::array();
  for (const auto& b : r.by_eps)
    by.push_back({{"eps_nominal", b.eps_nominal}, {"eps", num(b.eps.mean)}, {"placements", b.rel_fixed.n},
                  {"A_rel_fixed", to_json(b.rel_fixed)}, {"A_rel_free", to_json(b.rel_free)}, {"b_minus_b0", to_json(b.db)}});
  return {{"fit_range", {r.from, r.to}},
          {"mean_ln_z", num(r.mean_ln_z)},
          {"pristine", {{"A_fixed", num(r.pristine.A_fixed)}, {"A_free", num(r.pristine.A_free)}, {"b", num(r.pristine.b)},
                        {"points", r.pristine.points}}},
          {"by_eps", by},
          {"k_fixed", to_json(r.k_fixed)},
          {"k_free", to_json(r.k_free)},
          {"k_fixed_minus_free", to_json(r.k_difference)},
          {"db_deps", to_json(r.beta)},
          {"k_fixed_minus_free_from_db_deps", num(r.k_difference_from_beta)},
          {"placements_in_k", r.seeds_used},
          {"k_fixed_by_placement", r.k_fixed_by_seed},
          {"k_free_by_placement", r.k_free_by_seed},
          {"corr_lnA_b_one_fit", num(r.corr_fit)},
          {"corr_lnA_b_over_placements", num(r.corr_placements)}};
}

SidewaysEnergy sideways_energy(const Simulation& s, double behind) {
  SidewaysEnergy e;
  const ColumnModel& m = s.model();
  const ColumnState& st = s.state();
  e.injected = s.injected_energy();
  if (m.dimension != 2 || !(e.injected > 0)) return e;
  e.max_rel = s.stats().sideways_ke_max / e.injected;
  // Grains touching a removed site: within 1.2 r_c of its reference position (lattice neighbours
  // sit at r_c, the next shell at √3 r_c), x periodic.
  std::set<std::size_t> near;
  const int W = m.width;
  for (int v : s.defects().void_sites) {
    const int row = v / W;
    for (int r = std::max(0, row - 1); r <= std::min(m.rows - 1, row + 1); ++r)
      for (int j = 0; j < W; ++j) {
        const std::size_t g = std::size_t(r) * W + j;
        if (!m.present[g]) continue;
        double dx = std::fabs(m.x0[g] - m.x0[v]);
        dx = std::min(dx, m.box_width - dx);
        const double dz = m.z0[g] - m.z0[v];
        if (dx * dx + dz * dz < 1.44 * m.r_c * m.r_c) near.insert(g);
      }
  }
  const double front = s.front_depth();
  double side_all = 0, side_behind = 0, vert_behind = 0, side_near = 0;
  long n_behind = 0, n_near = 0;
  for (std::size_t g = 0; g < m.grain_count(); ++g) {
    if (!m.present[g] || m.inv_mass[g] == 0.0) continue;
    const double kx = 0.5 * m.mass[g] * st.vx[g] * st.vx[g], kz = 0.5 * m.mass[g] * st.vz[g] * st.vz[g];
    side_all += kx;
    if (m.depth_of_row(int(g / W)) >= front - behind) continue;
    side_behind += kx, vert_behind += kz, ++n_behind;
    if (near.count(g)) side_near += kx, ++n_near;
  }
  e.final_rel = side_all / e.injected;
  e.behind_sideways_rel = side_behind / e.injected;
  e.behind_vertical_rel = vert_behind / e.injected;
  if (n_behind > 0 && !near.empty()) {
    e.near_void_grain_fraction = double(n_near) / n_behind;
    e.near_void_share = side_behind > 0 ? side_near / side_behind : NAN;
    const long n_away = n_behind - n_near;
    if (n_near > 0 && n_away > 0 && side_behind > side_near)
      e.near_over_away = (side_near / n_near) / ((side_behind - side_near) / n_away);
  }
  return e;
}

json to_json(const SidewaysEnergy& e) {
  return {{"injected", e.injected},
          {"max_rel", num(e.max_rel)},
          {"final_rel", num(e.final_rel)},
          {"behind_sideways_rel", num(e.behind_sideways_rel)},
          {"behind_vertical_rel", num(e.behind_vertical_rel)},
          {"near_void_grain_fraction", num(e.near_void_grain_fraction)},
          {"near_void_share", num(e.near_void_share)},
          {"near_over_away", num(e.near_over_away)}};
}

}  // namespace gp::figures
