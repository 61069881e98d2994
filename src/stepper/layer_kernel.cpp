#include "stepper/layer_kernel.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

#include "stepper/bond_force.hpp"
#include "stepper/kernel_law.hpp"
#include "stepper/row_vector.hpp"

// RowVec values pass only between always-inlined functions (see row_vector.hpp).
#pragma GCC diagnostic ignored "-Wpsabi"

namespace gp::kernel {

// A force slot holds one layer's bonds: [kind][component][row][lane], 18 rows of
// B·W doubles; the scratch holds two (layer L and the layer above, alternating).
namespace {
constexpr int W = kLayerWidth;
constexpr int kForceArrays = kLayerKinds * 3;
}  // namespace

LayerScratch::LayerScratch(int breadth) : buf(std::size_t(2) * kForceArrays * W * std::size_t(std::max(breadth, 0)), 0.0) {}

namespace {

// A layer's displacements: the state's arrays at the layer, or a ghost (x, y, z).
struct LayerDisp {
  const double *x, *y, *z;
};

GP_INLINE RowMask mask_of(const LaneInts& m) {
  RowMask v;
  std::memcpy(&v, m.data(), sizeof v);
  return v;
}
GP_INLINE RowVec lanes(RowVec v, const LaneInts& idx) { return __builtin_shuffle(v, mask_of(idx)); }

// v += h·a and u += dt·v for layer L's grains, in drift_range()'s arithmetic.
GP_INLINE void drift_layer(const LayerView& V, int L, double h, double dt) {
  const std::size_t PL = std::size_t(V.breadth) * W, b = std::size_t(L) * PL;
  double* const u[3] = {V.uz, V.ux, V.uy};
  double* const v[3] = {V.vz, V.vx, V.vy};
  const double* const a[3] = {V.az, V.ax, V.ay};
  for (int c = 0; c < 3; ++c)
    for (std::size_t i = b; i < b + PL; i += W) {
      const RowVec w = load_row8(v[c] + i) + h * load_row8(a[c] + i);
      store_row8(v[c] + i, w);
      store_row8(u[c] + i, load_row8(u[c] + i) + dt * w);
    }
}

// Layer L's six bonds per grain from the layer below (lo) and L itself (me), into F.
template <class Law>
GP_INLINE void layer_bonds(const LayerView& V, const Law& law, int L, const LayerDisp& lo, const LayerDisp& me,
                           double* __restrict F) {
  const LayerBonds& T = *V.bonds;
  const int B = V.breadth, PL = B * W;
  const LayerPattern& P = T.patterns[T.pattern_of[L]];
  const std::int64_t off = T.layer_offset[L];
  for (int r = 0; r < B; ++r) {
    const RowVec mx = load_row8(me.x + r * W), my = load_row8(me.y + r * W), mz = load_row8(me.z + r * W);
    for (int k = 0; k < kLayerKinds; ++k) {
      const bool down = k < kEast;
      const LayerDisp& src = down ? lo : me;
      const int pr = P.partner_row[r][k];
      const LaneInts& idx = P.partner_lane[r][k];
      const RowVec px = lanes(load_row8(src.x + pr * W), idx), py = lanes(load_row8(src.y + pr * W), idx),
                   pz = lanes(load_row8(src.z + pr * W), idx);
      // u_b − u_a: the owner is b of a down bond and a of an in-layer bond.
      const RowVec dx = down ? mx - px : px - mx, dy = down ? my - py : py - my, dz = down ? mz - pz : pz - mz;
      RowVec fx, fy, fz;
      if (off < 0) {
        const LayerBondConst& c = T.uniform[L][k];
        bond_force_3d(law, c.d0x, c.d0y, c.d0z, c.r0, c.delta0, c.f0x, c.f0y, c.f0z, dx, dy, dz, fx, fy, fz);
      } else {
        const LayerBondArrays& A = T.irregular[k];
        const std::size_t o = std::size_t(off) + r * W;
        bond_force_3d(law, load_row8(&A.d0x[o]), load_row8(&A.d0y[o]), load_row8(&A.d0z[o]), load_row8(&A.r0[o]),
                      load_row8(&A.delta0[o]), load_row8(&A.f0x[o]), load_row8(&A.f0y[o]), load_row8(&A.f0z[o]), dx, dy,
                      dz, fx, fy, fz);
        const RowMask alive = load_row8(&A.alive[o]) != 0.0;
        const RowVec zero = {};
        fx = select8(alive, fx, zero);
        fy = select8(alive, fy, zero);
        fz = select8(alive, fz, zero);
      }
      store_row8(F + std::size_t(k * 3 + 0) * PL + r * W, fx);
      store_row8(F + std::size_t(k * 3 + 1) * PL + r * W, fy);
      store_row8(F + std::size_t(k * 3 + 2) * PL + r * W, fz);
    }
  }
}

// Accelerations of layer L from its bonds (F) and those of the layer above (Fup; null at
// the top), the twelve terms in the order of layer_bonds.hpp's table; kicked if L ≥ kick_from.
GP_INLINE void layer_sum(const LayerView& V, int L, const double* __restrict F, const double* __restrict Fup, int kick_from,
                         double h) {
  const LayerBonds& T = *V.bonds;
  const int B = V.breadth, PL = B * W;
  const LayerPattern& P = T.patterns[T.pattern_of[L]];
  const LayerPattern* Pu = Fup ? &T.patterns[T.pattern_of[L + 1]] : nullptr;
  const LayerOrder& order = T.orders[T.order_of[L]];
  double* const acc[3] = {V.ax, V.ay, V.az};
  double* const vel[3] = {V.vx, V.vy, V.vz};
  const double* const res[3] = {V.residual_x, V.residual_y, V.residual_z};
  for (int r = 0; r < B; ++r) {
    const std::size_t g = std::size_t(L) * PL + r * W;
    const RowVec im = load_row8(V.inv_mass + g);
    for (int c = 0; c < 3; ++c) {
      auto bond = [&](const double* f, int k, int row) GP_INLINE_LAMBDA {
        return load_row8(f + std::size_t(k * 3 + c) * PL + row * W);
      };
      RowVec cand[kLayerTerms];
      for (int k = 0; k < 3; ++k) {
        cand[kOwnDown + k] = bond(F, kDown0 + k, r) * im;
        cand[kOwnInLayer + k] = -(bond(F, kEast + k, r) * im);
        const int kin = kEast + k;
        cand[kInLayerOnMe + k] = lanes(bond(F, kin, P.owner_row[r][kin]), P.owner_lane[r][kin]) * im;
        cand[kUpOnMe + k] = Pu ? -(lanes(bond(Fup, k, Pu->owner_row[r][k]), Pu->owner_lane[r][k]) * im) : RowVec{};
      }
      RowVec s = {};
      for (int p = 0; p < kLayerTerms; ++p) {
        const TermChoice& t = order[r][p];
        s += select8(mask_of(t.use_other), cand[t.other], cand[t.normal]);
      }
      if (res[c]) s += load_row8(res[c] + g) * im;
      store_row8(acc[c] + g, s);
      if (L >= kick_from) store_row8(vel[c] + g, load_row8(vel[c] + g) + h * s);
    }
  }
}

// The layer pipeline over [l_begin, l_end): layer L+1 is drifted (if ≥ drift_from) and its
// bonds computed just before layer L is summed, so each layer is read once a step.
template <class Law>
GP_INLINE void layers_pipeline(const LayerView& V, const Law& law, LayerScratch& s, int l_begin, int l_end, int kick_from,
                               int drift_from, double h, double dt, const LayerGhosts& ghosts) {
  const int H = V.layers;
  const std::size_t PL = std::size_t(V.breadth) * W;
  auto disp = [&](int L) GP_INLINE_LAMBDA {
    const double* ghost = L == l_begin - 1 ? ghosts.below : L == l_end ? ghosts.above : nullptr;
    if (ghost) return LayerDisp{ghost, ghost + PL, ghost + 2 * PL};
    if (L >= drift_from) drift_layer(V, L, h, dt);
    const std::size_t g = std::size_t(L) * PL;
    return LayerDisp{V.ux + g, V.uy + g, V.uz + g};
  };
  auto forces = [&](int L) GP_INLINE_LAMBDA { return s.buf.data() + std::size_t(L % 2) * kForceArrays * PL; };
  LayerDisp below = disp(l_begin - 1), here = disp(l_begin);
  layer_bonds(V, law, l_begin, below, here, forces(l_begin));
  for (int L = l_begin; L < l_end; ++L) {
    const bool top = L + 1 >= H;
    if (!top) {
      const LayerDisp above = disp(L + 1);
      layer_bonds(V, law, L + 1, here, above, forces(L + 1));
      here = above;
    }
    layer_sum(V, L, forces(L), top ? nullptr : forces(L + 1), kick_from, h);
  }
}

constexpr int kNever = std::numeric_limits<int>::max();

}  // namespace

GP_SIMD_CLONES
void layer_accelerations(const LayerView& V, const ContactLaw& p, LayerScratch& s, int l_begin, int l_end, bool kick,
                         int kick_from, double h) {
  if (l_begin >= l_end) return;
  dispatch_kernel_law(p, [&](const auto& law) GP_INLINE_LAMBDA {
    layers_pipeline(V, law, s, l_begin, l_end, kick ? kick_from : kNever, kNever, h, 0.0, LayerGhosts{});
  });
}

GP_SIMD_CLONES
void layer_verlet_fused_part(const LayerView& V, const ContactLaw& p, LayerScratch& s, int l_begin, int l_end, int lo,
                             double h, double dt, const LayerGhosts& ghosts) {
  if (l_begin >= l_end) return;
  dispatch_kernel_law(p, [&](const auto& law) GP_INLINE_LAMBDA {
    layers_pipeline(V, law, s, l_begin, l_end, lo, lo, h, dt, ghosts);
  });
}

void layer_ghost(const LayerView& V, int L, int lo, double h, double dt, double* out) {
  const std::size_t PL = std::size_t(V.breadth) * W, g = std::size_t(L) * PL;
  const double* const u[3] = {V.ux, V.uy, V.uz};
  const double* const v[3] = {V.vx, V.vy, V.vz};
  const double* const a[3] = {V.ax, V.ay, V.az};
  for (int c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < PL; ++i) {
      double x = u[c][g + i];
      if (L >= lo) x = x + dt * (v[c][g + i] + h * a[c][g + i]);  // drift_layer's arithmetic
      out[std::size_t(c) * PL + i] = x;
    }
}

}  // namespace gp::kernel
