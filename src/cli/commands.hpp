// What both programs, the lean front `grainpulse` (front.cpp) and `grainpulse-pictures`
// (main.cpp), declare and do the same way: the commands the front runs itself, and the
// exit codes that errors map to. One declaration, so the front cannot drift from the
// program it stands in for.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

#include "cli/run_command.hpp"

namespace gp {

extern const char* const kProgramDescription;  // the top line of `grainpulse --help`

CLI::App* add_run_command(CLI::App& app, RunOptions& opt);
CLI::App* add_keys_command(CLI::App& app);
CLI::App* add_scene_command(CLI::App& app);

int print_keys();           // `grainpulse keys`
int print_default_scene();  // `grainpulse scene`

// Runs `command` and returns its exit code, or the one its exception maps to, after printing
// "grainpulse: ..." on stderr: 2 bad scene or run file, 3 refused numerically, 1 anything else.
int exit_code_of(const std::function<int()>& command);

}  // namespace gp
