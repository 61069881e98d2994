// `grainpulse ui --script FILE [--out DIR]`: the explorer panel and the column
// picture rendered together into an off-screen (OSMesa) framebuffer, driven by
// a script of user actions fed through ImGui's input (see script.hpp,
// input_driver.hpp). It is how the panel is tested and how docs/ui.md's
// screenshot is made, with no display.
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace gp::ui {

struct UiOptions {
  std::string script;     // the script file
  std::string out_dir = ".";  // where relative screenshot/record paths go
  std::string size = "1280x800";  // framebuffer WxH (even, for MP4)
  int panel_width = 420;  // pixels of the framebuffer's left side given to the panel
  // Multisampling of the column picture. Off by default: on llvmpipe 4× MSAA
  // of a 1280×800 frame costs ~5× the frame time (docs/ui.md has figures).
  int msaa = 1;
  bool quiet = false;
};

// Registers the `ui` subcommand on the program's CLI (options bound to opt).
CLI::App* add_ui_command(CLI::App& app, UiOptions& opt);

// Runs the script. Returns 0 when every action succeeded; 1 when an action or
// expectation failed (after printing "FILE:LINE: reason" to stderr), 2 for a
// malformed script or bad options.
int run_ui_script(const UiOptions& opt);

}  // namespace gp::ui
