// The panels a frame can show (render.panels), declared once: the scene key's
// value and what the panel is. The renderer's layout places the ones asked for
// left to right in this table's order; the scene parser reads the same table.
#pragma once

#include <cstddef>
#include <iterator>

#include "scene/enum_table.hpp"

namespace gp {

enum class Panel { Overview, Window, Closeup, Profiles, ColourBar };

struct PanelInfo {
  Panel panel;
  const char* key;   // render.panels = ["…", …]
  const char* what;  // for `grainpulse keys` and messages
};

inline constexpr PanelInfo kPanels[] = {
    {Panel::Overview, "overview", "kinetic energy per row of the whole column, the window and the front marked"},
    {Panel::Window, "window", "the grains of the camera's rows (render.camera, render.window_rows)"},
    {Panel::Closeup, "closeup", "the grains around the front, render.zoom times closer than the window"},
    {Panel::Profiles, "profiles",
     "velocity, kinetic energy and dynamic contact force against depth over the window's rows, the front marked"},
    {Panel::ColourBar, "colour_bar", "the colour scale with its ticks"},
};
inline constexpr std::size_t kPanelCount = std::size(kPanels);

static_assert(rows_follow_enum(kPanels, &PanelInfo::panel), "kPanels rows must follow the Panel enum");

// A set of panels (bit i = kPanels[i]).
struct PanelSet {
  unsigned bits = 0;
  constexpr bool has(Panel p) const { return bits >> unsigned(p) & 1u; }
  constexpr PanelSet with(Panel p) const { return {bits | 1u << unsigned(p)}; }
  constexpr PanelSet without(Panel p) const { return {bits & ~(1u << unsigned(p))}; }
  friend constexpr bool operator==(PanelSet, PanelSet) = default;
};

// What a frame shows unless render.panels says otherwise.
inline constexpr PanelSet kDefaultPanels =
    PanelSet{}.with(Panel::Overview).with(Panel::Window).with(Panel::Closeup).with(Panel::ColourBar);

}  // namespace gp
