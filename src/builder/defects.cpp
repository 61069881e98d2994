#include "builder/defects.hpp"
#include "kinds/column_kind.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "builder/ground_state.hpp"

namespace gp {

namespace {

// No voids in the top rows: two grains of the surface row bridging a void in
// the row below form a frictionless four-bar linkage (support–grain–grain–
// support) that only gravity holds, and it falls in (seen at ε = 12.5 %,
// W = 8: a surface grain rolled into the void under the damped relaxation).
// Deeper, the rows above brace such arches.
constexpr int kVoidFreeSurfaceRows = 3;

// splitmix64: a tiny, portable generator, so a seed gives the same column everywhere.
struct SplitMix {
  std::uint64_t x;
  std::uint64_t next() {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, n) (n small: the modulo bias is ~n / 2^64).
  std::size_t below(std::size_t n) { return std::size_t(next() % n); }
};

[[noreturn]] void defect_error(const Scene& s, const std::string& key, const std::string& why) {
  throw SceneError(fmt::format("{}: key '{}': {}", s.source_name, key, why));
}

std::vector<std::vector<int>> neighbours(const ColumnModel& m) {
  std::vector<std::vector<int>> nb(m.grain_count());
  for (std::size_t c = 0; c < m.contact_count(); ++c) {
    nb[m.ca[c]].push_back(m.cb[c]);
    nb[m.cb[c]].push_back(m.ca[c]);
  }
  return nb;
}

void fill_row_index(ColumnModel& m) {
  m.contact_row_begin.assign(m.rows + 1, 0);
  std::vector<int> count(m.rows, 0);
  for (auto a : m.ca) count[a / m.layer_size()]++;
  for (int r = 0; r < m.rows; ++r) m.contact_row_begin[r + 1] = m.contact_row_begin[r] + count[r];
}

double mean_free_mass(const ColumnModel& m) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < m.grain_count(); ++i)
    if (m.inv_mass[i] > 0) sum += m.mass[i], ++n;
  return n ? sum / n : 0.0;
}

// Unbonded pairs among the neighbours of each void: they meet only if the void closes.
GrainPairs void_neighbour_pairs(const ColumnModel& pristine, const std::vector<int>& removed) {
  const auto nb = neighbours(pristine);
  std::set<int> gone(removed.begin(), removed.end());
  std::set<std::pair<int, int>> pairs;
  for (int v : removed) {
    std::vector<int> around;
    for (int q : nb[v])
      if (!gone.count(q)) around.push_back(q);
    for (std::size_t i = 0; i < around.size(); ++i)
      for (std::size_t j = i + 1; j < around.size(); ++j) {
        int p = around[i], q = around[j];
        if (std::find(nb[p].begin(), nb[p].end(), q) != nb[p].end()) continue;  // bonded
        if (pristine.inv_mass[p] == 0.0 && pristine.inv_mass[q] == 0.0) continue;  // both in the fixed bottom row
        pairs.insert({std::min(p, q), std::max(p, q)});
      }
  }
  return {pairs.begin(), pairs.end()};
}

}  // namespace

bool scene_has_defects(const Scene& s) {
  const auto& d = s.defects;
  return d.void_fraction > 0 || d.void_every_rows > 0 || (d.mass_fraction > 0 && d.mass_ratio != 1.0);
}

int void_count(const Scene& s) {
  // Voids go one per block of rows in rows 1 .. H−1−kVoidFreeSurfaceRows; ε is
  // counted against those rows (the reported fraction is against every free grain).
  const int free_rows = std::max(0, s.column.grains - 1 - kVoidFreeSurfaceRows);
  if (!column_kind(s.column.dimension).holds_voids) return 0;
  if (s.defects.void_every_rows > 0) return free_rows / s.defects.void_every_rows;
  return int(std::lround(s.defects.void_fraction * column_kind(s.column.dimension).grains_per_layer(s.column) * free_rows));
}

std::vector<int> choose_void_sites(const ColumnModel& p, int count, std::uint64_t seed) {
  std::vector<int> removed;
  if (count <= 0) return removed;
  const int W = p.layer_size(), free_rows = p.rows - 1 - kVoidFreeSurfaceRows;  // rows that may hold voids
  if (free_rows < 1 || count > W * free_rows)
    throw SceneError(fmt::format("key 'defects.void_fraction': {} voids do not fit in the {} rows below the top {}",
                                 count, free_rows, kVoidFreeSurfaceRows));
  const auto nb = neighbours(p);
  std::vector<std::uint8_t> blocked(p.grain_count(), 0);  // removed, or touching a removed site
  SplitMix rng{seed ^ 0x766f696473ull};                    // "voids"
  for (int k = 0; k < count; ++k) {
    // Block k: rows [1 + ⌊k H'/N⌋, 1 + ⌊(k+1) H'/N⌋), at least one row.
    const int r0 = 1 + int((long long)k * free_rows / count);
    const int r1 = std::max(r0 + 1, 1 + int((long long)(k + 1) * free_rows / count));
    std::vector<int> options;
    for (int r = r0; r < r1; ++r)
      for (int j = 0; j < W; ++j)
        if (!blocked[r * W + j]) options.push_back(r * W + j);
    if (options.empty())
      throw SceneError(fmt::format(
          "key 'defects.void_fraction': cannot remove {} grains without two touching voids (rows {}–{} have no free "
          "site left); lower defects.void_fraction or widen the column",
          count, r0, r1 - 1));
    const int site = options[rng.below(options.size())];
    removed.push_back(site);
    blocked[site] = 1;
    for (int q : nb[site]) blocked[q] = 1;
  }
  return removed;
}

std::vector<double> bimodal_masses(const ColumnModel& p, double fraction, double ratio, double m, std::uint64_t seed) {
  std::vector<double> mass(p.grain_count(), m);
  std::vector<int> free;
  for (std::size_t i = 0; i < p.grain_count(); ++i)
    if (p.inv_mass[i] > 0 && p.present[i]) free.push_back(int(i));
  const std::size_t K = std::size_t(std::llround(fraction * double(free.size())));
  SplitMix rng{seed ^ 0x6d61737365ull};  // "masse"
  // Partial Fisher–Yates: the first K entries are a uniform random K-subset.
  for (std::size_t k = 0; k < K && k < free.size(); ++k) {
    std::swap(free[k], free[k + rng.below(free.size() - k)]);
    mass[free[k]] = ratio * m;
  }
  return mass;
}

ColumnModel build_layerwise(const Scene& s, const std::vector<double>& masses, const std::vector<int>& removed) {
  const ColumnKind& kind = column_kind(s.column.dimension);
  ColumnModel m = kind.build_pristine(s);
  const int W = m.layer_size(), H = m.rows;
  m.mass = masses;
  for (int v : removed) m.present[v] = 0;
  for (std::size_t i = 0; i < m.grain_count(); ++i)
    m.inv_mass[i] = (int(i) < W || !m.present[i]) ? 0.0 : 1.0 / m.mass[i];

  // Keep only bonds between present grains (order, sorted by the row of a, is preserved).
  ColumnModel k = m;
  k.ca.clear(), k.cb.clear(), k.d0x.clear(), k.d0y.clear(), k.d0z.clear(), k.r0.clear(), k.delta0.clear();
  for (std::size_t c = 0; c < m.contact_count(); ++c) {
    if (!m.present[m.ca[c]] || !m.present[m.cb[c]]) continue;
    k.ca.push_back(m.ca[c]);
    k.cb.push_back(m.cb[c]);
    k.d0x.push_back(m.d0x[c]);
    if (!m.d0y.empty()) k.d0y.push_back(m.d0y[c]);
    k.d0z.push_back(m.d0z[c]);
    k.r0.push_back(m.r0[c]);
    k.delta0.push_back(m.delta0[c]);
  }
  m = std::move(k);

  // Row r's bonds up to row r+1 share the weight of rows r+1..H−1 equally: a bond's vertical load
  // times the kind's bonds per grain is the load of a lattice column carrying as much.
  std::vector<double> row_mass(H, 0.0);
  std::vector<int> bonds_up(H, 0);
  for (std::size_t i = 0; i < m.grain_count(); ++i)
    if (m.present[i]) row_mass[i / W] += m.mass[i];
  for (std::size_t c = 0; c < m.contact_count(); ++c)
    if (m.cb[c] / W == m.ca[c] / W + 1) bonds_up[m.ca[c] / W]++;
  const ContactLaw& law = m.law;
  std::vector<double> delta(H, 0.0), h(H, 0.0);
  double above = 0.0;
  for (int r = H - 2; r >= 0; --r) {
    above += row_mass[r + 1];
    delta[r] = kind.overlap_for_load(law, kind.bonds_below * (m.g * above / bonds_up[r]));
    const double len = m.r_c - delta[r], reach = kind.bond_reach * m.r_c;
    h[r] = std::sqrt(len * len - reach * reach);
  }
  double z = 0.0;
  for (int r = 0; r < H; ++r) {
    for (int j = 0; j < W; ++j) m.z0[r * W + j] = z;
    z += h[r];
  }
  for (std::size_t c = 0; c < m.contact_count(); ++c) {
    const int r = m.ca[c] / W;
    if (m.cb[c] / W != r + 1) continue;  // in-row bonds stay touching at zero force
    m.d0z[c] = h[r];
    m.delta0[c] = delta[r];
    m.r0[c] = m.r_c - delta[r];
  }
  fill_row_index(m);
  // f0 from the kernel's law, then the per-grain imbalance this row-wise guess leaves.
  rebase_on_state(m, make_rest_state(m));
  return m;
}

DefectiveColumn build_defective_column(const Scene& s, const RelaxationSchedule& schedule) {
  DefectiveColumn out;
  DefectReport& rep = out.report;
  rep.any = scene_has_defects(s) || !s.inclusions.empty();
  rep.mass_ratio = s.defects.mass_ratio;
  // The kind builds the pristine column, then the one with the defects: exactly where its ground
  // state stays exact (the 1D sum rule holds for any masses), else a layer-wise guess relaxed here.
  const ColumnKind& kind = column_kind(s.column.dimension);
  ColumnModel pristine = kind.build_pristine(s);
  if (!rep.any) {
    out.model = std::move(pristine);
    rep.mean_mass = s.physics.mass;
    return out;
  }
  const int nv = void_count(s);
  rep.void_sites = choose_void_sites(pristine, nv, s.defects.seed);
  ColumnModel marked = pristine;
  for (int v : rep.void_sites) marked.present[v] = 0, marked.inv_mass[v] = 0.0;
  std::vector<double> masses = s.defects.mass_fraction > 0 ? bimodal_masses(marked, s.defects.mass_fraction,
                                                                             s.defects.mass_ratio, s.physics.mass,
                                                                             s.defects.seed)
                                                           : std::vector<double>(pristine.grain_count(), s.physics.mass);
  // The random defects' masses, before the inclusions overwrite theirs: only those count as mass defects.
  std::vector<std::uint8_t> in_inclusion(pristine.grain_count(), 0);
  rep.inclusions = inclusion_sites(s, pristine);
  for (const auto& site : rep.inclusions)
    for (int g : site.grains) in_inclusion[g] = 1;
  std::vector<int> removed = rep.void_sites;
  apply_inclusions(s, rep.inclusions, masses, removed);
  rep.cavity_grains = int(removed.size() - rep.void_sites.size());
  out.model = kind.build_with_defects(s, masses, removed);
  if (!(kind.exact_with_mass_defects && removed.empty())) {
    const GrainPairs pairs = void_neighbour_pairs(pristine, removed);
    rep.relaxed = true;
    rep.relaxation = relax_column(out.model, pairs, schedule);
    const auto& rx = rep.relaxation;
    const auto cavity = std::find_if(s.inclusions.begin(), s.inclusions.end(), [](const InclusionDef& e) { return e.is_void; });
    const std::string key = nv > 0 ? (s.defects.void_every_rows > 0 ? "defects.void_every_rows" : "defects.void_fraction")
                            : cavity != s.inclusions.end() ? fmt::format("inclusion[{}].void", cavity - s.inclusions.begin() + 1)
                            : s.defects.mass_fraction > 0 ? "defects.mass_fraction"
                                                           : "inclusion[1].mass_ratio";
    if ((rx.void_closed || rx.reorganised) && nv == 0 && !removed.empty())
      defect_error(s, key, fmt::format("the column cannot hold its cavity of {} grains: {}; make it smaller or stiffen the "
                                       "grains (physics.a)",
                                       removed.size(), rx.summary()));
    if (rx.void_closed || rx.reorganised)
      defect_error(s, key,
                   nv > 0 ? fmt::format("the column cannot hold {} voids (ε = {:.4g}): {}; lower the void fraction or "
                                        "stiffen the grains (physics.a)",
                                        nv, double(nv) / (kind.grains_per_layer(s.column) * (s.column.grains - 1)), rx.summary())
                          : fmt::format("the column cannot carry its {} at rest: {}; stiffen the grains (physics.a) "
                                        "or lower the mass ratio",
                                        s.defects.mass_fraction > 0 ? "mass defects" : "inclusions", rx.summary()));
    if (!rx.converged)
      defect_error(s, key, fmt::format("the damped column did not settle into a rest state: {}", rx.summary()));
  }
  const ColumnModel& m = out.model;
  const int free = m.free_grain_count() + int(removed.size());  // free sites before removal
  rep.voids = int(rep.void_sites.size());
  rep.void_fraction = free > 0 ? double(rep.voids) / free : 0.0;
  rep.void_spacing_rows = rep.voids > 0 ? double(m.rows - 1) / rep.voids : 0.0;
  for (std::size_t i = 0; i < m.grain_count(); ++i)
    if (m.inv_mass[i] > 0 && m.mass[i] != s.physics.mass && !in_inclusion[i]) rep.mass_defects++;
  rep.mass_fraction = m.free_grain_count() > 0 ? double(rep.mass_defects) / m.free_grain_count() : 0.0;
  rep.mean_mass = mean_free_mass(m);
  return out;
}

}  // namespace gp
