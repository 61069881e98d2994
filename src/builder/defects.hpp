// Impure columns: voids and mass defects (paper Sec. II C).
//
// Voids (2D only): starting from the compacted triangular lattice, one grain
// is removed at a random site in every block of i rows ("semirandom"), never
// next to another removed site; i = 1/(ε W) for a void fraction ε. Mass
// defects: a random fraction of the free grains get mass mass_ratio·m
// (bimodal). In 1D the sum rule with per-grain masses is exact; in 2D, and
// with voids, no per-row solution balances every grain, so the column is
// relaxed by integrating the equations of motion with a viscous damping
// F = −b(t) v that decays to zero, as the paper does (relaxation.hpp).
//
// The relaxed state becomes the model's reference (z0/x0, bond geometry,
// f0 from the kernel's own law), and whatever net static force is left is
// stored in residual_fx/fz, which the stepper and energy add, so the
// integrated equations are exactly Newton's with gravity.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "builder/inclusions.hpp"
#include "builder/relaxation.hpp"
#include "model/column.hpp"
#include "scene/scene.hpp"

namespace gp {

struct DefectReport {
  bool any = false;            // the scene asked for voids, mass defects or inclusions
  // Voids.
  int voids = 0;
  double void_fraction = 0.0;  // removed grains / free grains (rows 1..H−1)
  double void_spacing_rows = 0.0;  // rows per removed grain (the paper's i)
  std::vector<int> void_sites;     // grain indices removed
  // Mass defects.
  int mass_defects = 0;
  double mass_fraction = 0.0;  // defect grains / free grains
  double mass_ratio = 1.0;
  double mean_mass = 1.0;      // m̄ over free grains present: c0 uses it (Eq. 18)
  // Buried objects ([[inclusion]]; builder/inclusions.hpp), not counted among the defects above.
  std::vector<InclusionSites> inclusions;
  int cavity_grains = 0;       // grains the cavities removed
  // Relaxation (2D with defects; 1D mass defects are exact).
  bool relaxed = false;
  RelaxationReport relaxation;
};

struct DefectiveColumn {
  ColumnModel model;
  DefectReport report;
};

// True when the scene asks for voids or mass defects (its inclusions aside).
bool scene_has_defects(const Scene& s);

// Builds the column the scene describes, defects included. Throws SceneError
// naming defects.void_fraction when the voids cannot be placed or the column
// does not hold them (a void closed, or the lattice reorganised).
DefectiveColumn build_defective_column(const Scene& s, const RelaxationSchedule& schedule = {});

// --- pieces, exposed for tests ---

// Number of voids for the scene's void_fraction or void_every_rows (0 if none).
int void_count(const Scene& s);

// Removed sites: one per block of rows, none touching another (lattice
// neighbours given by the pristine contacts); where there are more voids than
// rows (W ≥ 16 allows one per 8 grains of a row) consecutive blocks share a
// row. Throws SceneError if impossible.
std::vector<int> choose_void_sites(const ColumnModel& pristine, int count, std::uint64_t seed);

// Per-grain masses: exactly round(fraction · free grains) free grains, chosen
// at random, get mass ratio·m; the rest (and fixed grains) keep m.
std::vector<double> bimodal_masses(const ColumnModel& pristine, double fraction, double ratio, double m,
                                   std::uint64_t seed);

// A lattice (2D or 3D, the scene's kind) with the given masses and removed sites,
// compacted row by row: each row's bonds share the weight above equally. Rows
// balance as a whole; single grains do not (that is what relaxation fixes). The
// net static force on each grain is stored in residual_fx/fy/fz.
ColumnModel build_layerwise(const Scene& s, const std::vector<double>& masses, const std::vector<int>& removed);

}  // namespace gp
