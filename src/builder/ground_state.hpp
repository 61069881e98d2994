// Column builder: scene → ColumnModel in its exact gravitationally compacted ground state.
//
// 1D: the sum rule a n δ_{i,i+1}^(n−1) = g Σ_{j>i} m_j fixes every overlap.
// 2D: triangular lattice, periodic in x; each grain rests on two grains of
// the row below, and the 2W bonds between rows i and i+1 carry the weight of
// the rows above: a n δ_i^(n−1) cos θ_i = g M_{>i} / (2W), with
// sin θ = (r_c/2)/(r_c − δ). In-row neighbours touch with zero force.
//
// The model stores f0 = F(δ0) evaluated by the same specialised law as the
// stepper, and the stepper integrates forces relative to f0, so the prepared
// state is an exact rest state of the integrated equations; the true force
// balance (including gravity) is measured by ground_state_residual().
#pragma once

#include <vector>

#include "model/column.hpp"
#include "scene/scene.hpp"

namespace gp {

// Pristine masses, or a caller-supplied per-grain mass list (mass defects).
ColumnModel build_chain_1d(const Scene& s, const std::vector<double>& masses = {});
ColumnModel build_lattice_2d(const Scene& s);

// Overlap carrying per-bond vertical load T in the 2D lattice (Newton on the log form).
double lattice_overlap_for_load(const ContactLaw& law, double load, double r_c = 1.0);

// max |net force on a free grain| / max contact force, for the model at rest,
// with gravity and the true contact forces (not the stepper's relative form).
double ground_state_residual(const ColumnModel& m);

// Static contact forces f0, f0x, f0z of the contacts at their overlaps delta0, from
// the stepper's own specialised law, so F(δ0) − f0 is exactly zero at rest.
void fill_static_forces(ColumnModel& m);

// Analytic long-wavelength sound speed at depth z (grains/rows per unit time)
// for a pristine column of the kind column.dimension = dimension (kinds/column_kind.hpp):
// 1D c0 = sqrt(k/m); 2D plane wave c0 = sqrt(K/m) with K = 2 (k cos²θ − (f/r) sin²θ)
// per grain. The contact at depth z carries z grains/rows.
double c0_pristine(int dimension, const ContactLaw& law, double g, double mass, double depth);

}  // namespace gp
