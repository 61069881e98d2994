// The main view: grains of the window rows as disks, contacts as force-chain
// segments, depth ticks on the left. Only rows inside the window are visited.
#include <algorithm>
#include <cmath>

#include "colour_map.hpp"
#include "frame_geometry.hpp"
#include "text.hpp"

namespace gp::render::detail {
namespace {

enum class MassClass { Pristine, Heavy, Light };

MassClass mass_class(const ColumnSnapshot& s, int i) {
  if (s.mass.empty()) return MassClass::Pristine;
  const double rel = s.mass[i] / s.pristine_mass;
  if (rel > 1 + 1e-9) return MassClass::Heavy;
  if (rel < 1 - 1e-9) return MassClass::Light;
  return MassClass::Pristine;
}

// Fill and outline of one grain. Kinetic mode colours the grain; force modes
// keep grains a quiet grey so the force chains carry the colour. Mass defects
// are marked by their outline in every mode: heavier = thick dark ring,
// lighter = white ring. Voids are hollow grey rings.
Disk grain_disk(const ColumnSnapshot& s, const ViewOptions& opt, const FrameScales& sc, int i,
                Vec2 centre, float radius) {
  Disk d;
  d.centre = centre;
  d.radius = radius;
  d.grain = i;
  if (!s.present.empty() && !s.present[i]) {
    d.fill = {0, 0, 0, 0};
    d.outline = {150, 152, 168, 255};
    d.outline_width = std::max(1.0f, 0.14f * radius);
    return d;
  }
  if (!colouring_info(opt.colouring).needs_forces) {  // grains carry the colour; else the contacts do
    const double floor = frame_map_floor(opt);
    d.fill = sample(frame_colour_map(opt), floor + (1 - floor) * sc.ke.to_t(kinetic_energy(s, i)));
    d.outline = {0, 0, 0, 120};
    d.outline_width = std::max(0.6f, 0.08f * radius);
  } else {
    d.fill = {62, 66, 80, 255};
    d.outline = {30, 32, 40, 255};
    d.outline_width = std::max(0.6f, 0.08f * radius);
  }
  switch (mass_class(s, i)) {
    case MassClass::Heavy:
      d.outline = {6, 6, 10, 255};
      d.outline_width = std::max(1.5f, 0.32f * radius);
      break;
    case MassClass::Light:
      d.outline = {255, 255, 255, 255};
      d.outline_width = std::max(1.2f, 0.2f * radius);
      break;
    case MassClass::Pristine: break;
  }
  return d;
}

// Colour and width of a contact, or false when it must not be drawn: zero
// total force (an open contact), or zero dynamic force (unchanged from the
// ground state; round-off below 1e-9 of the force counts as zero).
bool contact_style(const ColumnSnapshot& s, const ViewOptions& opt, const FrameScales& sc, std::size_t k,
                   float max_width, Rgba& colour, float& width) {
  double t;
  if (opt.colouring == Colouring::ForceTotal) {
    const double f = k < s.force_total.size() ? s.force_total[k] : 0.0;
    if (!(f > 0)) return false;
    t = sc.force.to_t(f);
    const double floor = frame_map_floor(opt);
    colour = sample(frame_colour_map(opt), floor + (1 - floor) * t);
  } else {
    const double fd = k < s.force_dynamic.size() ? s.force_dynamic[k] : 0.0;
    const double ft = k < s.force_total.size() ? s.force_total[k] : 0.0;
    if (!(std::fabs(fd) > 1e-9 * std::max(std::fabs(ft), std::fabs(fd)))) return false;
    const double u = sc.dynamic.to_t(fd);  // 0.5 = zero
    colour = sample(frame_colour_map(opt), u);
    t = std::fabs(2 * u - 1);
  }
  width = std::max(0.8f, static_cast<float>(t) * max_width);
  return true;
}

// Grain i's disk, and its periodic images that reach into the view from beyond the x boundary.
void push_grain(const ColumnSnapshot& s, const ViewOptions& opt, const ColumnFrame& f, const FrameScales& sc, int i,
                float radius, bool sphere, DrawLayer& layer) {
  Disk d = grain_disk(s, opt, sc, i, f.to_px(s.x[i], s.z[i]), radius);
  d.sphere = sphere;
  layer.disks.push_back(d);
  if (!f.periodic) return;
  const double view_lo = f.x_centre - f.half_width, view_hi = f.x_centre + f.half_width;
  const double r_world = 0.5 * s.r_c;
  for (double shift : {-s.box_width, s.box_width}) {
    const double x = s.x[i] + shift;
    if (x + r_world < view_lo || x - r_world > view_hi) continue;
    Disk g = d;
    g.centre = f.to_px(x, s.z[i]);
    g.ghost = true;
    g.fill.a = static_cast<std::uint8_t>(g.fill.a / 2);
    g.outline.a = static_cast<std::uint8_t>(g.outline.a / 2);
    layer.disks.push_back(g);
  }
}

void draw_grains(const ColumnSnapshot& s, const ViewOptions& opt, const ColumnFrame& f,
                 const FrameScales& sc, DrawLayer& layer) {
  const float radius = static_cast<float>(0.5 * s.r_c * f.scale);
  if (!cut_open(s)) {
    for (int r = f.rows.row_lo; r <= f.rows.row_hi; ++r)
      for (int c = 0; c < s.width; ++c) push_grain(s, opt, f, sc, r * s.width + c, radius, false, layer);
    return;
  }
  // 3D: the slab's two rows of every layer as shaded spheres, farthest first so nearer
  // spheres cover them (the slab's rows interleave in x and adjacent layers overlap in z,
  // so a sphere can hide parts of spheres one layer up or down too: sort over the window).
  const std::size_t first = layer.disks.size();
  const int per = layer_size(s), row0 = s.breadth / 2 - 1;
  for (int r = f.rows.row_lo; r <= f.rows.row_hi; ++r)
    for (int row = row0; row <= row0 + 1; ++row)
      for (int c = 0; c < s.width; ++c) push_grain(s, opt, f, sc, r * per + row * s.width + c, radius, true, layer);
  std::stable_sort(layer.disks.begin() + first, layer.disks.end(), [&](const Disk& a, const Disk& b) {
    return view_distance(s, a.grain) > view_distance(s, b.grain);
  });
}

void draw_contacts(const ColumnSnapshot& s, const ViewOptions& opt, const ColumnFrame& f,
                   const FrameScales& sc, DrawLayer& layer) {
  // Full-scale force: a third of a grain diameter, so the grains still show between links.
  // 3D: an eighth, as the slab's two rows project up to nine links a grain on top of each other.
  const float max_width = static_cast<float>((cut_open(s) ? 0.125 : 0.33) * s.r_c * f.scale);
  const std::int32_t first = f.rows.row_lo * layer_size(s), last = (f.rows.row_hi + 1) * layer_size(s);
  const bool have_bonds = s.bond_dx.size() == s.ca.size() && s.bond_dz.size() == s.ca.size();
  const bool cut = cut_open(s);
  for (std::size_t k = 0; k < s.ca.size(); ++k) {
    const std::int32_t a = s.ca[k], b = s.cb[k];
    if ((a < first || a >= last) && (b < first || b >= last)) continue;
    // 3D: bonds between drawn grains only, projected like them (a link to a grain cut
    // away would end in empty space). The slab never wraps in y, so only x needs images.
    if (cut && !(in_cut(s, a) && in_cut(s, b))) continue;
    Rgba colour;
    float width;
    if (!contact_style(s, opt, sc, k, max_width, colour, width)) continue;
    // Current b − a, taken to the periodic image the ground-state bond points
    // at, so a bond across the x boundary is drawn from a (and, mirrored, into b).
    double dx = s.x[b] - s.x[a];
    const double dz = s.z[b] - s.z[a];
    bool wrapped = false;
    if (f.periodic && s.box_width > 0) {
      const double want = have_bonds ? s.bond_dx[k] : 0.0;
      const double shift = std::round((want - dx) / s.box_width) * s.box_width;
      wrapped = shift != 0;
      dx += shift;
    }
    const Vec2 pa = f.to_px(s.x[a], s.z[a]);
    const Vec2 pb = f.to_px(s.x[a] + dx, s.z[a] + dz);
    layer.segments.push_back({pa, pb, width, colour, static_cast<int>(k)});
    if (wrapped) {
      const Vec2 qa = f.to_px(s.x[b] - dx, s.z[b] - dz);
      layer.segments.push_back({qa, f.to_px(s.x[b], s.z[b]), width, colour, static_cast<int>(k)});
    }
  }
}


}  // namespace

void draw_depth_ticks(const ColumnFrame& f, const Layout& L, DrawList& out) {
  const float u = L.unit;
  const double half = 0.5 * f.rows.shown;
  const double top = f.rows.centre_depth - half, bottom = f.rows.centre_depth + half;
  const double step = std::max(1.0, nice_step(bottom - top, 6));
  for (double d = std::ceil(std::max(0.0, top) / step) * step; d <= bottom; d += step) {
    const float y = f.depth_to_y(d);
    if (y < f.panel.y0 + 2 * u || y > f.panel.y1 - 2 * u) continue;
    out.overlay.segments.push_back({{f.panel.x0 - 3 * u, y}, {f.panel.x0 - u, y}, u, kTextDim});
    out.overlay.texts.push_back({{f.panel.x0 - 5 * u, y - 0.5f * text_height(u)}, format_number(d, 6), kTextDim, u,
                                 Align::Right});
  }
}

void draw_column(const ColumnSnapshot& s, const ViewOptions& opt, const ColumnFrame& f, const FrameScales& sc,
                 const Layout& L, const Caption& caption, DrawLayer& layer, DrawList& out) {
  layer.clip = f.panel;
  layer.rects.push_back({f.panel, kPanel, {}, 0});
  draw_grains(s, opt, f, sc, layer);
  if (colouring_info(opt.colouring).needs_forces) draw_contacts(s, opt, f, sc, layer);

  const float u = L.unit;
  const Rect frame{f.panel.x0 - 0.5f * u, f.panel.y0 - 0.5f * u, f.panel.x1 + 0.5f * u, f.panel.y1 + 0.5f * u};
  out.overlay.rects.push_back({frame, {0, 0, 0, 0}, kAccent, std::max(1.0f, 0.5f * u)});
  if (opt.show_text) {
    draw_depth_ticks(f, L, out);
    const float room = f.panel.width() + L.tick_label_width + L.gap - 2 * u;
    std::string text = fit_text({caption.full, caption.brief}, room, u);
    if (!text.empty())
      out.overlay.texts.push_back({{f.panel.x0 - L.tick_label_width, L.caption_y}, std::move(text), kTextDim, u,
                                   Align::Left});
  }
}

void draw_zoom_band(const Rect& band_in, const Rect& inner, const Layout& L, DrawList& out) {
  const float u = L.unit;
  Rect band = band_in;
  if (band.height() < 2 * u) {  // keep a visible band even for a 10 000-row overview
    const float mid = 0.5f * (band.y0 + band.y1);
    band.y0 = mid - u;
    band.y1 = mid + u;
  }
  const float w = std::max(1.0f, 0.5f * u);
  out.overlay.rects.push_back({band, {255, 255, 255, 30}, kAccent, w});
  const Rgba connector{kAccent.r, kAccent.g, kAccent.b, 90};
  out.overlay.segments.push_back({{band.x1 + w, band.y0}, {inner.x0 - u, inner.y0}, w, connector});
  out.overlay.segments.push_back({{band.x1 + w, band.y1}, {inner.x0 - u, inner.y1}, w, connector});
}

}  // namespace gp::render::detail
