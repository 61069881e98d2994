#include "panel.hpp"
#include "kinds/column_kind.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>

#include <fmt/format.h>

#include <GL/gl.h>
#include <backends/imgui_impl_opengl2.h>

#include "builder/defects.hpp"
#include "draw_list.hpp"
#include "gl_backend.hpp"

namespace gp::ui {

namespace {

constexpr float kLabelWidth = 112.0f;  // the label column: widgets line up to its right
const ImVec4 kRed{1.0f, 0.36f, 0.33f, 1.0f};
const ImVec4 kAmber{1.0f, 0.78f, 0.35f, 1.0f};
const ImVec4 kDim{0.62f, 0.65f, 0.72f, 1.0f};

// The "colouring" choice's labels, in the order of the one table (scene/colouring.hpp).
const std::array<const char*, kColouringCount> kColouringLabels = [] {
  std::array<const char*, kColouringCount> labels{};
  for (std::size_t i = 0; i < kColouringCount; ++i) labels[i] = kColourings[i].panel_label;
  return labels;
}();

const ColumnType& type_of(int column_type) { return kColumnTypeTable[column_type]; }

std::string number_text(double x, const char* unit = "") {
  if (!std::isfinite(x)) return "n/a";
  return fmt::format("{:.6g}{}", x, unit);
}

}  // namespace

void apply_style() {
  ImGui::StyleColorsDark();
  ImGuiStyle& st = ImGui::GetStyle();
  st.WindowRounding = 0;
  st.FrameRounding = 3;
  st.WindowBorderSize = 0;
  st.Colors[ImGuiCol_WindowBg] = ImVec4(kPanelBackground[0] / 255.f, kPanelBackground[1] / 255.f, kPanelBackground[2] / 255.f, 1.f);
  st.Colors[ImGuiCol_PopupBg] = ImVec4(0.09f, 0.10f, 0.13f, 1.f);
}

void draw_frame(Panel& panel, render::GlRasteriser& raster, int fb_w, int fb_h, int panel_width) {
  panel.draw({0, 0}, {float(panel_width), float(fb_h)});
  ImGui::Render();
  // The column first (the rasteriser clears the framebuffer), the panel over it.
  panel.draw_column(raster, fb_w, fb_h, panel_width, 0, fb_w - panel_width, fb_h);
  glViewport(0, 0, fb_w, fb_h);
  ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
}

// ---------------------------------------------------------------- settings → scene

bool PanelSettings::same_column(const PanelSettings& o) const {
  PanelSettings a = *this, b = o;
  a.colouring = b.colouring = 0;
  a.steps_per_frame = b.steps_per_frame = 0;
  return a == b;
}

Scene scene_from_settings(const PanelSettings& p) {
  Scene s;
  const ColumnType& type = type_of(p.column_type);
  s.column.dimension = type.dimension;
  s.column.grains = p.height;
  s.column.width = p.width;
  s.column.breadth = p.breadth;
  s.column.stacking = p.stacking == 1 ? Stacking::Hcp : Stacking::Fcc;
  s.physics.n = p.n;
  s.physics.a = p.a;
  s.impulse.velocity = p.v_impact;
  s.integrator.method = p.method == 1 ? Method::Gear3 : Method::Verlet;
  if (p.dt != 0) s.integrator.dt = p.dt;  // negative values go through so the parser names them
  // The run ends near the bottom; the fit covers what an interactive run travels.
  s.run.until_depth_auto = true;
  s.analysis.fit_from = std::clamp(0.02 * p.height, 2.0, 100.0);
  s.analysis.fit_to = std::max(std::floor(kAutoUntilDepthFraction * p.height), 2 * s.analysis.fit_from);
  s.render.colour = kColourings[p.colouring].mode;
  if (type.defects == ColumnDefects::Voids) s.defects.void_fraction = p.void_percent / 100.0;
  if (type.defects == ColumnDefects::Masses) {
    s.defects.mass_fraction = p.defect_percent / 100.0;
    s.defects.mass_ratio = p.mass_ratio;
  }
  // Through TOML and the scene parser: the panel accepts exactly what a scene file would.
  Scene parsed = parse_scene(scene_to_toml(s), "panel");
  // An interactive panel also keeps the column to a size it can build in a moment
  // (the parser allows W = 4096 by H = 2 000 000, far beyond the machine's memory).
  const double grains = double(parsed.column.grains) * column_kind(parsed.column.dimension).grains_per_layer(parsed.column);
  if (grains > kMaxPanelGrains)
    throw SceneError(fmt::format("panel: key 'column.grains': W x H = {:.0f} grains; the panel builds at most {:.0f} "
                                 "(`grainpulse run` takes bigger columns)",
                                 grains, kMaxPanelGrains));
  return parsed;
}

std::string column_type_of(const Simulation& sim) {
  const Scene& s = sim.scene();
  const auto& present = sim.model().present;
  const bool voids = s.defects.void_fraction > 0 || s.defects.void_every_rows > 0 ||
                     std::count(present.begin(), present.end(), 0) > 0;
  const ColumnDefects defects = voids                                                          ? ColumnDefects::Voids
                                : s.defects.mass_fraction > 0 && s.defects.mass_ratio != 1.0 ? ColumnDefects::Masses
                                                                                               : ColumnDefects::None;
  for (const ColumnType& t : kColumnTypeTable)
    if (t.dimension == sim.model().dimension && t.defects == defects) return t.label;
  // A kind the panel does not list with these defects (a 1D column has no voids): its pristine entry.
  for (const ColumnType& t : kColumnTypeTable)
    if (t.dimension == sim.model().dimension) return t.label;
  return "?";
}

// ---------------------------------------------------------------- panel

struct Panel::ColumnCache {
  const Simulation* sim = nullptr;
  std::int64_t step = -1;
  ColumnSnapshot snap;
  render::DrawList list;
};

Panel::Panel() : column_(std::make_unique<ColumnCache>()) { validate(); }
Panel::~Panel() = default;

const std::string& Panel::error() const { return !scene_error_.empty() ? scene_error_ : run_error_; }

std::string Panel::status() const {
  if (!sim_) return "none";
  switch (sim_->status()) {
    case RunStatus::Completed: return "completed";
    case RunStatus::Failed: return "failed";
    case RunStatus::Interrupted: return "paused";
    case RunStatus::Running: return running_ ? "running" : "paused";
  }
  return "?";
}

void Panel::validate() {
  if (validated_once_ && settings_ == validated_) return;
  validated_ = settings_;
  validated_once_ = true;
  try {
    scene_ = scene_from_settings(settings_);
    scene_error_.clear();
  } catch (const SceneError& e) {
    scene_.reset();
    scene_error_ = e.what();
  }
}

bool Panel::build() {
  validate();
  running_ = false;
  if (!scene_) return false;  // the validation message already says why
  try {
    sim_.reset();
    sim_ = std::make_unique<Simulation>(*scene_);
    built_ = settings_;
    run_error_.clear();
  } catch (const std::exception& e) {
    sim_.reset();
    run_error_ = std::string("refused: ") + e.what();
    return false;
  }
  c0_curve_.clear();
  const double zmax = std::max(2, sim_->model().rows - 1);
  for (int k = 0; k <= 48; ++k) {
    const double z = std::pow(zmax, k / 48.0);
    c0_curve_.push_back({z, sim_->c0_at_depth(z)});
  }
  observed_step_ = -1;
  refresh_observables();
  return true;
}

void Panel::advance(std::int64_t steps) {
  if (!sim_ || sim_->finished()) return;
  try {
    sim_->advance(steps);
  } catch (const std::exception& e) {
    run_error_ = std::string("run failed: ") + e.what();
    running_ = false;
  }
  if (sim_->finished()) running_ = false;
  refresh_observables();
}

void Panel::refresh_observables() {
  if (!sim_ || sim_->state().step == observed_step_) return;
  observed_step_ = sim_->state().step;
  profile_ = sim_->speed_profile();
  try {
    fit_ = sim_->fit();
  } catch (const std::exception&) {
    fit_ = {};
  }
}

void Panel::on_run() {
  validate();
  if (!scene_) return;  // refused: the red message names the key
  if (!sim_ || !built_.same_column(settings_) || sim_->finished()) {
    if (!build()) return;
  }
  running_ = true;
}

void Panel::on_step() {
  validate();
  if (!scene_) return;
  if (!sim_ || !built_.same_column(settings_)) {
    if (!build()) return;
  }
  running_ = false;
  advance(settings_.steps_per_frame);
}

void Panel::on_reset() {
  validate();
  if (!scene_) {
    sim_.reset();
    running_ = false;
    return;
  }
  build();
}

void Panel::tick() {
  if (running_ && sim_) advance(settings_.steps_per_frame);
}

// ---------------------------------------------------------------- widgets

namespace {

// Label on the left, widget filling the rest of the row. The widget's ImGui id
// is "##label", so the visible label is the one the registry knows it by.
void row_label(const char* label, bool enabled) {
  ImGui::AlignTextToFramePadding();
  if (!enabled) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextUnformatted(label);
  if (!enabled) ImGui::PopStyleColor();
  ImGui::SameLine(kLabelWidth);
  ImGui::SetNextItemWidth(-FLT_MIN);
}

std::string hidden_id(const char* label) { return std::string("##") + label; }

}  // namespace

void Panel::draw_controls() {
  auto& reg = widgets_;
  auto combo = [&](const char* label, int& index, const char* const* items, int count, bool enabled) {
    row_label(label, enabled);
    // The combo's frame, measured before BeginCombo: once its popup is open,
    // the "last item" belongs to the popup window.
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const ImVec2 q{p.x + ImGui::CalcItemWidth(), p.y + ImGui::GetFrameHeight()};
    ImGui::BeginDisabled(!enabled);
    if (ImGui::BeginCombo(hidden_id(label).c_str(), items[index])) {
      for (int i = 0; i < count; ++i) {
        if (ImGui::Selectable(items[i], i == index)) index = i;
        reg.record_item(label, items[i]);
        if (i == index) ImGui::SetItemDefaultFocus();
      }
      ImGui::EndCombo();
    }
    ImGui::EndDisabled();
    reg.record_rect(label, WidgetKind::Combo, p, q, enabled);
  };
  auto slider = [&](const char* label, double& v, double lo, double hi, const char* format, bool log, bool enabled) {
    row_label(label, enabled);
    ImGui::BeginDisabled(!enabled);
    // No AlwaysClamp: ctrl+click text entry may go out of range, and the scene parser judges it.
    ImGui::SliderScalar(hidden_id(label).c_str(), ImGuiDataType_Double, &v, &lo, &hi, format,
                        log ? ImGuiSliderFlags_Logarithmic : 0);
    reg.record(label, WidgetKind::Slider, enabled);
    ImGui::EndDisabled();
  };
  auto input_int = [&](const char* label, int& v, bool enabled) {
    row_label(label, enabled);
    ImGui::BeginDisabled(!enabled);
    ImGui::InputInt(hidden_id(label).c_str(), &v, 0, 0);
    reg.record(label, WidgetKind::Input, enabled);
    ImGui::EndDisabled();
  };

  PanelSettings& s = settings_;
  ImGui::TextColored(kDim, "Column");
  combo("Column type", s.column_type, kColumnTypes, IM_ARRAYSIZE(kColumnTypes), true);
  const ColumnType& type = type_of(s.column_type);
  input_int("W", s.width, type.dimension >= 2);
  input_int("B", s.breadth, type.dimension == 3);
  combo("stacking", s.stacking, kStackings, IM_ARRAYSIZE(kStackings), type.dimension == 3);
  input_int("H", s.height, true);
  ImGui::TextColored(kDim, "Contact law  V = a d^n");
  slider("n", s.n, 2.0, 6.0, "%.3g", false, true);
  slider("a", s.a, 1e2, 1e7, "%.3g", true, true);
  ImGui::TextColored(kDim, "Impulse (top row, downward)");
  slider("v_impact", s.v_impact, 1e-4, 2.0, "%.4g", true, true);
  ImGui::TextColored(kDim, "Defects");
  slider("void fraction", s.void_percent, 0.0, 12.5, "%.2f %%", false, type.defects == ColumnDefects::Voids);
  slider("mass ratio", s.mass_ratio, 0.1, 10.0, "%.3g", true, type.defects == ColumnDefects::Masses);
  slider("defect fraction", s.defect_percent, 0.0, 100.0, "%.1f %%", false, type.defects == ColumnDefects::Masses);
  ImGui::TextColored(kDim, "Integration and view");
  combo("integrator", s.method, kMethods, IM_ARRAYSIZE(kMethods), true);
  {
    row_label("dt", true);
    ImGui::InputDouble("##dt", &s.dt, 0, 0, s.dt == 0 ? "auto" : "%.4g");
    reg.record("dt", WidgetKind::Input);
  }
  combo("colouring", s.colouring, kColouringLabels.data(), int(kColouringLabels.size()), true);
  {
    row_label("steps/frame", true);
    ImGui::SliderInt("##steps/frame", &s.steps_per_frame, 1, 2000, "%d", ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    reg.record("steps/frame", WidgetKind::Slider);
  }
  validate();  // after this frame's edits, so the message below is current

  ImGui::Spacing();
  const float bw = (ImGui::GetContentRegionAvail().x - 3 * ImGui::GetStyle().ItemSpacing.x) / 4;
  const char* buttons[] = {"Run", "Pause", "Step", "Reset"};
  for (int i = 0; i < 4; ++i) {
    if (i) ImGui::SameLine();
    const bool pressed = ImGui::Button(buttons[i], {bw, 0});
    reg.record(buttons[i], WidgetKind::Button);
    if (!pressed) continue;
    if (i == 0) on_run();
    if (i == 1) running_ = false;
    if (i == 2) on_step();
    if (i == 3) on_reset();
  }

  const std::string& err = error();
  if (!err.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kRed);
    ImGui::TextWrapped("%s", err.c_str());
    ImGui::PopStyleColor();
  } else {
    ImGui::TextDisabled("scene ok");
  }
  reg.record("error", WidgetKind::Readout);

  // What the core built from the scene (the grains removed or replaced, and the
  // relaxation), so the user sees the column the numbers belong to.
  if (sim_ && sim_->defects().any) {
    const DefectReport& d = sim_->defects();
    ImGui::TextDisabled("built: %d voids (%.2f %%), %d mass defects, mean mass %.4f", d.voids, 100 * d.void_fraction,
                        d.mass_defects, d.mean_mass);
    if (d.relaxed && (d.relaxation.void_closed || d.relaxation.reorganised))
      ImGui::TextColored(kAmber, "relaxation: %s", d.relaxation.void_closed ? "a void closed" : "the column reorganised");
  }
}

void Panel::draw_readouts() {
  ImGui::Separator();
  ImGui::TextColored(kDim, "Simulation  (%s)", status().c_str());
  const char* labels[] = {"time", "front depth", "c", "c/c0", "energy error"};
  if (ImGui::BeginTable("readouts", 4)) {
    const float label_w = ImGui::CalcTextSize("energy error ").x;
    ImGui::TableSetupColumn("l1", ImGuiTableColumnFlags_WidthFixed, label_w);
    ImGui::TableSetupColumn("v1", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("l2", ImGuiTableColumnFlags_WidthFixed, label_w);
    ImGui::TableSetupColumn("v2", ImGuiTableColumnFlags_WidthStretch);
    for (int i = 0; i < 5; ++i) {
      if (i % 2 == 0) ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextColored(kDim, "%s", labels[i]);
      ImGui::TableNextColumn();
      auto r = readout(labels[i]);
      ImGui::TextUnformatted(sim_ && r ? r->text.c_str() : "-");
      widgets_.record(labels[i], WidgetKind::Readout);
    }
    ImGui::EndTable();
  }
}

// A small log–log plot of c(z): the analytic long-wave c0(z), the measured
// local speed, and a line of the predicted slope [1 − 1/(n−1)]/2 through the
// deepest measurement. ImGui's PlotLines is linear, so this is drawn by hand.
void Panel::draw_plot(ImVec2 size) {
  ImGui::InvisibleButton("##c(z)", size);
  widgets_.record("c(z)", WidgetKind::Plot);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p0 = ImGui::GetItemRectMin(), p1 = ImGui::GetItemRectMax();
  const ImU32 bg = IM_COL32(16, 18, 24, 255), axis = IM_COL32(120, 126, 140, 255), grid = IM_COL32(44, 48, 60, 255);
  const ImU32 text = IM_COL32(190, 196, 210, 255);
  const ImU32 col_c0 = IM_COL32(150, 155, 170, 255), col_c = IM_COL32(255, 150, 60, 255), col_pred = IM_COL32(90, 200, 255, 255);
  dl->AddRectFilled(p0, p1, bg);
  const float fh = ImGui::GetFontSize();
  const ImVec2 a0{p0.x + 4 + 3.2f * fh, p0.y + fh + 6}, a1{p1.x - 8, p1.y - fh - 8};
  dl->AddText({p0.x + 4, p0.y + 3}, text, "c(z), log-log");
  if (!sim_ || c0_curve_.empty() || a1.x <= a0.x + 10 || a1.y <= a0.y + 10) {
    dl->AddText({a0.x + 8, 0.5f * (a0.y + a1.y)}, axis, "press Run to measure c(z)");
    return;
  }

  // Ranges, in log10, rounded out to whole decades.
  double zmin = c0_curve_.front().first, zmax = c0_curve_.back().first;
  double cmin = DBL_MAX, cmax = 0;
  for (auto& [z, c] : c0_curve_)
    if (c > 0) cmin = std::min(cmin, c), cmax = std::max(cmax, c);
  for (auto& p : profile_)
    if (p.c > 0) cmin = std::min(cmin, p.c), cmax = std::max(cmax, p.c);
  const double lx0 = std::floor(std::log10(zmin)), lx1 = std::max(lx0 + 1, std::ceil(std::log10(zmax)));
  const double ly0 = std::floor(std::log10(cmin)), ly1 = std::max(ly0 + 1, std::ceil(std::log10(cmax)));
  auto X = [&](double z) { return float(a0.x + (std::log10(z) - lx0) / (lx1 - lx0) * (a1.x - a0.x)); };
  auto Y = [&](double c) { return float(a1.y - (std::log10(c) - ly0) / (ly1 - ly0) * (a1.y - a0.y)); };
  auto tick_label = [](double v) {
    if (v >= 1e3 || v < 1e-2) return fmt::format("1e{}", int(std::lround(std::log10(v))));
    return fmt::format("{:g}", v);
  };

  // Axis ticks: every 1..9 × 10^k, labelled at 1 (and 2, 5 when a single decade is shown).
  for (int k = int(lx0); k <= int(lx1); ++k)
    for (int m = 1; m <= 9; ++m) {
      const double v = m * std::pow(10.0, k), l = std::log10(v);
      if (l > lx1 + 1e-9) break;
      const float x = X(v);
      const bool major = m == 1;
      if (major) dl->AddLine({x, a0.y}, {x, a1.y}, grid);
      dl->AddLine({x, a1.y}, {x, a1.y + (major ? 5.f : 3.f)}, axis);
      if (major || (lx1 - lx0 <= 1 && (m == 2 || m == 5))) {
        const std::string t = tick_label(v);
        const float w = ImGui::CalcTextSize(t.c_str()).x;
        dl->AddText({x - 0.5f * w, a1.y + 5}, text, t.c_str());
      }
    }
  for (int k = int(ly0); k <= int(ly1); ++k)
    for (int m = 1; m <= 9; ++m) {
      const double v = m * std::pow(10.0, k), l = std::log10(v);
      if (l > ly1 + 1e-9) break;
      const float y = Y(v);
      const bool major = m == 1;
      if (major) dl->AddLine({a0.x, y}, {a1.x, y}, grid);
      dl->AddLine({a0.x - (major ? 5.f : 3.f), y}, {a0.x, y}, axis);
      if (major || (ly1 - ly0 <= 1 && (m == 2 || m == 5))) {
        const std::string t = tick_label(v);
        const float w = ImGui::CalcTextSize(t.c_str()).x;
        dl->AddText({a0.x - 7 - w, y - 0.5f * fh}, text, t.c_str());
      }
    }
  dl->AddRect(a0, a1, axis);
  {
    const char* xl = "depth z";
    dl->AddText({a1.x - ImGui::CalcTextSize(xl).x - 2, a1.y - fh - 2}, axis, xl);
  }

  dl->PushClipRect(a0, a1, true);
  std::vector<ImVec2> pts;
  for (auto& [z, c] : c0_curve_)
    if (c > 0) pts.push_back({X(z), Y(c)});
  dl->AddPolyline(pts.data(), int(pts.size()), col_c0, 0, 1.0f);
  pts.clear();
  for (auto& p : profile_)
    if (p.c > 0) pts.push_back({X(p.depth), Y(p.c)});
  if (pts.size() > 1) dl->AddPolyline(pts.data(), int(pts.size()), col_c, 0, 2.0f);
  for (auto& q : pts) dl->AddCircleFilled(q, 2.5f, col_c);
  // Predicted slope, dashed, through the deepest measured point (or c0 at the front before any).
  const double slope = sim_->predicted_slope();
  double za = sim_->front_depth(), ca = sim_->c0_at_depth(std::max(1.0, za));
  if (!profile_.empty()) za = profile_.back().depth, ca = profile_.back().c;
  if (za >= 1 && ca > 0) {
    const int dashes = 24;
    for (int i = 0; i < dashes; i += 2) {
      const double l_a = lx0 + (lx1 - lx0) * i / dashes, l_b = lx0 + (lx1 - lx0) * (i + 1) / dashes;
      const double z1 = std::pow(10.0, l_a), z2 = std::pow(10.0, l_b);
      dl->AddLine({X(z1), Y(ca * std::pow(z1 / za, slope))}, {X(z2), Y(ca * std::pow(z2 / za, slope))}, col_pred, 1.5f);
    }
  }
  dl->PopClipRect();

  // Legend.
  float ly = a0.y + 3;
  auto legend = [&](ImU32 col, const std::string& t) {
    dl->AddLine({a0.x + 6, ly + 0.5f * fh}, {a0.x + 20, ly + 0.5f * fh}, col, 2.0f);
    dl->AddText({a0.x + 24, ly}, text, t.c_str());
    ly += fh + 1;
  };
  legend(col_c, "measured c");
  legend(col_c0, "c0 (long wave)");
  legend(col_pred, fmt::format("slope {:.3g} predicted", slope));
  ImGui::Text("fit slope %s over %d points (predicted %.3g)",
              fit_.points >= 2 ? fmt::format("{:.3f} +- {:.3f}", fit_.slope, fit_.slope_err).c_str() : "n/a", fit_.points,
              slope);
}

void Panel::draw(ImVec2 pos, ImVec2 size) {
  widgets_.begin_frame();
  ImGui::SetNextWindowPos(pos);
  ImGui::SetNextWindowSize(size);
  ImGui::Begin("grainpulse explorer", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
  draw_controls();
  draw_readouts();
  const float footer = ImGui::GetTextLineHeightWithSpacing() * 2;
  draw_plot({ImGui::GetContentRegionAvail().x, std::max(120.0f, ImGui::GetContentRegionAvail().y - footer)});
  if (fps_ > 0)
    ImGui::TextDisabled("%.0f frames/s, %d steps/frame", fps_, settings_.steps_per_frame);
  ImGui::End();
}

// ---------------------------------------------------------------- readouts for `expect`

const std::vector<std::string>& Panel::readout_labels() {
  static const std::vector<std::string> labels = {
      "time", "front depth", "c", "c/c0", "energy error", "column type", "grains", "W", "H", "void fraction", "voids",
      "B", "stacking", "dimension", "mass ratio", "defect fraction", "mass defects", "mean mass", "n", "a", "v_impact", "integrator", "dt", "steps", "status", "error"};
  return labels;
}

std::optional<Readout> Panel::readout(const std::string& label) const {
  auto num = [](double x, const std::string& unit = "") { return Readout{true, x, number_text(x, unit.c_str())}; };
  auto txt = [](const std::string& t) { return Readout{false, 0, t}; };
  if (label == "error") return txt(error());
  if (label == "status") return txt(status());
  const auto& all = readout_labels();
  if (std::find(all.begin(), all.end(), label) == all.end()) return std::nullopt;
  if (!sim_) return txt("n/a (no simulation: press Run)");

  const Simulation& sim = *sim_;
  const Scene& sc = sim.scene();
  const ColumnModel& m = sim.model();
  if (label == "time") return num(sim.state().time);
  if (label == "front depth") return num(sim.front_depth());
  // c and c/c0 as the frame header shows them: one reading, c0 at the depth c is read at.
  if (label == "c") return num(sim.front_reading().c);
  if (label == "c/c0") {
    const FrontReading r = sim.front_reading();
    const double c0 = r.speed_depth > 0 ? sim.c0_at_depth(r.speed_depth) : 0.0;
    return num(r.c > 0 && c0 > 0 ? r.c / c0 : std::nan(""));
  }
  if (label == "energy error") {
    Readout r = num(sim.stats().energy_drift_final);
    r.text = fmt::format("{:.2e}", r.number);
    return r;
  }
  if (label == "column type") return txt(column_type_of(sim));
  if (label == "grains") return num(double(std::count(m.present.begin(), m.present.end(), 1)));
  if (label == "voids") return num(double(std::count(m.present.begin(), m.present.end(), 0)));
  if (label == "W") return num(m.width);
  if (label == "B") return num(m.breadth);
  if (label == "stacking") return txt(m.dimension == 3 ? kStackings[sc.column.stacking == Stacking::Hcp ? 1 : 0] : "");
  if (label == "dimension") return num(m.dimension);
  if (label == "H") return num(m.rows);
  if (label == "void fraction") return num(100.0 * sc.defects.void_fraction, " %");
  if (label == "mass ratio") return num(sc.defects.mass_ratio);
  if (label == "defect fraction") return num(100.0 * sc.defects.mass_fraction, " %");
  if (label == "mass defects") return num(double(sim.defects().mass_defects));
  if (label == "mean mass") return num(sim.defects().any ? sim.defects().mean_mass : sc.physics.mass);
  if (label == "n") return num(sc.physics.n);
  if (label == "a") return num(sc.physics.a);
  if (label == "v_impact") return num(sc.impulse.velocity);
  if (label == "integrator") return txt(method_name(sc.integrator.method));
  if (label == "dt") return num(sim.time_step().dt);
  if (label == "steps") return num(double(sim.state().step));
  return std::nullopt;
}

std::optional<double> Panel::widget_number(const std::string& label) const {
  const PanelSettings& s = settings_;
  if (label == "W") return s.width;
  if (label == "B") return s.breadth;
  if (label == "H") return s.height;
  if (label == "n") return s.n;
  if (label == "a") return s.a;
  if (label == "v_impact") return s.v_impact;
  if (label == "void fraction") return s.void_percent;
  if (label == "mass ratio") return s.mass_ratio;
  if (label == "defect fraction") return s.defect_percent;
  if (label == "dt") return s.dt;
  if (label == "steps/frame") return s.steps_per_frame;
  return std::nullopt;
}

std::optional<std::string> Panel::widget_choice(const std::string& label) const {
  if (label == "Column type") return kColumnTypes[settings_.column_type];
  if (label == "integrator") return kMethods[settings_.method];
  if (label == "stacking") return kStackings[settings_.stacking];
  if (label == "colouring") return kColourings[settings_.colouring].panel_label;
  return std::nullopt;
}

// ---------------------------------------------------------------- column picture

namespace {

void shift(render::Vec2& v, float dx, float dy) { v.x += dx, v.y += dy; }
void shift(render::Rect& r, float dx, float dy) {
  if (r.empty()) return;  // an empty clip means "no clipping": keep it empty
  r.x0 += dx, r.x1 += dx, r.y0 += dy, r.y1 += dy;
}
void shift(render::DrawLayer& L, float dx, float dy) {
  shift(L.clip, dx, dy);
  for (auto& r : L.rects) shift(r.rect, dx, dy);
  for (auto& d : L.disks) shift(d.centre, dx, dy);
  for (auto& s : L.segments) shift(s.a, dx, dy), shift(s.b, dx, dy);
  for (auto& t : L.texts) shift(t.pos, dx, dy);
}

}  // namespace

void Panel::draw_column(render::GlRasteriser& raster, int fb_w, int fb_h, int x, int y, int w, int h) {
  ColumnCache& cc = *column_;
  render::DrawList& list = cc.list;
  if (sim_) {
    if (cc.sim != sim_.get() || cc.step != sim_->state().step) {
      cc.snap = sim_->snapshot();
      cc.sim = sim_.get();
      cc.step = sim_->state().step;
    }
    render::ViewOptions opt;
    opt.width = w;
    opt.height = h;
    opt.colouring = kColourings[settings_.colouring].mode;
    opt.window_rows = sim_->model().dimension == 1 ? 120 : 48;
    opt.title = "grainpulse explorer: " + column_type_of(*sim_);
    render::build_draw_list(cc.snap, opt, list);
    // The renderer lays the picture out in its own w × h frame; move it beside the panel.
    shift(list.column, float(x), float(y));
    shift(list.detail, float(x), float(y));
    shift(list.overview, float(x), float(y));
    shift(list.overlay, float(x), float(y));
    shift(list.colour_bar.rect, float(x), float(y));
  } else {
    cc.sim = nullptr;
    list.clear();
    list.background = {12, 13, 18, 255};
    render::TextItem t;
    t.pos = {float(x + w / 2), float(y + h / 2)};
    t.text = "no column yet: press Run";
    t.colour = {140, 146, 162, 255};
    t.scale = 2;
    t.align = render::Align::Centre;
    list.overlay.texts.push_back(t);
  }
  list.width = fb_w;
  list.height = fb_h;
  raster.draw(list);
}

}  // namespace gp::ui
