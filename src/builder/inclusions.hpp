// Buried objects ([[inclusion]]): which grains each takes, and what it does to them.
//
// An inclusion's grains get mass mass_ratio·m, or are removed (void = true, a cavity; lattices only). The
// kind says which grains lie within its radius (kinds/column_kind.hpp, grains_within), on the pristine
// column, before any defect is applied. Its ground state is the defect builder's (builder/defects.hpp):
// exact in 1D (the sum rule holds for any masses), relaxed in 2D/3D, with the relaxation report.
//
// Contact laws. Every contact keeps the column's one law, a δ^n, so far: stiffness_ratio must be 1
// (scene.cpp says why: the step kernels carry a and n once). When per-contact prefactors come, the rule to
// keep is this: a contact inside the inclusion takes s·a; a contact between an inclusion grain and a column
// grain takes the series combination 2 s a / (1 + s). Why: the two grains' deformations add at one contact
// force (Hertz: 1/E* = 1/E1 + 1/E2, each half of the overlap in the symmetric case), so the mixed contact
// is two half-springs in series; it reduces to a for s = 1 and is symmetric in the two materials.
#pragma once

#include <vector>

#include "model/column.hpp"
#include "scene/scene.hpp"

namespace gp {

struct InclusionSites {
  std::vector<int> grains;     // grain indices, nearest the centre first
  int depth_top = 0;           // shallowest depth among its grains: the face a pulse from above meets first
  int depth_bottom = 0;        // deepest
};

// The grains of each of the scene's inclusions in this (pristine) column. Throws SceneError naming
// 'inclusion[k].…' when one takes a grain of the top kInclusionFreeSurfaceRows rows or of the fixed
// bottom, or two share or touch a grain (touching: bonded to each other's grains).
std::vector<InclusionSites> inclusion_sites(const Scene& s, const ColumnModel& pristine);

// Applies them: inclusion grains get mass mass_ratio·physics.mass (whatever the random defects gave
// them); cavity grains join `removed` (once each, sorted).
void apply_inclusions(const Scene& s, const std::vector<InclusionSites>& sites, std::vector<double>& masses,
                      std::vector<int>& removed);

}  // namespace gp
