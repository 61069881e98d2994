#include "stepper/layer_bonds.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <numeric>

#include <fmt/format.h>

namespace gp::kernel {

void LayerBondArrays::resize(std::size_t n) {
  const LayerBondConst dead;  // benign geometry for missing contacts (masked out anyway)
  d0x.assign(n, dead.d0x);
  d0y.assign(n, dead.d0y);
  d0z.assign(n, dead.d0z);
  r0.assign(n, dead.r0);
  delta0.assign(n, dead.delta0);
  f0x.assign(n, dead.f0x);
  f0y.assign(n, dead.f0y);
  f0z.assign(n, dead.f0z);
  alive.assign(n, 0.0);
}

namespace {

constexpr double kPi = 3.14159265358979323846;

// The kind of contact c and its owner (b for a bond to the layer below, a in a layer);
// false if the contact is neither. Directions are those of the ground-state bond vector,
// whose sectors are 30° or more away from every close-packed bond's.
bool classify(const ColumnModel& m, std::size_t c, std::int64_t& owner, int& kind) {
  const int PL = m.layer_size();
  const int la = m.ca[c] / PL, lb = m.cb[c] / PL;
  const double dx = m.d0x[c], dy = m.d0y[c];
  if (std::hypot(dx, dy) < 0.1 * m.r_c) return false;
  double deg = std::atan2(dy, dx) * 180.0 / kPi;
  if (lb == la + 1) {
    if (deg < 0) deg += 360.0;
    owner = m.cb[c];
    kind = kDown0 + std::min(2, int(deg / 120.0));
    return true;
  }
  if (lb != la) return false;
  owner = m.ca[c];
  if (std::fabs(deg) < 30.0) kind = kEast;
  else if (deg > 30.0 && deg < 90.0) kind = kNorth;
  else if (deg > 90.0 && deg < 150.0) kind = kNorthWest;
  else return false;
  return true;
}

// (partner row, lane shift) per [kind][row] of one layer, as ints: the dedup key of a pattern.
using PatternKey = std::vector<int>;

LayerPattern make_pattern(const PatternKey& key, int W, int B, std::string& why) {
  LayerPattern P;
  P.partner_row.assign(B, {});
  P.owner_row.assign(B, {});
  P.partner_lane.assign(B, {});
  P.owner_lane.assign(B, {});
  for (int k = 0; k < kLayerKinds; ++k) {
    std::vector<int> owner_of(B, -1);
    for (int r = 0; r < B; ++r) {
      const int pr = key[2 * (k * B + r)], shift = key[2 * (k * B + r) + 1];
      P.partner_row[r][k] = pr;
      for (int j = 0; j < W; ++j) P.partner_lane[r][k][j] = (j + shift) % W;
      if (owner_of[pr] >= 0) {
        why = fmt::format("two rows' bonds of kind {} end in row {}", k, pr);
        return P;
      }
      owner_of[pr] = r;
    }
    for (int tr = 0; tr < B; ++tr) {
      const int r = owner_of[tr], shift = key[2 * (k * B + r) + 1];
      P.owner_row[tr][k] = r;
      for (int j = 0; j < W; ++j) P.owner_lane[tr][k][j] = (j - shift + W) % W;
    }
  }
  return P;
}

bool same_bits(const LayerBondConst& x, const LayerBondConst& y) { return std::memcmp(&x, &y, sizeof x) == 0; }

}  // namespace

LayerBonds build_layer_bonds(const ColumnModel& m) {
  LayerBonds T;
  T.width = m.width;
  T.breadth = m.breadth;
  T.layers = m.rows;
  const int W = m.width, B = m.breadth, H = m.rows, PL = m.layer_size();
  auto refuse = [&](std::string why) {
    T.usable = false;
    T.why_not = std::move(why);
    return T;
  };
  if (m.dimension != 3) return refuse("not a 3D column");
  if (W != kLayerWidth)
    return refuse(fmt::format("the layer kernel holds a row of {} grains in one vector; column.width = {}", kLayerWidth, W));
  if (H < 2) return refuse("no free layer");
  for (int j = 0; j < PL; ++j)
    if (m.inv_mass[j] != 0.0) return refuse("bottom layer is not fixed");

  // 1. Every contact into its slot (owner, kind), remembering its index in the list.
  const std::size_t N = m.grain_count();
  std::array<std::vector<std::int64_t>, kLayerKinds> slot;
  for (auto& s : slot) s.assign(N, -1);
  for (std::size_t c = 0; c < m.contact_count(); ++c) {
    std::int64_t owner;
    int kind;
    if (!classify(m, c, owner, kind))
      return refuse(fmt::format("contact {} ({}–{}) is not a close-packed bond", c, m.ca[c], m.cb[c]));
    if (owner < PL) {
      // In-layer bonds of the fixed bottom layer act on fixed grains only.
      if (kind >= kEast) continue;
      return refuse("bond below the bottom layer");
    }
    if (slot[kind][owner] >= 0) return refuse(fmt::format("two contacts in one layer slot (contact {})", c));
    slot[kind][owner] = std::int64_t(c);
  }
  auto partner = [&](int kind, std::int64_t c) { return kind < kEast ? m.ca[c] : m.cb[c]; };

  // 2. Each layer's pattern: per kind and row, one partner row and one lane shift.
  std::map<PatternKey, int> pattern_index;
  std::vector<PatternKey> keys;
  T.pattern_of.assign(H, 0);
  for (int L = 1; L < H; ++L) {
    PatternKey key(2 * kLayerKinds * B, -1);
    for (int k = 0; k < kLayerKinds; ++k)
      for (int r = 0; r < B; ++r)
        for (int j = 0; j < W; ++j) {
          const std::int64_t c = slot[k][std::size_t(L) * PL + r * W + j];
          if (c < 0) continue;
          const int p = partner(k, c) % PL, pr = p / W, shift = (p % W - j + W) % W;
          int* e = &key[2 * (k * B + r)];
          if (e[0] < 0) e[0] = pr, e[1] = shift;
          else if (e[0] != pr || e[1] != shift)
            return refuse(fmt::format("layer {} row {}: the bonds of kind {} do not follow one lane pattern", L, r, k));
        }
    for (int k = 0; k < kLayerKinds; ++k)
      for (int r = 0; r < B; ++r)
        if (key[2 * (k * B + r)] < 0)
          return refuse(fmt::format("layer {} row {} has no bond of kind {} to learn its pattern from", L, r, k));
    auto [it, fresh] = pattern_index.try_emplace(key, int(keys.size()));
    if (fresh) {
      std::string why;
      T.patterns.push_back(make_pattern(key, W, B, why));
      if (!why.empty()) return refuse(fmt::format("layer {}: {}", L, why));
      keys.push_back(key);
    }
    T.pattern_of[L] = it->second;
  }

  // 3. Within an owner, the contact list orders its bonds by kind in a fixed way
  // (fcc's and hcp's down bonds differ); learn it per layer from a complete owner.
  std::vector<std::array<int, kLayerKinds>> rank(H);
  for (int L = 1; L < H; ++L)
    for (int group = 0; group < 2; ++group) {
      const int k0 = group * 3;
      bool found = false;
      for (int i = 0; i < PL && !found; ++i) {
        const std::size_t g = std::size_t(L) * PL + i;
        if (slot[k0][g] < 0 || slot[k0 + 1][g] < 0 || slot[k0 + 2][g] < 0) continue;
        std::array<int, 3> by = {k0, k0 + 1, k0 + 2};
        std::sort(by.begin(), by.end(), [&](int x, int y) { return slot[x][g] < slot[y][g]; });
        for (int q = 0; q < 3; ++q) rank[L][by[q]] = q;
        found = true;
      }
      if (!found) return refuse(fmt::format("layer {} has no grain with all its {} bonds", L, group ? "in-layer" : "down"));
    }

  // 4. Each grain's twelve terms sorted as the contact list orders them: by the layer
  // of a, a layer's in-layer bonds before its bonds to the layer above, then by owner,
  // then by the owner's kind rank. Checked against the contacts' actual indices.
  auto order_key = [&](std::int64_t owner, int kind) {
    const std::int64_t lo = owner / PL, a_layer = kind < kEast ? lo - 1 : lo, block = kind < kEast ? 1 : 0;
    return ((a_layer * 2 + block) * PL + owner % PL) * 3 + rank[lo][kind];
  };
  std::map<std::vector<std::int8_t>, int> order_index;
  T.order_of.assign(H, 0);
  for (int L = 1; L < H; ++L) {
    const LayerPattern& P = T.patterns[T.pattern_of[L]];
    const LayerPattern* Pu = L + 1 < H ? &T.patterns[T.pattern_of[L + 1]] : nullptr;
    std::vector<std::int8_t> order(std::size_t(PL) * kLayerTerms);
    for (int r = 0; r < B; ++r)
      for (int j = 0; j < W; ++j) {
        const std::int64_t g = std::int64_t(L) * PL + r * W + j;
        std::array<std::int64_t, kLayerTerms> owner{};
        std::array<int, kLayerTerms> kind{};
        for (int k = 0; k < 3; ++k) {
          owner[kOwnDown + k] = g, kind[kOwnDown + k] = kDown0 + k;
          owner[kOwnInLayer + k] = g, kind[kOwnInLayer + k] = kEast + k;
          const int kin = kEast + k;
          owner[kInLayerOnMe + k] = std::int64_t(L) * PL + P.owner_row[r][kin] * W + P.owner_lane[r][kin][j];
          kind[kInLayerOnMe + k] = kin;
          // At the top nothing rests on the grain: the kernel adds zeros there, placed last.
          owner[kUpOnMe + k] = Pu ? std::int64_t(L + 1) * PL + Pu->owner_row[r][k] * W + Pu->owner_lane[r][k][j] : -1;
          kind[kUpOnMe + k] = kDown0 + k;
        }
        std::array<std::int64_t, kLayerTerms> key;
        for (int t = 0; t < kLayerTerms; ++t)
          key[t] = owner[t] < 0 ? std::numeric_limits<std::int64_t>::max() - kLayerTerms + t : order_key(owner[t], kind[t]);
        std::array<int, kLayerTerms> by;
        std::iota(by.begin(), by.end(), 0);
        std::sort(by.begin(), by.end(), [&](int x, int y) { return key[x] < key[y]; });
        std::int64_t last = -1;
        for (int p = 0; p < kLayerTerms; ++p) {
          const int t = by[p];
          order[std::size_t(r * W + j) * kLayerTerms + p] = std::int8_t(t);
          if (owner[t] < 0) continue;
          const std::int64_t c = slot[kind[t]][owner[t]];
          if (c < 0) continue;
          if (c <= last) return refuse(fmt::format("grain {}: its contacts are not in the layer order", g));
          last = c;
        }
      }
    auto [it, fresh] = order_index.try_emplace(order, int(T.orders.size()));
    if (fresh) {
      LayerOrder lo(B);
      for (int r = 0; r < B; ++r)
        for (int p = 0; p < kLayerTerms; ++p) {
          TermChoice& tc = lo[r][p];
          tc.normal = order[std::size_t(r * W) * kLayerTerms + p];
          tc.other = -1;
          for (int j = 0; j < W; ++j) {
            const int t = order[std::size_t(r * W + j) * kLayerTerms + p];
            if (t == tc.normal) continue;
            if (tc.other >= 0 && t != tc.other)
              return refuse(fmt::format("layer {} row {}: position {} of the sum takes three different terms", L, r, p));
            tc.other = t;
            tc.use_other[j] = -1;
          }
          if (tc.other < 0) tc.other = tc.normal;
        }
      T.orders.push_back(std::move(lo));
    }
    T.order_of[L] = it->second;
  }

  // 5. Constants: once per layer where every bond of a kind exists with the same bits.
  auto constants = [&](int k, std::int64_t c) {
    return LayerBondConst{m.d0x[c], m.d0y[c], m.d0z[c], m.r0[c], m.delta0[c], m.f0x[c], m.f0y[c], m.f0z[c]};
  };
  T.layer_offset.assign(H, -1);
  T.uniform.assign(H, {});
  std::int64_t irregular_size = 0;
  for (int L = 1; L < H; ++L) {
    const std::size_t g0 = std::size_t(L) * PL;
    bool uniform = true;
    for (int k = 0; k < kLayerKinds && uniform; ++k)
      for (int i = 0; i < PL && uniform; ++i)
        uniform = slot[k][g0 + i] >= 0 && same_bits(constants(k, slot[k][g0 + i]), constants(k, slot[k][g0]));
    if (uniform) {
      for (int k = 0; k < kLayerKinds; ++k) T.uniform[L][k] = constants(k, slot[k][g0]);
      ++T.uniform_layers;
    } else {
      T.layer_offset[L] = irregular_size;
      irregular_size += PL;
      ++T.irregular_layers;
    }
  }
  for (auto& A : T.irregular) A.resize(std::size_t(irregular_size));
  for (int L = 1; L < H; ++L) {
    if (T.layer_offset[L] < 0) continue;
    for (int k = 0; k < kLayerKinds; ++k)
      for (int i = 0; i < PL; ++i) {
        const std::int64_t c = slot[k][std::size_t(L) * PL + i];
        if (c < 0) continue;
        const LayerBondConst b = constants(k, c);
        LayerBondArrays& A = T.irregular[k];
        const std::size_t o = std::size_t(T.layer_offset[L]) + i;
        A.d0x[o] = b.d0x, A.d0y[o] = b.d0y, A.d0z[o] = b.d0z, A.r0[o] = b.r0, A.delta0[o] = b.delta0;
        A.f0x[o] = b.f0x, A.f0y[o] = b.f0y, A.f0z[o] = b.f0z, A.alive[o] = 1.0;
      }
  }
  T.usable = true;
  return T;
}

}  // namespace gp::kernel
