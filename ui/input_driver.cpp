#include "input_driver.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "scene/text.hpp"

namespace gp::ui {

const char* widget_kind_name(WidgetKind k) {
  switch (k) {
    case WidgetKind::Button: return "button";
    case WidgetKind::Combo: return "combo";
    case WidgetKind::ComboItem: return "combo item";
    case WidgetKind::Slider: return "slider";
    case WidgetKind::Input: return "input field";
    case WidgetKind::Readout: return "readout";
    case WidgetKind::Plot: return "plot";
  }
  return "?";
}

// ---------------------------------------------------------------- registry

void WidgetRegistry::begin_frame() {
  widgets_.clear();
  items_.clear();
}

void WidgetRegistry::record(const std::string& label, WidgetKind kind, bool enabled) {
  WidgetRect r;
  r.min = ImGui::GetItemRectMin();
  r.max = ImGui::GetItemRectMax();
  r.kind = kind;
  r.enabled = enabled;
  r.visible = ImGui::IsItemVisible();
  widgets_[label] = r;
}

void WidgetRegistry::record_rect(const std::string& label, WidgetKind kind, ImVec2 min, ImVec2 max, bool enabled) {
  WidgetRect r;
  r.min = min;
  r.max = max;
  r.kind = kind;
  r.enabled = enabled;
  r.visible = ImGui::IsRectVisible(min, max);
  widgets_[label] = r;
}

void WidgetRegistry::record_item(const std::string& combo, const std::string& item) {
  WidgetRect r;
  r.min = ImGui::GetItemRectMin();
  r.max = ImGui::GetItemRectMax();
  r.kind = WidgetKind::ComboItem;
  r.visible = ImGui::IsItemVisible();
  items_[combo][item] = r;
}

const WidgetRect* WidgetRegistry::find(const std::string& label) const {
  auto it = widgets_.find(label);
  return it == widgets_.end() ? nullptr : &it->second;
}

const WidgetRect* WidgetRegistry::find_item(const std::string& combo, const std::string& item) const {
  auto c = items_.find(combo);
  if (c == items_.end()) return nullptr;
  auto it = c->second.find(item);
  return it == c->second.end() ? nullptr : &it->second;
}

std::vector<std::string> WidgetRegistry::labels() const {
  std::vector<std::string> out;
  for (auto& [k, v] : widgets_) out.push_back(k);
  return out;
}

std::vector<std::string> WidgetRegistry::items(const std::string& combo) const {
  std::vector<std::string> out;
  auto c = items_.find(combo);
  if (c != items_.end())
    for (auto& [k, v] : c->second) out.push_back(k);
  return out;
}

// ---------------------------------------------------------------- helpers

namespace {
std::string quoted_list(const std::vector<std::string>& xs) {
  std::string out;
  for (auto& x : xs) out += (out.empty() ? "" : ", ") + ("\"" + x + "\"");
  return out;
}
}  // namespace

std::string nearest_label(const std::string& wanted, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (auto& c : candidates) {
    std::size_t d = edit_distance(wanted, c);
    if (d < best_d) best_d = d, best = c;
  }
  return (best_d != std::string::npos && best_d <= std::max<std::size_t>(2, wanted.size() / 3)) ? best : "";
}

// ---------------------------------------------------------------- driver

void InputDriver::install_key_map(ImGuiIO& io) {
  // Identity map: KeysDown[ImGuiKey_X] is the key ImGui knows as ImGuiKey_X.
  for (int k = 0; k < ImGuiKey_COUNT; ++k) io.KeyMap[k] = k;
}

void InputDriver::fail(const std::string& why) {
  if (error_.empty()) error_ = why;
  steps_.clear();
  frames_.clear();
}

const WidgetRect* InputDriver::lookup(const WidgetRegistry& reg, const std::string& label, std::string& err) const {
  const WidgetRect* w = reg.find(label);
  if (!w) {
    auto labels = reg.labels();
    std::string near = nearest_label(label, labels);
    err = near.empty() ? fmt::format("unknown widget \"{}\" (the panel has {})", label, quoted_list(labels))
                       : fmt::format("unknown widget \"{}\" (did you mean \"{}\"?)", label, near);
    return nullptr;
  }
  if (!w->enabled) {
    err = fmt::format("widget \"{}\" is disabled for the current column type", label);
    return nullptr;
  }
  if (!w->visible) {
    err = fmt::format("widget \"{}\" is scrolled out of the panel", label);
    return nullptr;
  }
  return w;
}

// Move (hover is computed from the previous frame's position), press, release, settle.
void InputDriver::queue_click(ImVec2 at, bool ctrl) {
  FrameInput f;
  f.mouse = at;
  f.ctrl = ctrl;
  frames_.push_back(f);  // hover
  f.left = true;
  frames_.push_back(f);  // press (ImGui sees MouseClicked; ctrl+click = text entry on sliders)
  f.left = false;
  f.ctrl = false;
  frames_.push_back(f);  // release (buttons and combos fire on release)
  frames_.push_back(f);  // settle: the widget reacts to the click
}

void InputDriver::idle(int n) {
  FrameInput f;
  f.mouse = mouse_;
  for (int i = 0; i < n; ++i) frames_.push_back(f);
}

void InputDriver::click(const std::string& label) {
  steps_.push_back({[this, label](const WidgetRegistry& reg) -> Outcome {
    std::string err;
    const WidgetRect* w = lookup(reg, label, err);
    if (!w) return {true, err};
    if (w->kind != WidgetKind::Button && w->kind != WidgetKind::Combo)
      return {true, fmt::format("\"{}\" is a {}, not something to click (use set/select)", label, widget_kind_name(w->kind))};
    queue_click(w->centre(), false);
    return {};
  }});
}

void InputDriver::select(const std::string& combo, const std::string& item) {
  // 1: open the combo.
  steps_.push_back({[this, combo](const WidgetRegistry& reg) -> Outcome {
    std::string err;
    const WidgetRect* w = lookup(reg, combo, err);
    if (!w) return {true, err};
    if (w->kind != WidgetKind::Combo)
      return {true, fmt::format("\"{}\" is a {}, not a combo (select works on combos)", combo, widget_kind_name(w->kind))};
    queue_click(w->centre(), false);
    idle(1);  // a popup is laid out (hidden) for one frame before its items have their final place
    return {};
  }});
  // 2: click the entry inside the open popup (waits a few frames for it to appear).
  steps_.push_back({[this, combo, item](const WidgetRegistry& reg) -> Outcome {
    const WidgetRect* w = reg.find_item(combo, item);
    if (!w) {
      auto items = reg.items(combo);
      if (items.empty()) return {false, fmt::format("the combo \"{}\" did not open", combo)};
      return {true, fmt::format("the combo \"{}\" has no item \"{}\" (it has {})", combo, item, quoted_list(items))};
    }
    if (!w->visible) return {false, fmt::format("the item \"{}\" of \"{}\" stayed out of view", item, combo)};
    queue_click(w->centre(), false);
    return {};
  }, 5});
  // 3: the popup must be gone and the choice shown.
  steps_.push_back({[combo](const WidgetRegistry& reg) -> Outcome {
    if (!reg.items(combo).empty()) return {false, fmt::format("the combo \"{}\" stayed open", combo)};
    return {};
  }, 3});
}

void InputDriver::set(const std::string& label, const std::string& text) {
  steps_.push_back({[this, label, text](const WidgetRegistry& reg) -> Outcome {
    std::string err;
    const WidgetRect* w = lookup(reg, label, err);
    if (!w) return {true, err};
    if (w->kind != WidgetKind::Slider && w->kind != WidgetKind::Input)
      return {true, fmt::format("\"{}\" is a {}; set works on sliders and input fields", label, widget_kind_name(w->kind))};
    // Sliders turn into a text field on ctrl+click; input fields take focus on a click.
    queue_click(w->centre(), w->kind == WidgetKind::Slider);
    FrameInput f;
    f.mouse = w->centre();
    f.ctrl = true;
    f.key = ImGuiKey_A;  // ctrl+A: select what is there, so typing replaces it
    frames_.push_back(f);
    f.ctrl = false;
    f.key = -1;
    frames_.push_back(f);  // release ctrl before typing (ImGui drops characters typed with ctrl held)
    f.chars = text;
    frames_.push_back(f);
    f.chars.clear();
    f.key = ImGuiKey_Enter;  // commit and leave text entry
    frames_.push_back(f);
    f.key = -1;
    frames_.push_back(f);
    frames_.push_back(f);
    return {};
  }});
}

void InputDriver::feed(ImGuiIO& io, const WidgetRegistry& reg) {
  // Run steps until one queues input (or waits, or fails).
  while (frames_.empty() && !steps_.empty()) {
    Step& s = steps_.front();
    Outcome o = s.run(reg);
    if (!o.done) {
      if (s.retries-- > 0) {
        idle(1);
        break;
      }
      fail(o.error);
      break;
    }
    if (!o.error.empty()) {
      fail(o.error);
      break;
    }
    steps_.pop_front();
  }

  // Release the key pressed last frame.
  if (last_key_index_ >= 0) io.KeysDown[last_key_index_] = false;
  last_key_index_ = -1;

  if (frames_.empty()) {
    if (mouse_.x >= 0) io.MousePos = mouse_;
    io.MouseDown[0] = false;
    io.KeyCtrl = false;
    return;
  }
  FrameInput f = frames_.front();
  frames_.pop_front();
  mouse_ = f.mouse;
  io.MousePos = f.mouse;
  io.MouseDown[0] = f.left;
  io.KeyCtrl = f.ctrl;
  if (f.key >= 0) {
    const int idx = io.KeyMap[f.key];
    if (idx >= 0 && idx < int(IM_ARRAYSIZE(io.KeysDown))) {
      io.KeysDown[idx] = true;
      last_key_index_ = idx;
    }
  }
  for (char ch : f.chars) io.AddInputCharacter(static_cast<unsigned char>(ch));
}

}  // namespace gp::ui
