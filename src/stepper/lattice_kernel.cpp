#include "stepper/lattice_kernel.hpp"

#include <algorithm>
#include <utility>

#include "stepper/kernel_law.hpp"

namespace gp::kernel {

LatticeScratch::LatticeScratch(int w) : buf(std::size_t(16) * std::size_t(std::max(w, 0)), 0.0), width(w) {}

namespace {

// Bond forces of one row: 6 arrays of W (x and z for DL, DR, E).
struct RowForces {
  double *x[3], *z[3];
};

// Constants of a uniform row: the same for every bond of a kind (loop invariant).
struct UniformConsts {
  const BondConst* c;
  GP_INLINE double d0x(int) const { return c->d0x; }
  GP_INLINE double d0z(int) const { return c->d0z; }
  GP_INLINE double r0(int) const { return c->r0; }
  GP_INLINE double delta0(int) const { return c->delta0; }
  GP_INLINE double f0x(int) const { return c->f0x; }
  GP_INLINE double f0z(int) const { return c->f0z; }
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
};

// F(δ) n̂ − f0 n̂0 for W bonds from grains a to grains b, with the overlap taken
// without cancellation against the ground-state geometry (as contact_overlap()).
template <class Law, class K, bool Masked>
GP_INLINE void bond_loop(int W, const Law& law, const K& k, const double* __restrict axp, const double* __restrict azp,
                         const double* __restrict bxp, const double* __restrict bzp, const double* __restrict alive,
                         double* __restrict fxo, double* __restrict fzo) {
  for (int j = 0; j < W; ++j) {
    const double dx = bxp[j] - axp[j], dz = bzp[j] - azp[j];
    const double bx = k.d0x(j) + dx, bz = k.d0z(j) + dz;
    const double sq = 2.0 * (k.d0x(j) * dx + k.d0z(j) * dz) + dx * dx + dz * dz;
    const double r0 = k.r0(j);
    const double r = std::sqrt(r0 * r0 + sq);
    const double d = k.delta0(j) - sq / (r + r0);
    const double f = force_of_overlap(law, d);
    double fx = f * bx / r - k.f0x(j);
    double fz = f * bz / r - k.f0z(j);
    if constexpr (Masked) {
      fx = alive[j] != 0.0 ? fx : 0.0;
      fz = alive[j] != 0.0 ? fz : 0.0;
    }
    fxo[j] = fx;
    fzo[j] = fz;
  }
}

// s[j] = x[(j + 1) mod W]
GP_INLINE void rotate_left(int W, const double* __restrict x, double* __restrict s) {
  for (int j = 0; j + 1 < W; ++j) s[j] = x[j + 1];
  s[W - 1] = x[0];
}
// s[j] = x[(j − 1) mod W]
GP_INLINE void rotate_right(int W, const double* __restrict x, double* __restrict s) {
  s[0] = x[W - 1];
  for (int j = 1; j < W; ++j) s[j] = x[j - 1];
}

template <class Law>
GP_INLINE void row_bonds(const LatticeView& L, const Law& law, double* rot, int r, const RowForces& out) {
  const int W = L.width;
  const std::size_t lo = std::size_t(r - 1) * W, me = std::size_t(r) * W;
  const double *lx = L.ux + lo, *lz = L.uz + lo, *cx = L.ux + me, *cz = L.uz + me;
  double *sx = rot, *sz = rot + W, *ex = rot + 2 * W, *ez = rot + 3 * W;
  const bool odd = r % 2 == 1;
  // Odd rows rest on (j, j+1) of the row below, even rows on (j−1, j).
  if (odd) {
    rotate_left(W, lx, sx);
    rotate_left(W, lz, sz);
  } else {
    rotate_right(W, lx, sx);
    rotate_right(W, lz, sz);
  }
  rotate_left(W, cx, ex);
  rotate_left(W, cz, ez);
  const double *dlx = odd ? lx : sx, *dlz = odd ? lz : sz;
  const double *drx = odd ? sx : lx, *drz = odd ? sz : lz;
  const std::int64_t off = L.bonds->row_offset[r];
  if (off < 0) {
    const auto& u = L.bonds->uniform[r];
    bond_loop<Law, UniformConsts, false>(W, law, UniformConsts{&u[kDL]}, dlx, dlz, cx, cz, nullptr, out.x[kDL], out.z[kDL]);
    bond_loop<Law, UniformConsts, false>(W, law, UniformConsts{&u[kDR]}, drx, drz, cx, cz, nullptr, out.x[kDR], out.z[kDR]);
    bond_loop<Law, UniformConsts, false>(W, law, UniformConsts{&u[kE]}, cx, cz, ex, ez, nullptr, out.x[kE], out.z[kE]);
  } else {
    auto consts = [&](int kind) {
      const BondArrays& A = L.bonds->irregular[kind];
      return BondConsts{A.d0x.data() + off, A.d0z.data() + off, A.r0.data() + off,    A.delta0.data() + off,
                        A.f0x.data() + off, A.f0z.data() + off, A.alive.data() + off};
    };
    const BondConsts dl = consts(kDL), dr = consts(kDR), e = consts(kE);
    bond_loop<Law, BondConsts, true>(W, law, dl, dlx, dlz, cx, cz, dl.alive_, out.x[kDL], out.z[kDL]);
    bond_loop<Law, BondConsts, true>(W, law, dr, drx, drz, cx, cz, dr.alive_, out.x[kDR], out.z[kDR]);
    bond_loop<Law, BondConsts, true>(W, law, e, cx, cz, ex, ez, e.alive_, out.x[kE], out.z[kE]);
  }
}

// One component of row r's accelerations. The order of the six terms is the
// contact-list order: own DL, DR (grain is b); in-row bonds (j−1 → j as b, j → j+1
// as a; at j = 0 the wrap bond comes last); then the bonds of the row above
// resting on it (as a), whose order depends on that row's parity and wraps.
GP_INLINE void gather(int W, const double* __restrict im, const double* __restrict dl, const double* __restrict dr,
                      const double* __restrict e, const double* __restrict udl, const double* __restrict udr, bool up_odd,
                      const double* __restrict res, double* __restrict a) {
  {
    double s = 0.0;
    s += dl[0] * im[0];
    s += dr[0] * im[0];
    s -= e[0] * im[0];
    s += e[W - 1] * im[0];
    if (udl) {
      if (up_odd) {
        s -= udl[0] * im[0];
        s -= udr[W - 1] * im[0];
      } else {
        s -= udr[0] * im[0];
        s -= udl[1] * im[0];
      }
    }
    a[0] = s;
  }
  if (!udl) {
    for (int j = 1; j < W - 1; ++j) {
      double s = 0.0;
      s += dl[j] * im[j];
      s += dr[j] * im[j];
      s += e[j - 1] * im[j];
      s -= e[j] * im[j];
      a[j] = s;
    }
  } else if (up_odd) {
    for (int j = 1; j < W - 1; ++j) {
      double s = 0.0;
      s += dl[j] * im[j];
      s += dr[j] * im[j];
      s += e[j - 1] * im[j];
      s -= e[j] * im[j];
      s -= udr[j - 1] * im[j];
      s -= udl[j] * im[j];
      a[j] = s;
    }
  } else {
    for (int j = 1; j < W - 1; ++j) {
      double s = 0.0;
      s += dl[j] * im[j];
      s += dr[j] * im[j];
      s += e[j - 1] * im[j];
      s -= e[j] * im[j];
      s -= udr[j] * im[j];
      s -= udl[j + 1] * im[j];
      a[j] = s;
    }
  }
  {
    const int j = W - 1;
    double s = 0.0;
    s += dl[j] * im[j];
    s += dr[j] * im[j];
    s += e[j - 1] * im[j];
    s -= e[j] * im[j];
    if (udl) {
      if (up_odd) {
        s -= udr[j - 1] * im[j];
        s -= udl[j] * im[j];
      } else {
        s -= udl[0] * im[j];
        s -= udr[j] * im[j];
      }
    }
    a[j] = s;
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

GP_INLINE void kick_row(const LatticeView& L, double h, int r) {
  const std::size_t b = std::size_t(r) * L.width, e = b + L.width;
  double* __restrict vz = L.vz;
  double* __restrict vx = L.vx;
  const double* __restrict az = L.az;
  const double* __restrict ax = L.ax;
  for (std::size_t i = b; i < e; ++i) vz[i] += h * az[i];
  for (std::size_t i = b; i < e; ++i) vx[i] += h * ax[i];
}

// The row pipeline: bonds of row r+1 are computed before row r is summed.
template <class Law, bool Kick, bool Drift>
GP_INLINE void rows_pipeline(const LatticeView& L, const Law& law, LatticeScratch& s, int r_begin, int r_end, int kick_from,
                             int drift_from, double h, double dt) {
  const int W = L.width, H = L.rows;
  double* p = s.buf.data();
  RowForces cur, nxt;
  for (int k = 0; k < 3; ++k) {
    cur.x[k] = p + (2 * k) * W;
    cur.z[k] = p + (2 * k + 1) * W;
    nxt.x[k] = p + (6 + 2 * k) * W;
    nxt.z[k] = p + (6 + 2 * k + 1) * W;
  }
  double* rot = p + 12 * W;
  auto drift_row = [&](int r) GP_INLINE_LAMBDA {
    if (Drift && r >= drift_from) drift_range(L, h, dt, std::size_t(r) * W, std::size_t(r + 1) * W);
  };
  drift_row(r_begin);
  row_bonds(L, law, rot, r_begin, cur);
  for (int r = r_begin; r < r_end; ++r) {
    const bool up = r + 1 < H;
    if (up) {
      drift_row(r + 1);
      row_bonds(L, law, rot, r + 1, nxt);
    }
    const std::size_t g = std::size_t(r) * W;
    const bool up_odd = (r + 1) % 2 == 1;
    const double* rx = L.residual_x ? L.residual_x + g : nullptr;
    const double* rz = L.residual_z ? L.residual_z + g : nullptr;
    gather(W, L.inv_mass + g, cur.x[kDL], cur.x[kDR], cur.x[kE], up ? nxt.x[kDL] : nullptr, up ? nxt.x[kDR] : nullptr,
           up_odd, rx, L.ax + g);
    gather(W, L.inv_mass + g, cur.z[kDL], cur.z[kDR], cur.z[kE], up ? nxt.z[kDL] : nullptr, up ? nxt.z[kDR] : nullptr,
           up_odd, rz, L.az + g);
    if (Kick && r >= kick_from) kick_row(L, h, r);
    std::swap(cur, nxt);
  }
}

}  // namespace

GP_SIMD_CLONES
void lattice_drift(const LatticeView& L, double h, double dt, std::size_t begin, std::size_t end) {
  drift_range(L, h, dt, begin, end);
}

GP_SIMD_CLONES
void lattice_accelerations(const LatticeView& L, const ForceLawParams& p, LatticeScratch& s, int r_begin, int r_end, bool kick,
                           int kick_from, double h) {
  if (r_begin >= r_end) return;
  dispatch_kernel_law(p, [&](const auto& law) GP_INLINE_LAMBDA {
    using Law = std::decay_t<decltype(law)>;
    if (kick)
      rows_pipeline<Law, true, false>(L, law, s, r_begin, r_end, kick_from, 0, h, 0.0);
    else
      rows_pipeline<Law, false, false>(L, law, s, r_begin, r_end, kick_from, 0, h, 0.0);
  });
}

GP_SIMD_CLONES
void lattice_verlet_fused(const LatticeView& L, const ForceLawParams& p, LatticeScratch& s, int r_begin, int lo, double h,
                          double dt) {
  if (r_begin >= L.rows) return;
  dispatch_kernel_law(p, [&](const auto& law) GP_INLINE_LAMBDA {
    using Law = std::decay_t<decltype(law)>;
    rows_pipeline<Law, true, true>(L, law, s, r_begin, L.rows, lo, lo, h, dt);
  });
}

}  // namespace gp::kernel
