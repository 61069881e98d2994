// Figs. 1 and 2: columns with voids — pictures, kinetic energy vs depth
// (Fig. 9, the pulse speed with voids: fig_void_prefactor.cpp).
#include "figures/figures.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "builder/defects.hpp"
#include "figures/catalogue.hpp"
#include "figures/column_picture.hpp"

namespace gp::figures {

namespace {

double front_depth_at(const Simulation& sim, double t) {
  double best = 0, dt = INFINITY;
  for (const auto& f : sim.front_track())
    if (std::fabs(f.time - t) < dt) dt = std::fabs(f.time - t), best = f.depth;
  return best;
}

// A kinetic-energy profile on the log axis, cut where a row has none (exactly at rest, or
// below the axis): a line joining the rows on either side would draw a flat stretch of energy
// that no row has. A row with energy between two at rest is a dot.
void add_without_gaps(plot::Panel& p, const plot::Series& s) {
  for (auto piece : split_at_gaps(s, p.logy)) {
    if (piece.x.size() == 1) piece.style = plot::Style::Markers, piece.marker = "•", piece.marker_scale = 0.5;
    p.series.push_back(piece);
  }
}

}  // namespace

FigureResult figure_ke_profile(const FigureConfig& cfg, const RunSet& runs, const std::filesystem::path& dir) {
  FigureResult out;
  out.key = "fig2";
  out.file = "fig2_kinetic_energy_vs_depth.png";
  const Simulation& sv = runs.sim(ke_profile_run());
  const Simulation* sp = runs.ok(ke_profile_pristine_run()) ? &runs.sim(ke_profile_pristine_run()) : nullptr;
  plot::Panel p;
  p.logy = true;
  p.xlabel = "depth z (rows)";
  p.ylabel = "kinetic energy per grain";
  p.title = fmt::format("Fig. 2: kinetic energy vs depth, 2D, ε = {:.1f} % voids, v#dimpact#u = {:g}, n = 5/2",
                        100 * sv.defects().void_fraction, cfg.fig2_v);
  json times = json::array();
  double kmax = 0;
  const auto& pv = sv.kinetic_profiles();
  for (std::size_t i = 0; i < pv.size(); ++i) {
    const auto colour = plot::nth_colour(int(i));
    plot::Series s;
    s.label = fmt::format("t = {:g}", pv[i].requested_time);
    s.colour = colour;
    s.line_width = 1.5;
    for (std::size_t z = 0; z < pv[i].ke_by_depth.size(); ++z) s.x.push_back(double(z)), s.y.push_back(pv[i].ke_by_depth[z]);
    for (double x : s.y) kmax = std::max(kmax, x);
    add_without_gaps(p, s);
    // Where is the energy: in the pulse (within 40 rows behind to 10 ahead of the front) or behind it?
    const double front = front_depth_at(sv, pv[i].time);
    auto split = [&](const std::vector<double>& ke, double fr) {
      double pulse = 0, behind = 0, total = 0;
      for (std::size_t z = 0; z < ke.size(); ++z) {
        total += ke[z];
        if (z >= fr - 40 && z <= fr + 10) pulse += ke[z];
        else if (z < fr - 40) behind += ke[z];
      }
      return std::pair<double, double>{total > 0 ? pulse / total : 0, total > 0 ? behind / total : 0};
    };
    auto [pulse_v, behind_v] = split(pv[i].ke_by_depth, front);
    json row = {{"t", pv[i].time}, {"front_depth", front}, {"pulse_fraction", pulse_v}, {"behind_fraction", behind_v}};
    if (sp && i < sp->kinetic_profiles().size()) {
      const auto& pp = sp->kinetic_profiles()[i];
      plot::Series s2;
      s2.label = i == 0 ? "pristine column (dashed)" : "";
      s2.colour = colour;
      s2.line_style = 2;
      s2.line_width = 1.0;
      for (std::size_t z = 0; z < pp.ke_by_depth.size(); ++z) s2.x.push_back(double(z)), s2.y.push_back(pp.ke_by_depth[z]);
      for (double x : s2.y) kmax = std::max(kmax, x);
      add_without_gaps(p, s2);
      const double fp = front_depth_at(*sp, pp.time);
      auto [pulse_p, behind_p] = split(pp.ke_by_depth, fp);
      // Late, the pristine rows far behind the pulse move together: their kinetic energy per grain
      // is nearly the same over hundreds of rows (t = 10, 1000 rows: 3.4–5.2e-10 over rows 0–270,
      // measured), a long flat stretch of the dashed line that is data, not a line drawn across
      // rows at rest (those are left out). Dots on every 10th row say so; the rows at rest behind
      // the pulse are counted.
      plot::Series dots;
      dots.style = plot::Style::Markers, dots.colour = colour, dots.marker = "•", dots.marker_scale = 0.35;
      int at_rest_behind = 0;
      for (std::size_t z = 0; z < pp.ke_by_depth.size(); ++z) {
        if (z % 10 == 0) dots.x.push_back(double(z)), dots.y.push_back(pp.ke_by_depth[z]);
        if (z + 40 < fp && pp.ke_by_depth[z] == 0) ++at_rest_behind;
      }
      p.series.push_back(dots);
      row["pristine"] = {{"front_depth", fp}, {"pulse_fraction", pulse_p}, {"behind_fraction", behind_p},
                         {"rows_at_rest_behind_pulse", at_rest_behind}};
    }
    times.push_back(row);
  }
  p.ymax = 1e3 * kmax, p.ymin = kmax * 1e-9;  // three empty decades on top for the legend: the pulses run to the right edge
  p.legend_at = plot::Panel::Corner::TopRight;
  if (!times.empty())
    p.notes = {fmt::format("t = {:.3g}: {:.0f} % of the KE in the pulse, {:.0f} % behind it",
                           times.back()["t"].get<double>(), 100 * times.back()["pulse_fraction"].get<double>(),
                           100 * times.back()["behind_fraction"].get<double>())};
  if (!times.empty() && times.back().contains("pristine")) {
    const auto& pr = times.back()["pristine"];
    p.notes.push_back(fmt::format("pristine: {:.0f} % in the pulse, {:.0f} % behind", 100 * pr["pulse_fraction"].get<double>(),
                                  100 * pr["behind_fraction"].get<double>()));
    p.notes.push_back(fmt::format("pristine rows at rest behind the pulse: {}", pr["rows_at_rest_behind_pulse"].get<int>()));
  }
  p.notes_at = plot::Panel::Corner::TopLeft;  // above the curves, beside the legend
  plot::Figure f;
  f.panels = {p};
  f.caption = "pulse = 40 rows behind to 10 ahead of the tracked front; row means per grain; rows at rest not drawn";
  write_png(f, dir, out.file);
  out.numbers = {{"file", out.file}, {"times", times}, {"void_fraction", sv.defects().void_fraction},
                 {"paper", "a large fraction of the pulse energy is converted into random motion near the surface"}};
  return out;
}

FigureResult figure_void_picture(const FigureConfig& cfg, const RunSet& runs, const std::filesystem::path& dir,
                                 const ColumnRenderer& renderer) {
  FigureResult out;
  out.key = "fig1";
  out.file = "fig1_columns_pristine_and_voids.png";
  const int rows = 28;
  plot::Figure f;
  f.width = 1100, f.height = 900;
  std::vector<std::pair<std::string, std::string>> cols = {{void_run(0), "(a) pristine"}};
  const double e_max = cfg.void_fractions.back();
  cols.push_back({void_run(0.05), "(b) ε = 5 %"});
  cols.push_back({void_run(e_max), fmt::format("(c) ε = {:g} %", 100 * e_max)});
  json shown = json::array();
  std::vector<ColumnPicture> pictures;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (!runs.ok(cols[i].first)) continue;
    const auto& m = runs.sim(cols[i].first).model();
    const auto load = relative_static_load(m);
    auto colour = [&](std::size_t g) {
      return load[g] < 0.7 ? plot::Blue : load[g] > 1.3 ? plot::Vermilion : plot::SkyBlue;
    };
    plot::Panel p = column_picture(m, rows, colour, cols[i].second);
    p.vx0 = 0.03 + 0.33 * i, p.vx1 = p.vx0 + 0.28, p.vy0 = 0.1, p.vy1 = 0.93;
    f.panels.push_back(p);
    // The renderer's header is plain ASCII (stb_easy_font): "eps" for ε.
    std::string title = cols[i].second;
    if (const auto at = title.find("ε"); at != std::string::npos) title.replace(at, std::string("ε").size(), "eps");
    pictures.push_back({rest_snapshot(m, runs.sim(cols[i].first).scene().physics.mass), title + (i ? " voids" : "")});
    int under = 0, over = 0, n = 0;
    for (std::size_t g = 0; g < m.grain_count(); ++g)
      if (m.present[g] && m.inv_mass[g] > 0) n++, under += load[g] < 0.7, over += load[g] > 1.3;
    shown.push_back({{"run", cols[i].first}, {"grains_under_0.7_load", double(under) / n}, {"grains_over_1.3_load", double(over) / n}});
  }
  f.caption = fmt::format("Fig. 1: top {} rows of W = 8 columns at rest;\ncolour = static load / row mean: dark blue < 0.7, "
                          "light 0.7–1.3, red > 1.3; grey rings = voids",
                          rows);
  // With the project's renderer: the columns as `grainpulse run` draws them (force chains coloured
  // by the static contact force, voids as hollow rings), and the load map beside it.
  const std::string load_file = renderer ? "fig1_static_load_map.png" : out.file;
  write_png(f, dir, load_file);
  if (renderer) renderer(pictures, rows, dir / out.file);
  out.numbers = {{"file", out.file}, {"load_map_file", load_file}, {"drawn_by", renderer ? "grainpulse renderer" : "PLplot"},
                 {"columns", shown}};
  return out;
}

}  // namespace gp::figures
