// Pictures of the top of a 2D column as discs (Figs. 1 and 10), drawn with
// PLplot until the project's renderer (branch render) is on main.
#pragma once

#include <functional>
#include <string>

#include "figures/plot.hpp"
#include "model/column.hpp"

namespace gp::figures {

// Discs for the top `rows` rows of m at its reference positions; voids as
// grey outlines at their lattice sites; colour(i) picks each grain's fill.
plot::Panel column_picture(const ColumnModel& m, int rows, const std::function<plot::Colour(std::size_t)>& colour,
                           const std::string& title);

// Static load a grain rests with (Σ f0 of its bonds to the row below) over its row's mean.
std::vector<double> relative_static_load(const ColumnModel& m);

}  // namespace gp::figures
