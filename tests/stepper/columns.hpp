// Test columns for the step kernels: pristine, with voids, asymmetric kicks.
#pragma once

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include "builder/ground_state.hpp"
#include "model/column.hpp"
#include "scene/scene.hpp"
#include "stepper/stepper.hpp"

namespace gp::test {

inline ColumnModel column_model(std::vector<std::string> overrides) {
  // Run-control keys only need to be consistent with a short column.
  overrides.insert(overrides.begin(), {"run.until_depth=10", "analysis.fit_from=2", "analysis.fit_to=8"});
  Scene s = parse_scene(default_scene_text(), "<test>", overrides);
  return s.column.dimension == 1 ? build_chain_1d(s) : build_lattice_2d(s);
}

// Removes grains as voids do: no mass to move, no contacts. The relative force
// form keeps the ground state an exact rest state of the resulting equations,
// which is all a kernel-identity test needs (the physics of voids needs a
// relaxed ground state; that is the builder's business).
inline void punch_voids(ColumnModel& m, const std::vector<int>& grains) {
  for (int g : grains) {
    m.present[g] = 0;
    m.inv_mass[g] = 0.0;
  }
  ColumnModel k = m;
  k.ca.clear(), k.cb.clear(), k.d0x.clear(), k.d0z.clear(), k.r0.clear(), k.delta0.clear();
  k.f0.clear(), k.f0x.clear(), k.f0z.clear();
  for (std::size_t c = 0; c < m.contact_count(); ++c) {
    if (!m.present[m.ca[c]] || !m.present[m.cb[c]]) continue;
    k.ca.push_back(m.ca[c]), k.cb.push_back(m.cb[c]), k.d0x.push_back(m.d0x[c]), k.d0z.push_back(m.d0z[c]);
    k.r0.push_back(m.r0[c]), k.delta0.push_back(m.delta0[c]), k.f0.push_back(m.f0[c]), k.f0x.push_back(m.f0x[c]);
    k.f0z.push_back(m.f0z[c]);
  }
  k.contact_row_begin.assign(k.rows + 1, 0);
  for (auto a : k.ca) k.contact_row_begin[a / k.width + 1]++;
  for (int r = 0; r < k.rows; ++r) k.contact_row_begin[r + 1] += k.contact_row_begin[r];
  m = std::move(k);
}

// Every 37th grain above row 2 of a 2D model, one per row at most: about W/37 of the grains.
inline std::vector<int> void_sites(const ColumnModel& m, int upto_row) {
  std::vector<int> v;
  for (int g = 3 * m.width; g < upto_row * m.width; g += 37) v.push_back(g);
  return v;
}

// A kick that breaks the lattice's left–right symmetry: every top grain moves
// down at a different speed and sideways.
inline void asymmetric_kick(const ColumnModel& m, ColumnState& s, double v) {
  const int W = m.width, top = m.rows - 1;
  for (int j = 0; j < W; ++j) {
    const std::size_t i = std::size_t(top) * W + j;
    s.vz[i] = -v * (1.0 + 0.13 * j);
    if (m.dimension == 2) s.vx[i] = 0.2 * v * std::sin(1.7 * j + 0.3);
  }
}

// FTZ/DAZ, as Simulation::advance sets them.
struct FlushDenormals {
#if defined(__SSE__)
  unsigned saved = _mm_getcsr();
  FlushDenormals() { _mm_setcsr(saved | 0x8040); }
  ~FlushDenormals() { _mm_setcsr(saved); }
#endif
};

inline bool same_bits(const GrainArray& a, const GrainArray& b, std::size_t from = 0) {
  if (a.size() != b.size()) return false;
  return std::memcmp(a.data() + from, b.data() + from, (a.size() - from) * sizeof(double)) == 0;
}

}  // namespace gp::test
