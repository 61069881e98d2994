// Pictures of the top of a 2D column (Figs. 1 and 10): PLplot discs (the
// static-load map, and the fallback when grainpulse is built without render/),
// and the snapshot of the column at rest that the project's renderer draws.
#pragma once

#include <functional>
#include <string>

#include "figures/plot.hpp"
#include "model/column.hpp"
#include "observers/snapshot.hpp"

namespace gp::figures {

// Discs for the top `rows` rows of m at its reference positions; voids as
// grey outlines at their lattice sites; colour(i) picks each grain's fill.
plot::Panel column_picture(const ColumnModel& m, int rows, const std::function<plot::Colour(std::size_t)>& colour,
                           const std::string& title);

// The column at rest in its (relaxed) ground state: zero velocities, static contact forces.
ColumnSnapshot rest_snapshot(const ColumnModel& m, double pristine_mass);

// Static load a grain rests with (Σ f0 of its bonds to the row below) over its row's mean.
std::vector<double> relative_static_load(const ColumnModel& m);

}  // namespace gp::figures
