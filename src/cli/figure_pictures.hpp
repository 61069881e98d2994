// The column pictures of `grainpulse figures` (Figs. 1 and 10) drawn by the
// project's renderer; empty when grainpulse is built without render/.
#pragma once

#include "figures/figures.hpp"

namespace gp {

figures::ColumnRenderer figure_column_renderer();

}  // namespace gp
