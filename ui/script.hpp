// The UI script language: one user action per line, run by `grainpulse ui --script`.
//
//   # comment                        blank lines and comments are skipped
//   select "Column type" "2D with voids"
//   set "v_impact" 0.5               number or "quoted text", typed into the widget
//   click "Run"
//   frames 120                       render (and simulate) 120 frames
//   screenshot panel.png             relative paths go under --out
//   record start out.mp4 / record stop
//   expect "front depth" > 200       ops: > >= < <= == != contains
//   expect "v_impact" == 0.5 +- 1e-9 (== on numbers: tolerance, default 1e-9 relative)
//
// Parsing is separate from running so that a malformed script fails before
// anything is drawn, with FILE:LINE: reason.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace gp::ui {

struct ScriptError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class ActionKind { Select, Set, Click, Frames, Screenshot, RecordStart, RecordStop, Expect };
enum class CompareOp { Greater, GreaterEq, Less, LessEq, Equal, NotEqual, Contains };

const char* compare_op_name(CompareOp op);

struct Action {
  ActionKind kind{};
  int line = 0;              // 1-based line in the script file
  std::string label;         // widget or readout label
  std::string value;         // select: item; set: text to type; screenshot/record: path; expect: right-hand side
  bool value_is_number = false;
  double number = 0;         // set/expect: value as a number (when value_is_number)
  int frames = 0;            // frames N
  CompareOp op = CompareOp::Equal;
  double tolerance = -1;     // expect ==/!=: absolute tolerance; < 0 = default (1e-9 relative)
};

struct Script {
  std::string file;  // for messages
  std::vector<Action> actions;
};

// Throws ScriptError("FILE:LINE: reason") on the first malformed line.
Script parse_script(const std::string& text, const std::string& file);
Script load_script(const std::string& path);

// "FILE:LINE: reason", the one format every script failure is reported in.
std::string script_location(const Script& s, const Action& a, const std::string& reason);

// The outcome of comparing a readout against an expect action.
// Returns "" on success, else the reason (e.g. "front depth is 120.5, expected > 200").
struct Readout {
  bool is_number = false;
  double number = 0;
  std::string text;  // always set: how the value is shown
};
std::string check_expectation(const Action& a, const Readout& actual);

}  // namespace gp::ui
