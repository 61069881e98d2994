#include "stepper/lattice_kernel.hpp"

#include <algorithm>
#include <limits>
#include <type_traits>
#include <utility>

#include "stepper/bond_force.hpp"
#include "stepper/kernel_law.hpp"
#include "stepper/row_vector.hpp"

// Row8/Bonds8 (RowVec structs) pass only between always-inlined functions (see row_vector.hpp).
#pragma GCC diagnostic ignored "-Wpsabi"

namespace gp::kernel {

// A thread's buffers: ring slots for the rows of a block of kBlockRows rows and
// the row on each side. Each row is padded with one periodic ghost per side,
// g[0] = x[W−1], g[1 … W] = x[0 … W−1], g[W+1] = x[0], so that x[j−1], x[j] and
// x[j+1] (periodic) are plain loads at g + j, g + j + 1, g + j + 2. A slot holds a
// row of displacements (x, z) and the row's bond forces (x, z for DL, DR, E).
namespace {
constexpr int kBlockRows = 8;
constexpr int kSlots = kBlockRows + 2;
constexpr int kArraysPerSlot = 2 + 6;
}  // namespace

LatticeScratch::LatticeScratch(int w)
    : buf(std::size_t(kSlots) * kArraysPerSlot * std::size_t(std::max(w, 0) + 2), 0.0), width(w) {}

namespace {

// A row of displacements (x, z), ghost-padded.
struct RowDisp {
  double *x, *z;
};
// A row's bond forces on b, ghost-padded: x and z for DL, DR, E.
struct RowForces {
  double *x[3], *z[3];
};

GP_INLINE void pad(int W, double* g) {
  g[0] = g[W];
  g[W + 1] = g[1];
}

// Copies row r of (ux, uz) into a padded row.
GP_INLINE void load_row(const LatticeView& L, int W, int r, const RowDisp& d) {
  const double* __restrict x = L.ux + std::size_t(r) * W;
  const double* __restrict z = L.uz + std::size_t(r) * W;
  double* __restrict gx = d.x + 1;
  double* __restrict gz = d.z + 1;
  for (int j = 0; j < W; ++j) {
    gx[j] = x[j];
    gz[j] = z[j];
  }
  pad(W, d.x);
  pad(W, d.z);
}

// Copies a ghost row (x then z, W each) into a padded row.
GP_INLINE void load_ghost(int W, const double* __restrict ghost, const RowDisp& d) {
  for (int j = 0; j < W; ++j) {
    d.x[j + 1] = ghost[j];
    d.z[j + 1] = ghost[W + j];
  }
  pad(W, d.x);
  pad(W, d.z);
}

// Constants of a uniform row: the same for every bond of a kind (loop invariant).
struct UniformConsts {
  const BondConst* c;
  GP_INLINE double d0x(int) const { return c->d0x; }
  GP_INLINE double d0z(int) const { return c->d0z; }
  GP_INLINE double r0(int) const { return c->r0; }
  GP_INLINE double delta0(int) const { return c->delta0; }
  GP_INLINE double f0x(int) const { return c->f0x; }
  GP_INLINE double f0z(int) const { return c->f0z; }
  GP_INLINE bool alive(int) const { return true; }
};

// Constants of an irregular row: per bond, plus the alive mask.
struct BondConsts {
  const double *d0x_, *d0z_, *r0_, *delta0_, *f0x_, *f0z_, *alive_;
  GP_INLINE double d0x(int j) const { return d0x_[j]; }
  GP_INLINE double d0z(int j) const { return d0z_[j]; }
  GP_INLINE double r0(int j) const { return r0_[j]; }
  GP_INLINE double delta0(int j) const { return delta0_[j]; }
  GP_INLINE double f0x(int j) const { return f0x_[j]; }
  GP_INLINE double f0z(int j) const { return f0z_[j]; }
  GP_INLINE bool alive(int j) const { return alive_[j] != 0.0; }
};

// F(δ) n̂ − f0 n̂0 for W bonds from grains a to grains b, with the overlap taken
// without cancellation against the ground-state geometry (as contact_overlap()).
// The arithmetic is the contact-list kernel's, operation for operation.
template <class Law, class K, bool Masked>
GP_INLINE void bond_loop(int W, const Law& law, const K& k, const double* __restrict axp, const double* __restrict azp,
                         const double* __restrict bxp, const double* __restrict bzp, double* __restrict fxo,
                         double* __restrict fzo) {
  for (int j = 0; j < W; ++j) {
    double fx, fz;
    bond_force(law, k.d0x(j), k.d0z(j), k.r0(j), k.delta0(j), k.f0x(j), k.f0z(j), bxp[j] - axp[j], bzp[j] - azp[j], fx, fz);
    if constexpr (Masked) {
      fx = k.alive(j) ? fx : 0.0;
      fz = k.alive(j) ? fz : 0.0;
    }
    fxo[j] = fx;
    fzo[j] = fz;
  }
}

// Bond forces of row r from the padded rows below (lo) and of r itself (me).
// Odd rows rest on grains (j, j+1) of the row below, even rows on (j−1, j).
template <class Law>
GP_INLINE void row_bonds(const LatticeView& L, int W, const Law& law, int r, const RowDisp& lo, const RowDisp& me,
                         const RowForces& out) {
  const bool odd = r % 2 == 1;
  const double *dlx = lo.x + (odd ? 1 : 0), *dlz = lo.z + (odd ? 1 : 0);
  const double *drx = lo.x + (odd ? 2 : 1), *drz = lo.z + (odd ? 2 : 1);
  const double *cx = me.x + 1, *cz = me.z + 1, *ex = me.x + 2, *ez = me.z + 2;
  double* o[6] = {out.x[kDL] + 1, out.z[kDL] + 1, out.x[kDR] + 1, out.z[kDR] + 1, out.x[kE] + 1, out.z[kE] + 1};
  const std::int64_t off = L.bonds->row_offset[r];
  if (off < 0) {
    const auto& u = L.bonds->uniform[r];
    bond_loop<Law, UniformConsts, false>(W, law, UniformConsts{&u[kDL]}, dlx, dlz, cx, cz, o[0], o[1]);
    bond_loop<Law, UniformConsts, false>(W, law, UniformConsts{&u[kDR]}, drx, drz, cx, cz, o[2], o[3]);
    bond_loop<Law, UniformConsts, false>(W, law, UniformConsts{&u[kE]}, cx, cz, ex, ez, o[4], o[5]);
  } else {
    auto consts = [&](int kind) {
      const BondArrays& A = L.bonds->irregular[kind];
      return BondConsts{A.d0x.data() + off, A.d0z.data() + off, A.r0.data() + off,    A.delta0.data() + off,
                        A.f0x.data() + off, A.f0z.data() + off, A.alive.data() + off};
    };
    bond_loop<Law, BondConsts, true>(W, law, consts(kDL), dlx, dlz, cx, cz, o[0], o[1]);
    bond_loop<Law, BondConsts, true>(W, law, consts(kDR), drx, drz, cx, cz, o[2], o[3]);
    bond_loop<Law, BondConsts, true>(W, law, consts(kE), cx, cz, ex, ez, o[4], o[5]);
  }
  for (int k = 0; k < 3; ++k) {
    pad(W, out.x[k]);
    pad(W, out.z[k]);
  }
}

// One component of row r's accelerations, from its padded bond rows (dl, dr, e)
// and those of the row above (udl, udr; null at the surface). The six terms are
// added in the contact-list kernel's order: own DL, DR (grain is b); the in-row
// bonds j−1 → j (as b) and j → j+1 (as a), swapped at j = 0 where the wrap bond
// comes last; then the two bonds of the row above resting on the grain (as a),
// whose order follows that row's parity and swaps at its wrap column. The swaps
// are lane selects, so the whole row is one vector loop; subtracting x equals
// adding −x exactly.
GP_INLINE void gather(int W, const double* __restrict im, const double* __restrict dl, const double* __restrict dr,
                      const double* __restrict e, const double* __restrict udl, const double* __restrict udr, bool up_odd,
                      const double* __restrict res, double* __restrict a) {
  // Padded: v[j−1] = g[j], v[j] = g[j+1], v[j+1] = g[j+2].
  if (!udl) {
    for (int j = 0; j < W; ++j) {
      const double t3 = e[j] * im[j], t4 = -(e[j + 1] * im[j]);  // E[j−1] (as b), E[j] (as a)
      double s = 0.0;
      s += dl[j + 1] * im[j];
      s += dr[j + 1] * im[j];
      s += j == 0 ? t4 : t3;
      s += j == 0 ? t3 : t4;
      a[j] = s;
    }
  } else if (up_odd) {
    // Odd row above: its grain j rests on (j, j+1), so grain j here carries DR[j−1] and DL[j].
    for (int j = 0; j < W; ++j) {
      const double t3 = e[j] * im[j], t4 = -(e[j + 1] * im[j]);
      const double t5 = udr[j] * im[j], t6 = udl[j + 1] * im[j];
      double s = 0.0;
      s += dl[j + 1] * im[j];
      s += dr[j + 1] * im[j];
      s += j == 0 ? t4 : t3;
      s += j == 0 ? t3 : t4;
      s -= j == 0 ? t6 : t5;
      s -= j == 0 ? t5 : t6;
      a[j] = s;
    }
  } else {
    // Even row above: its grain j rests on (j−1, j), so grain j here carries DR[j] and DL[j+1].
    for (int j = 0; j < W; ++j) {
      const double t3 = e[j] * im[j], t4 = -(e[j + 1] * im[j]);
      const double t5 = udr[j + 1] * im[j], t6 = udl[j + 2] * im[j];
      double s = 0.0;
      s += dl[j + 1] * im[j];
      s += dr[j + 1] * im[j];
      s += j == 0 ? t4 : t3;
      s += j == 0 ? t3 : t4;
      s -= j == W - 1 ? t6 : t5;
      s -= j == W - 1 ? t5 : t6;
      a[j] = s;
    }
  }
  if (res)
    for (int j = 0; j < W; ++j) a[j] += res[j] * im[j];
}

GP_INLINE void drift_range(const LatticeView& L, double h, double dt, std::size_t b, std::size_t e) {
  double* __restrict uz = L.uz;
  double* __restrict vz = L.vz;
  const double* __restrict az = L.az;
  double* __restrict ux = L.ux;
  double* __restrict vx = L.vx;
  const double* __restrict ax = L.ax;
  for (std::size_t i = b; i < e; ++i) {
    vz[i] += h * az[i];
    uz[i] += dt * vz[i];
  }
  for (std::size_t i = b; i < e; ++i) {
    vx[i] += h * ax[i];
    ux[i] += dt * vx[i];
  }
}

GP_INLINE void kick_row(const LatticeView& L, int W, double h, int r) {
  const std::size_t b = std::size_t(r) * W, e = b + W;
  double* __restrict vz = L.vz;
  double* __restrict vx = L.vx;
  const double* __restrict az = L.az;
  const double* __restrict ax = L.ax;
  for (std::size_t i = b; i < e; ++i) vz[i] += h * az[i];
  for (std::size_t i = b; i < e; ++i) vx[i] += h * ax[i];
}

// The row pipeline, a block of kBlockRows rows at a time: drift and copy the
// block's rows, compute all their bonds, then sum and kick them. Within a phase
// the rows are independent, so the long sqrt/div chains of one row overlap with
// the next row's (one W = 8 row alone is a single vector per bond kind).
// Rows ≥ kick_from are kicked and rows ≥ drift_from drifted (kNever: none).
// WC > 0 fixes the width at compile time (the paper's W = 8), so every row loop
// is a fixed number of whole vectors; WC = 0 reads it from L.
template <int WC, class Law>
GP_INLINE void rows_pipeline(const LatticeView& L, const Law& law, LatticeScratch& s, int r_begin, int r_end, int kick_from,
                             int drift_from, double h, double dt, const RowGhosts& ghosts) {
  const int W = WC > 0 ? WC : L.width, H = L.rows, P = W + 2;
  double* const base = s.buf.data();
  auto disp = [&](int r) GP_INLINE_LAMBDA {
    double* p = base + std::size_t(r % kSlots) * kArraysPerSlot * P;
    return RowDisp{p, p + P};
  };
  auto forces = [&](int r) GP_INLINE_LAMBDA {
    double* p = base + (std::size_t(r % kSlots) * kArraysPerSlot + 2) * P;
    return RowForces{{p, p + 2 * P, p + 4 * P}, {p + P, p + 3 * P, p + 5 * P}};
  };
  auto drift_row = [&](int r) GP_INLINE_LAMBDA {
    if (r >= drift_from) drift_range(L, h, dt, std::size_t(r) * W, std::size_t(r + 1) * W);
  };
  if (ghosts.below) load_ghost(W, ghosts.below, disp(r_begin - 1));
  else load_row(L, W, r_begin - 1, disp(r_begin - 1));
  drift_row(r_begin);
  load_row(L, W, r_begin, disp(r_begin));
  row_bonds(L, W, law, r_begin, disp(r_begin - 1), disp(r_begin), forces(r_begin));
  for (int b = r_begin; b < r_end; b += kBlockRows) {
    const int e = std::min(b + kBlockRows, r_end);  // sum rows [b, e)
    const int top = std::min(e, H - 1);             // they need the bonds of rows up to e
    for (int r = b + 1; r <= top; ++r) {
      if (r == r_end && ghosts.above) {
        load_ghost(W, ghosts.above, disp(r));
        continue;
      }
      drift_row(r);
      load_row(L, W, r, disp(r));
    }
    for (int r = b + 1; r <= top; ++r) row_bonds(L, W, law, r, disp(r - 1), disp(r), forces(r));
    for (int r = b; r < e; ++r) {
      const std::size_t g = std::size_t(r) * W;
      const bool has_up = r + 1 < H, up_odd = (r + 1) % 2 == 1;
      const RowForces cur = forces(r), up = forces(r + 1);
      const double* rx = L.residual_x ? L.residual_x + g : nullptr;
      const double* rz = L.residual_z ? L.residual_z + g : nullptr;
      gather(W, L.inv_mass + g, cur.x[kDL], cur.x[kDR], cur.x[kE], has_up ? up.x[kDL] : nullptr,
             has_up ? up.x[kDR] : nullptr, up_odd, rx, L.ax + g);
      gather(W, L.inv_mass + g, cur.z[kDL], cur.z[kDR], cur.z[kE], has_up ? up.z[kDL] : nullptr,
             has_up ? up.z[kDR] : nullptr, up_odd, rz, L.az + g);
      if (r >= kick_from) kick_row(L, W, h, r);
    }
  }
}

// The W = 8 pipeline: a row is one RowVec per component, so the periodic
// neighbours are lane rotations and the bonds and sums stay in registers (no
// ghost-padded copies, whose scalar ghost stores stall the vector loads that
// span them). Same operations, same order, as rows_pipeline: the same bits.
struct Row8 {
  RowVec x, z;
};
struct Bonds8 {
  RowVec x[3], z[3];  // DL, DR, E
};

template <class Law>
GP_INLINE Bonds8 row_bonds8(const LatticeView& L, const Law& law, int r, const Row8& lo, const Row8& me) {
  const bool odd = r % 2 == 1;
  // Odd rows rest on grains (j, j+1) of the row below, even rows on (j−1, j).
  const Row8 dl = odd ? lo : Row8{prev8(lo.x), prev8(lo.z)};
  const Row8 dr = odd ? Row8{next8(lo.x), next8(lo.z)} : lo;
  const RowVec ex = next8(me.x) - me.x, ez = next8(me.z) - me.z;
  Bonds8 B;
  const std::int64_t off = L.bonds->row_offset[r];
  if (off < 0) {
    const auto& u = L.bonds->uniform[r];
    auto one = [&](int k, RowVec dx, RowVec dz) GP_INLINE_LAMBDA {
      const BondConst& c = u[k];
      bond_force(law, c.d0x, c.d0z, c.r0, c.delta0, c.f0x, c.f0z, dx, dz, B.x[k], B.z[k]);
    };
    one(kDL, me.x - dl.x, me.z - dl.z);
    one(kDR, me.x - dr.x, me.z - dr.z);
    one(kE, ex, ez);
  } else {
    auto one = [&](int k, RowVec dx, RowVec dz) GP_INLINE_LAMBDA {
      const BondArrays& A = L.bonds->irregular[k];
      RowVec fx, fz;
      bond_force(law, load_row8(A.d0x.data() + off), load_row8(A.d0z.data() + off), load_row8(A.r0.data() + off),
                 load_row8(A.delta0.data() + off), load_row8(A.f0x.data() + off), load_row8(A.f0z.data() + off), dx, dz,
                 fx, fz);
      const RowMask alive = load_row8(A.alive.data() + off) != 0.0;
      const RowVec zero = {};
      B.x[k] = select8(alive, fx, zero);
      B.z[k] = select8(alive, fz, zero);
    };
    one(kDL, me.x - dl.x, me.z - dl.z);
    one(kDR, me.x - dr.x, me.z - dr.z);
    one(kE, ex, ez);
  }
  return B;
}

// gather() for one component of a W = 8 row: the same six terms in the same order.
GP_INLINE RowVec gather8(RowVec im, RowVec dl, RowVec dr, RowVec e, const RowVec* udl, const RowVec* udr, bool up_odd) {
  const RowVec t3 = prev8(e) * im, t4 = -(e * im);  // E[j−1] (as b), E[j] (as a)
  RowVec s = RowVec{} + dl * im;
  s += dr * im;
  s += select8(kLane0, t4, t3);
  s += select8(kLane0, t3, t4);
  if (udl) {
    if (up_odd) {
      const RowVec t5 = prev8(*udr) * im, t6 = *udl * im;
      s -= select8(kLane0, t6, t5);
      s -= select8(kLane0, t5, t6);
    } else {
      const RowVec t5 = *udr * im, t6 = next8(*udl) * im;
      s -= select8(kLane7, t6, t5);
      s -= select8(kLane7, t5, t6);
    }
  }
  return s;
}

// The W = 8 pipeline, a block of rows at a time in three passes: drift and load
// the block's rows; compute all their bonds; sum and kick. The bond pass is a
// loop of independent rows, nothing but their long sqrt/div chains, which the
// core overlaps from one row to the next; fused with the sums (which wait for
// the bonds of the row above) the chains would stall the pipeline instead.
// The passes hand rows over in aligned RowVec arrays on the stack, in L1.
template <class Law>
GP_INLINE void rows_pipeline8(const LatticeView& L, const Law& law, int r_begin, int r_end, int kick_from, int drift_from,
                              double h, double dt, const RowGhosts& ghosts) {
  constexpr int W = 8, B = kBlockRows;
  const int H = L.rows;
  double* __restrict ux = L.ux;
  double* __restrict uz = L.uz;
  double* __restrict vx = L.vx;
  double* __restrict vz = L.vz;
  double* __restrict ax = L.ax;
  double* __restrict az = L.az;
  const double* __restrict inv_mass = L.inv_mass;
  auto row = [&](int r) GP_INLINE_LAMBDA {
    const std::size_t g = std::size_t(r) * W;
    if (r == r_begin - 1 && ghosts.below) return Row8{load_row8(ghosts.below), load_row8(ghosts.below + W)};
    if (r == r_end && ghosts.above) return Row8{load_row8(ghosts.above), load_row8(ghosts.above + W)};
    if (r < drift_from) return Row8{load_row8(ux + g), load_row8(uz + g)};
    const RowVec wx = load_row8(vx + g) + h * load_row8(ax + g);
    const RowVec wz = load_row8(vz + g) + h * load_row8(az + g);
    const RowVec px = load_row8(ux + g) + dt * wx;
    const RowVec pz = load_row8(uz + g) + dt * wz;
    store_row8(vx + g, wx);
    store_row8(vz + g, wz);
    store_row8(ux + g, px);
    store_row8(uz + g, pz);
    return Row8{px, pz};
  };
  // Slot k holds row b − 1 + k (displacements) and row b + k (bonds) of the block starting at b.
  Row8 u[B + 2];
  Bonds8 bonds[B + 1];
  u[0] = row(r_begin - 1);
  u[1] = row(r_begin);
  bonds[0] = row_bonds8(L, law, r_begin, u[0], u[1]);
  for (int b = r_begin; b < r_end; b += B) {
    const int e = std::min(b + B, r_end);  // sum rows [b, e)
    const int top = std::min(e, H - 1);    // they need the bonds of rows up to e
    for (int r = b + 1; r <= top; ++r) u[r - b + 1] = row(r);
    for (int r = b + 1; r <= top; ++r) bonds[r - b] = row_bonds8(L, law, r, u[r - b], u[r - b + 1]);
    for (int r = b; r < e; ++r) {
      const std::size_t g = std::size_t(r) * W;
      const RowVec im = load_row8(inv_mass + g);
      const Bonds8& cur = bonds[r - b];
      const Bonds8* up = r + 1 < H ? &bonds[r - b + 1] : nullptr;
      const bool up_odd = (r + 1) % 2 == 1;
      RowVec fx = gather8(im, cur.x[kDL], cur.x[kDR], cur.x[kE], up ? &up->x[kDL] : nullptr, up ? &up->x[kDR] : nullptr, up_odd);
      RowVec fz = gather8(im, cur.z[kDL], cur.z[kDR], cur.z[kE], up ? &up->z[kDL] : nullptr, up ? &up->z[kDR] : nullptr, up_odd);
      if (L.residual_x) fx += load_row8(L.residual_x + g) * im;
      if (L.residual_z) fz += load_row8(L.residual_z + g) * im;
      store_row8(ax + g, fx);
      store_row8(az + g, fz);
      if (r >= kick_from) {
        store_row8(vx + g, load_row8(vx + g) + h * fx);
        store_row8(vz + g, load_row8(vz + g) + h * fz);
      }
    }
    // The block's last rows start the next block.
    if (e < r_end) {
      u[0] = u[e - b];
      u[1] = u[e - b + 1];
      bonds[0] = bonds[e - b];
    }
  }
}

constexpr int kNever = std::numeric_limits<int>::max();

}  // namespace

GP_SIMD_CLONES
void lattice_drift(const LatticeView& L, double h, double dt, std::size_t begin, std::size_t end) {
  drift_range(L, h, dt, begin, end);
}

GP_SIMD_CLONES
void lattice_accelerations(const LatticeView& L, const ContactLaw& p, LatticeScratch& s, int r_begin, int r_end, bool kick,
                           int kick_from, double h) {
  if (r_begin >= r_end) return;
  dispatch_kernel_law(p, [&](const auto& law) GP_INLINE_LAMBDA {
    using Law = std::decay_t<decltype(law)>;
    if (L.width == 8) rows_pipeline8(L, law, r_begin, r_end, kick ? kick_from : kNever, kNever, h, 0.0, RowGhosts{});
    else rows_pipeline<0, Law>(L, law, s, r_begin, r_end, kick ? kick_from : kNever, kNever, h, 0.0, RowGhosts{});
  });
}

GP_SIMD_CLONES
void lattice_verlet_fused(const LatticeView& L, const ContactLaw& p, LatticeScratch& s, int r_begin, int lo, double h,
                          double dt) {
  lattice_verlet_fused_part(L, p, s, r_begin, L.rows, lo, h, dt, RowGhosts{});
}

GP_SIMD_CLONES
void lattice_verlet_fused_part(const LatticeView& L, const ContactLaw& p, LatticeScratch& s, int r_begin, int r_end, int lo,
                               double h, double dt, const RowGhosts& ghosts) {
  if (r_begin >= r_end) return;
  dispatch_kernel_law(p, [&](const auto& law) GP_INLINE_LAMBDA {
    using Law = std::decay_t<decltype(law)>;
    if (L.width == 8) rows_pipeline8(L, law, r_begin, r_end, lo, lo, h, dt, ghosts);
    else rows_pipeline<0, Law>(L, law, s, r_begin, r_end, lo, lo, h, dt, ghosts);
  });
}

void lattice_ghost_row(const LatticeView& L, int r, int lo, double h, double dt, double* out) {
  const int W = L.width;
  const std::size_t g = std::size_t(r) * W;
  for (int j = 0; j < W; ++j) {
    double x = L.ux[g + j], z = L.uz[g + j];
    if (r >= lo) {
      // drift_range's arithmetic: v += h a, then u += dt v.
      const double wx = L.vx[g + j] + h * L.ax[g + j], wz = L.vz[g + j] + h * L.az[g + j];
      x = x + dt * wx;
      z = z + dt * wz;
    }
    out[j] = x;
    out[W + j] = z;
  }
}

}  // namespace gp::kernel
