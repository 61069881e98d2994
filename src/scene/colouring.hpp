// What colours a picture, declared once: the scene key's value, the panel's
// label, the frame's legend and colour-bar titles, the colour map, and whether
// snapshots must carry contact forces (a force pass the kinetic colouring does
// not pay for). The scene parser, the renderer and the panel all read this
// table; a new colouring is a row here plus its drawing in render/.
#pragma once

#include <cstddef>
#include <iterator>

namespace gp {

enum class Colouring { Kinetic, ForceTotal, ForceDynamic };

// The colour maps render/colour_map.cpp implements.
enum class ColourMapId {
  Viridis,  // sequential; grain kinetic energy (its dark end stays visible on black)
  Inferno,  // sequential; total contact force
  Diverging // dark-centred diverging for signed dynamic force: t = 0.5 is zero,
            // t > 0.5 compression beyond static (warm), t < 0.5 unloading (cool)
};

struct ColouringInfo {
  Colouring mode;
  const char* key;          // render.colour = "…" (scene files, run.h5's scene)
  const char* panel_label;  // the panel's "colouring" choice (UI scripts select by it)
  const char* legend;       // the frame header's "colour: …"
  const char* bar_title;    // the colour bar's title
  const char* bar_brief;    // … where the bar is short
  ColourMapId map;          // the grains' (kinetic) or the contacts' (forces) map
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

constexpr bool colourings_in_enum_order() {
  for (std::size_t i = 0; i < kColouringCount; ++i)
    if (std::size_t(kColourings[i].mode) != i) return false;
  return true;
}
static_assert(colourings_in_enum_order(), "kColourings rows must follow the Colouring enum");

constexpr const ColouringInfo& colouring_info(Colouring c) { return kColourings[std::size_t(c)]; }
inline const char* colouring_name(Colouring c) { return colouring_info(c).key; }

}  // namespace gp
