// A kind of column: the one table of everything that differs between the
// column geometries (the 1D chain, the 2D triangular lattice, …), the way Box2D
// keeps a shape's functions in one table and LAMMPS registers a style in one
// line. Code that must tell the geometries apart asks the kind; it never
// branches on column.dimension. A new kind is its own file defining a
// ColumnKind, plus one line in kinds/registry.cpp.
//
// Depth convention of the closed forms: `load` is the weight a grain's lattice
// column carries through the bonds below it — at depth z (z grains/rows above),
// the weight of z grains when the caller passes m g z (c0_pristine does).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "model/force_law.hpp"

namespace gp {

struct ColumnDef;
struct ColumnModel;
struct Scene;
enum class Method;  // scene/scene.hpp

// A column shape the kind cannot build: the scene key to blame and why.
struct ShapeProblem {
  std::string key, reason;
};

// The step kernel a kind's columns run on when their contacts fit its pattern (the
// stepper falls back to the general contact list otherwise, and says why).
enum class StepKernel {
  Chain,    // stepper/chain_kernel.hpp: grain after grain
  Rows,     // stepper/lattice_kernel.hpp: triangular rows, fixed neighbours
  Layers,   // stepper/layer_kernel.hpp: close-packed layers, fixed neighbours
};

struct ColumnKind {
  int dimension = 0;           // column.dimension that selects this kind
  const char* name = "";       // in messages: "1D chain", "2D triangular lattice"
  const char* layer = "";      // what a depth counts: "grain", "row", "layer"
  int bonds_below = 1;         // bonds that carry each grain from the layer below
  bool moves_sideways = false; // grains move across the column: sideways noise, sideways kinetic energy
  bool holds_voids = false;    // a removed grain leaves the grains above it supported
  // Mass defects keep the ground state exact (1D sum rule); otherwise a guess is relaxed.
  bool exact_with_mass_defects = false;
  // ω_max ≈ factor·sqrt(k/m) for the stiffest contact k: 2 for a chain, more in a denser lattice
  // (used to estimate a run's cost before its time step is chosen).
  double max_frequency_factor = 2.0;
  StepKernel kernel = StepKernel::Chain;
  bool drawn = true;           // the renderer draws it (render.movie, render.frames)
  const char* methods = "any integrator.method";       // for the refusal below
  bool (*steps_with)(Method method) = [](Method) { return true; };
  // The column keys' constraints for this kind (column.width ≥ 3, …); nullopt when the shape is fine.
  std::optional<ShapeProblem> (*check_shape)(const ColumnDef& c) = nullptr;

  // ---- closed forms of the pristine column (r_c = 1)
  // Overlap of the bonds below a grain whose lattice column weighs `load`.
  double (*overlap_for_load)(const ContactLaw& law, double load) = nullptr;
  // Largest load the bonds below a grain can carry (+inf: no geometric limit).
  double (*max_load)(const ContactLaw& law) = nullptr;
  // Horizontal reach of a bond to the layer below, in r_c: 0 (chain), 1/2 (2D), 1/√3 (3D).
  double bond_reach = 0.0;
  // Stiffness per grain against a plane wave (whole layers moving vertically) at bond overlap δ.
  double (*plane_wave_stiffness)(const ContactLaw& law, double delta) = nullptr;

  // ---- builder
  int (*grains_per_layer)(const ColumnDef& c) = nullptr;
  ColumnModel (*build_pristine)(const Scene& s) = nullptr;
  // The ground state with these per-grain masses and voids: exact where exact_with_mass_defects
  // and there are no voids, otherwise a layer-wise guess that the damped relaxation finishes.
  // Null: the kind is built pristine only (scenes with defects are refused).
  ColumnModel (*build_with_defects)(const Scene& s, const std::vector<double>& masses,
                                    const std::vector<int>& void_sites) = nullptr;

  // ---- where grains are, in a built column (inclusions, sensors). (x, y) across the column in r_c from the
  // box's edge (ignored by a chain); depth in layers below the surface.
  // The grains within `radius` r_c of the grain nearest the point, nearest first; radius 0: that grain.
  std::vector<int> (*grains_within)(const ColumnModel& m, int depth, double x, double y, int radius) = nullptr;
  // The `count` grains of the layer at `depth` nearest (x, y), nearest first; count 0: the whole layer.
  std::vector<int> (*grains_near)(const ColumnModel& m, int depth, double x, double y, int count) = nullptr;
};

// The lattices' geometry (kinds/lattice_geometry.cpp): by ground-state centres, periodic across.
std::vector<int> lattice_grains_within(const ColumnModel& m, int depth, double x, double y, int radius);
std::vector<int> lattice_grains_near(const ColumnModel& m, int depth, double x, double y, int count);

// The kind of column.dimension = d; throws std::invalid_argument naming the known dimensions.
const ColumnKind& column_kind(int dimension);
// Every registered kind, in dimension order.
std::span<const ColumnKind* const> column_kinds();
// "1, 2" — the dimensions the registry knows, for messages and key docs.
std::string known_dimensions();

// Long-wavelength sound speed of a pristine column at depth z, in layers per unit time:
// c0 = sqrt(K/m), K the kind's plane-wave stiffness under the load of z grains.
double c0_of_kind(const ColumnKind& kind, const ContactLaw& law, double g, double mass, double depth);

}  // namespace gp
