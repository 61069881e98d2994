// What colours a picture, declared once: the scene key's value, the panel's
// label, the frame's legend and colour-bar titles, the colour map, and whether
// snapshots must carry contact forces (a force pass the kinetic colouring does
// not pay for). The scene parser, the renderer and the panel all read this
// table; a new colouring is a row here plus its drawing in render/.
#pragma once

#include <cstddef>
#include <iterator>

#include "scene/enum_table.hpp"

namespace gp {

enum class Colouring { Kinetic, ForceTotal, ForceDynamic };

// The colour maps render/colour_map.cpp implements.
enum class ColourMapId {
  Viridis,  // sequential; grain kinetic energy (its dark end stays visible on black)
  Inferno,  // sequential; total contact force
  Diverging // dark-centred diverging for signed dynamic force: t = 0.5 is zero,
            // t > 0.5 compression beyond static (warm), t < 0.5 unloading (cool)
};

// The colour maps, declared once: render.colour_map's value, the name a colour bar or message
// shows, and where the map's dark end stops showing on the frame's near-black background (a
// sequential map used from the bottom starts there, so the weakest values stay visible).
struct ColourMapInfo {
  ColourMapId map;
  const char* key;   // render.colour_map = "…"
  const char* name;  // for people
  double dark_floor; // t below this vanishes on the background (inferno's darkest fifth)
};

inline constexpr ColourMapInfo kColourMaps[] = {
    {ColourMapId::Viridis, "viridis", "viridis", 0.0},
    {ColourMapId::Inferno, "inferno", "inferno", 0.18},
    {ColourMapId::Diverging, "diverging", "dark diverging", 0.0},
};
inline constexpr std::size_t kColourMapCount = std::size(kColourMaps);

static_assert(rows_follow_enum(kColourMaps, &ColourMapInfo::map), "kColourMaps rows must follow the ColourMapId enum");

constexpr const ColourMapInfo& colour_map_info(ColourMapId m) { return kColourMaps[std::size_t(m)]; }

struct ColouringInfo {
  Colouring mode;
  const char* key;          // render.colour = "…" (scene files, run.h5's scene)
  const char* panel_label;  // the panel's "colouring" choice (UI scripts select by it)
  const char* legend;       // the frame header's "colour: …"
  const char* bar_title;    // the colour bar's title
  const char* bar_brief;    // … where the bar is short
  ColourMapId map;          // the grains' (kinetic) or the contacts' (forces) map, unless render.colour_map names another
  bool needs_forces;        // snapshots must carry contact forces
};

inline constexpr ColouringInfo kColourings[] = {
    {Colouring::Kinetic, "kinetic", "kinetic", "colour: kinetic energy", "grain kinetic energy (log scale)", "grain KE",
     ColourMapId::Viridis, false},
    {Colouring::ForceTotal, "force_total", "total force", "colour: total contact force", "contact force (width too)",
     "force", ColourMapId::Inferno, true},
    {Colouring::ForceDynamic, "force_dynamic", "dynamic force", "colour: dynamic contact force",
     "dynamic force: + compression, - unloading", "dynamic force", ColourMapId::Diverging, true},
};
inline constexpr std::size_t kColouringCount = std::size(kColourings);

static_assert(rows_follow_enum(kColourings, &ColouringInfo::mode), "kColourings rows must follow the Colouring enum");

constexpr const ColouringInfo& colouring_info(Colouring c) { return kColourings[std::size_t(c)]; }
inline const char* colouring_name(Colouring c) { return colouring_info(c).key; }

}  // namespace gp
