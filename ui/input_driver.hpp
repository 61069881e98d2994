// Scripted input that goes through ImGui's real input path.
//
// The panel records every widget's rectangle by its visible label while it is
// drawn (WidgetRegistry). A script action ("click \"Run\"") becomes a few
// frames of synthetic mouse/keyboard state — move there, press, release, type,
// Enter — that the driver writes into ImGuiIO before each NewFrame, exactly
// where a platform backend would. Nothing writes the panel's variables behind
// its back, so a widget that ignores clicks (disabled, clipped, wrong kind)
// makes the script fail the way it would fail a person.
//
// ImGui 1.86 has no input-event queue (io.AddMousePosEvent/AddKeyEvent came
// in 1.87): input is per-frame state (io.MousePos, io.MouseDown[], io.KeyCtrl,
// io.KeysDown[] through io.KeyMap[]) plus io.AddInputCharacter(). That is why
// each click is spread over several frames: ImGui sees a press as a change of
// MouseDown between two NewFrame()s.
#pragma once

#include <deque>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <imgui.h>

namespace gp::ui {

enum class WidgetKind { Button, Combo, ComboItem, Slider, Input, Readout, Plot };
const char* widget_kind_name(WidgetKind k);

struct WidgetRect {
  ImVec2 min, max;
  WidgetKind kind = WidgetKind::Button;
  bool enabled = true;
  bool visible = true;  // not clipped away (scrolled out of the panel)
  ImVec2 centre() const { return {0.5f * (min.x + max.x), 0.5f * (min.y + max.y)}; }
};

// Labels → rectangles of the last drawn frame. The panel calls begin_frame()
// before drawing and record() right after each widget.
class WidgetRegistry {
 public:
  void begin_frame();
  // Records the last submitted item (ImGui::GetItemRectMin/Max) under `label`.
  void record(const std::string& label, WidgetKind kind, bool enabled = true);
  // Records an explicit rectangle (for widgets whose "last item" is not theirs, e.g. an open combo).
  void record_rect(const std::string& label, WidgetKind kind, ImVec2 min, ImVec2 max, bool enabled = true);
  // Records the last submitted item as an entry of the combo `combo` (popup open).
  void record_item(const std::string& combo, const std::string& item);

  const WidgetRect* find(const std::string& label) const;
  const WidgetRect* find_item(const std::string& combo, const std::string& item) const;
  std::vector<std::string> labels() const;                        // every widget label, sorted
  std::vector<std::string> items(const std::string& combo) const;  // entries seen in the open popup

 private:
  std::map<std::string, WidgetRect> widgets_;
  std::map<std::string, std::map<std::string, WidgetRect>> items_;
};

class InputDriver {
 public:
  // The offscreen app has no platform backend: give ImGui a key map (ImGuiKey_X → index X).
  static void install_key_map(ImGuiIO& io);

  // High-level actions, queued; each runs after the previous one's input has
  // been seen by ImGui, against the rectangles of the latest frame.
  void click(const std::string& label);
  void select(const std::string& combo, const std::string& item);
  void set(const std::string& label, const std::string& text);

  bool busy() const { return !steps_.empty() || !frames_.empty(); }
  // First failure of a queued action ("" while all is well); clears the queue.
  const std::string& error() const { return error_; }
  void clear_error() { error_.clear(); }

  // Once per frame, before ImGui::NewFrame(): runs the next step if the
  // previous one's input is done, then writes one frame of input into io.
  void feed(ImGuiIO& io, const WidgetRegistry& reg);

 private:
  struct FrameInput {
    ImVec2 mouse{-1, -1};
    bool left = false;
    bool ctrl = false;
    int key = -1;        // ImGuiKey_* pressed during this frame (-1 none)
    std::string chars;   // typed characters (UTF-8 ASCII)
  };
  // A step looks at the registry and queues frames. It may ask to be run
  // again next frame (a popup appears a frame or two after its combo is
  // clicked), up to `retries` times, after which its last failure stands.
  struct Outcome {
    bool done = true;
    std::string error;  // with done = true: "" ok, else the failure; with done = false: why it waits
  };
  struct Step {
    std::function<Outcome(const WidgetRegistry&)> run;
    int retries = 0;
  };
  const WidgetRect* lookup(const WidgetRegistry& reg, const std::string& label, std::string& err) const;
  void queue_click(ImVec2 at, bool ctrl);
  void idle(int n);
  void fail(const std::string& why);

  std::deque<Step> steps_;
  std::deque<FrameInput> frames_;
  ImVec2 mouse_{-1, -1};  // where the synthetic pointer rests between actions
  int last_key_index_ = -1;
  std::string error_;
};

// "did you mean" helper shared with the readout lookup.
std::string nearest_label(const std::string& wanted, const std::vector<std::string>& candidates);

}  // namespace gp::ui
