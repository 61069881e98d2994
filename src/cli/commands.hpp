// What both programs, the lean front `grainpulse` (front.cpp) and `grainpulse-pictures`
// (main.cpp), declare and do the same way: the commands the front runs itself, and the
// exit codes that errors map to. One declaration, so the front cannot drift from the
// program it stands in for.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

#include "cli/export_command.hpp"
#include "cli/run_command.hpp"
#include "cli/sweep_command.hpp"

namespace gp {

extern const char* const kProgramDescription;  // the top line of `grainpulse --help`

// The commands the front runs itself: run, sweep, export, keys and scene.
struct CoreCommands {
  RunOptions run;
  SweepOptions sweep;
  ExportOptions exp;
  CLI::App *run_cmd = nullptr, *sweep_cmd = nullptr, *keys_cmd = nullptr, *scene_cmd = nullptr, *export_cmd = nullptr;
  bool keys_markdown = false;  // keys --markdown: the README's table
};

// Declares them on `app` (which then takes exactly one command) in the order `grainpulse --help`
// lists them; `after_run` declares the full program's own commands that it lists between run and sweep.
void add_core_commands(CLI::App& app, CoreCommands& c, const std::function<void()>& after_run = [] {});

// Runs the one of them that was parsed (stop handlers installed for run and sweep); its exit code.
int run_core_command(const CoreCommands& c);

// Runs `command` and returns its exit code, or the one its exception maps to, after printing
// "grainpulse: ..." on stderr: 2 bad scene or run file, 3 refused numerically, 1 anything else.
int exit_code_of(const std::function<int()>& command);

}  // namespace gp
