// Colour maps: t ∈ [0, 1] → colour, by linear interpolation in a table.
//
// Viridis and inferno are matplotlib's perceptually uniform maps (van der Walt
// & Smith, CC0), embedded as every 5th entry of the published 256-entry tables
// (52 entries, so entry k sits exactly at t = k/51 and interpolation between
// them stays within about 1/255 of the full table).
#pragma once

#include "draw_list.hpp"
#include "scene/colouring.hpp"  // ColourMapId: which colouring uses which map is declared there

namespace gp::render {

using gp::ColourMapId;

// Clamps t to [0, 1]; NaN maps to 0.
Rgba sample(ColourMapId map, double t, std::uint8_t alpha = 255);

const char* colour_map_name(ColourMapId map);

}  // namespace gp::render
