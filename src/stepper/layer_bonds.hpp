// The 3D column's contacts rearranged by the close-packed layers, for the layer kernel.
//
// Every grain of a layer L ≥ 1 owns six bonds, stored at its own index:
//   Down0, Down1, Down2  to the three grains of layer L−1 it rests in (the grain is b),
//   East, North, NorthWest  to three of its six in-layer neighbours (the grain is a),
// so each contact has one owner. The down kinds are told apart by the sector of
// their horizontal direction (0–120°, 120–240°, 240–360°), the in-layer kinds by
// theirs (0°, 60°, 120°), so fcc's and hcp's shifted stackings use the same six.
//
// Within a row of W grains a kind's other grain lies in one row of the partner
// layer, shifted by the same number of lanes (periodic): a LayerPattern per layer
// records that row and lane rotation, learnt from the contacts themselves, and the
// inverse (which owner's bond a grain receives as the bond's other grain).
//
// A grain's twelve force terms (its own six bonds, the three in-layer bonds other
// grains own that end on it, and the three bonds of grains above resting on it) are
// summed in the contact-list kernel's order, which is the order of the contacts in
// the list. That order is the same for the lanes of a row except at the periodic
// wrap, so each of the twelve positions takes one of two candidate terms per lane
// (TermChoice); the table is derived from the contact indices and checked against
// every grain. A model whose contacts do not fit (another width, an empty bond row,
// an order the two-candidate table cannot express) is reported unusable with the
// reason, and the stepper keeps the contact-list kernel.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "model/column.hpp"
namespace gp::kernel {

inline constexpr int kLayerWidth = 8;  // grains along x that one RowVec holds
inline constexpr int kLayerKinds = 6;
inline constexpr int kLayerTerms = 12;
enum LayerBondKind : int { kDown0 = 0, kDown1 = 1, kDown2 = 2, kEast = 3, kNorth = 4, kNorthWest = 5 };

// A grain's force terms, by candidate: 0–2 its down bonds (+), 3–5 its in-layer
// bonds (−), 6–8 the in-layer bonds of kinds East, North, NorthWest that other
// grains own and that end on it (+), 9–11 the down bonds of kinds 0–2 of the grains
// above that rest on it (−).
inline constexpr int kOwnDown = 0, kOwnInLayer = 3, kInLayerOnMe = 6, kUpOnMe = 9;

// Ground-state constants of one bond, as the contact-list kernel uses them.
struct LayerBondConst {
  double d0x = 1.0, d0y = 0.0, d0z = 0.0;  // ground-state vector from a to b
  double r0 = 1.0;                         // its length, reference for the overlap
  double delta0 = 0.0;                     // ground-state overlap
  double f0x = 0.0, f0y = 0.0, f0z = 0.0;  // static force on b
};

// Per-bond constants of the irregular layers, SoA; index = offset of the layer + grain in the layer.
struct LayerBondArrays {
  std::vector<double> d0x, d0y, d0z, r0, delta0, f0x, f0y, f0z;
  std::vector<double> alive;  // 1: the contact exists; 0: no contact (force forced to +0)
  void resize(std::size_t n);
};

// Eight lane indices or selectors, stored as plain integers: a RowMask member would
// take its alignment from whichever SIMD clone compiled the code that allocates it
// (GCC caps a vector type's alignment at the target's widest register), and the
// AVX-512 clone would load it as 64-byte aligned. The kernel copies it into a RowMask.
using LaneInts = std::array<long long, kLayerWidth>;

// Per row of a layer and bond kind: the partner row and, per lane, the partner lane
// (a shuffle index); and the inverse: the row and lanes of the owners whose bond of
// that kind ends on the row's grains.
struct LayerPattern {
  std::vector<std::array<int, kLayerKinds>> partner_row, owner_row;  // [row][kind]
  std::vector<std::array<LaneInts, kLayerKinds>> partner_lane, owner_lane;
};

// Position p of a row's sum: candidate `other` in the lanes of use_other, `normal` elsewhere.
struct TermChoice {
  LaneInts use_other = {};
  int normal = 0, other = 0;
};
using LayerOrder = std::vector<std::array<TermChoice, kLayerTerms>>;  // [row][position]

struct LayerBonds {
  bool usable = false;
  std::string why_not;  // reason when !usable (for kernel_name() and tests)
  int width = 0, breadth = 0, layers = 0;
  std::vector<LayerPattern> patterns;  // the distinct patterns (fcc and hcp have two each)
  std::vector<int> pattern_of;         // per layer ≥ 1
  std::vector<LayerOrder> orders;      // the distinct summation orders
  std::vector<int> order_of;           // per layer ≥ 1
  // Per layer: −1 if uniform (constants in uniform[layer][kind]), else the offset of
  // the layer's bonds in irregular[kind].
  std::vector<std::int64_t> layer_offset;
  std::vector<std::array<LayerBondConst, kLayerKinds>> uniform;
  std::array<LayerBondArrays, kLayerKinds> irregular;
  int uniform_layers = 0, irregular_layers = 0;
};

// Classifies the model's contacts into layer bonds (3D models only).
LayerBonds build_layer_bonds(const ColumnModel& m);

}  // namespace gp::kernel
