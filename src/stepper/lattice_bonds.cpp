#include "stepper/lattice_bonds.hpp"

#include <cstring>

#include <fmt/format.h>

namespace gp::kernel {

void BondArrays::resize(std::size_t n) {
  const BondConst dead;  // benign geometry for missing contacts (masked out anyway)
  d0x.assign(n, dead.d0x);
  d0z.assign(n, dead.d0z);
  r0.assign(n, dead.r0);
  delta0.assign(n, dead.delta0);
  f0x.assign(n, dead.f0x);
  f0z.assign(n, dead.f0z);
  alive.assign(n, 0.0);
}

namespace {

bool same_bits(const BondConst& x, const BondConst& y) { return std::memcmp(&x, &y, sizeof x) == 0; }

// The bond slot (grain index, kind) contact c fills, or false if it fits no slot.
bool classify(const ColumnModel& m, std::size_t c, std::int64_t& grain, int& kind) {
  const int W = m.width;
  const int a = m.ca[c], b = m.cb[c];
  const int ra = a / W, ja = a % W, rb = b / W, jb = b % W;
  if (ra == rb) {
    if (jb != (ja + 1) % W) return false;
    grain = a;
    kind = kE;
    return true;
  }
  if (rb != ra + 1) return false;
  const bool odd = rb % 2 == 1;
  const int left = odd ? jb : (jb - 1 + W) % W;
  const int right = odd ? (jb + 1) % W : jb;
  grain = b;
  if (ja == left) kind = kDL;
  else if (ja == right) kind = kDR;
  else return false;
  return true;
}

}  // namespace

LatticeBonds build_lattice_bonds(const ColumnModel& m) {
  LatticeBonds L;
  L.width = m.width;
  L.rows = m.rows;
  const int W = m.width, H = m.rows;
  auto refuse = [&](std::string why) {
    L.usable = false;
    L.why_not = std::move(why);
    return L;
  };
  if (m.dimension != 2) return refuse("not a 2D lattice");
  if (W < 3) return refuse("lattice narrower than 3 grains");
  for (int j = 0; j < W; ++j)
    if (m.inv_mass[j] != 0.0) return refuse("bottom row is not fixed");

  // Every slot's constants (dense during classification), and which slots are filled.
  const std::size_t N = m.grain_count();
  std::array<std::vector<BondConst>, 3> slot;
  std::array<std::vector<char>, 3> filled;
  for (int k = 0; k < 3; ++k) {
    slot[k].assign(N, BondConst{});
    filled[k].assign(N, 0);
  }
  for (std::size_t c = 0; c < m.contact_count(); ++c) {
    std::int64_t g;
    int kind;
    if (!classify(m, c, g, kind))
      return refuse(fmt::format("contact {} ({}–{}) is not a lattice bond", c, m.ca[c], m.cb[c]));
    if (g < W) {
      // In-row bonds of the fixed bottom row act on fixed grains only.
      if (kind == kE) continue;
      return refuse("bond below the bottom row");
    }
    if (filled[kind][g]) return refuse(fmt::format("two contacts in one lattice slot (contact {})", c));
    filled[kind][g] = 1;
    slot[kind][g] = BondConst{m.d0x[c], m.d0z[c], m.r0[c], m.delta0[c], m.f0x[c], m.f0z[c]};
  }

  L.row_offset.assign(H, -1);
  L.uniform.assign(H, {});
  std::int64_t irregular_size = 0;
  for (int r = 1; r < H; ++r) {
    bool uniform = true;
    const std::size_t g0 = std::size_t(r) * W;
    for (int k = 0; k < 3 && uniform; ++k)
      for (int j = 0; j < W && uniform; ++j)
        uniform = filled[k][g0 + j] && same_bits(slot[k][g0 + j], slot[k][g0]);
    if (uniform) {
      for (int k = 0; k < 3; ++k) L.uniform[r][k] = slot[k][g0];
      ++L.uniform_rows;
    } else {
      L.row_offset[r] = irregular_size;
      irregular_size += W;
      ++L.irregular_rows;
    }
  }
  for (int k = 0; k < 3; ++k) L.irregular[k].resize(std::size_t(irregular_size));
  for (int r = 1; r < H; ++r) {
    if (L.row_offset[r] < 0) continue;
    for (int k = 0; k < 3; ++k) {
      BondArrays& A = L.irregular[k];
      for (int j = 0; j < W; ++j) {
        const std::size_t g = std::size_t(r) * W + j, o = std::size_t(L.row_offset[r]) + j;
        if (!filled[k][g]) continue;
        const BondConst& b = slot[k][g];
        A.d0x[o] = b.d0x;
        A.d0z[o] = b.d0z;
        A.r0[o] = b.r0;
        A.delta0[o] = b.delta0;
        A.f0x[o] = b.f0x;
        A.f0z[o] = b.f0z;
        A.alive[o] = 1.0;
      }
    }
  }
  L.usable = true;
  return L;
}

}  // namespace gp::kernel
