// grainpulse: the lean front. It runs `run`, `sweep`, `export`, `keys`, `scene` and `--version` itself when
// they draw nothing, linking only the core, and execs grainpulse-pictures (installed next
// to it) with the same argv for everything else: figures, render, precision, ui, a run or
// sweep that writes frames or a movie, a sweep under an MPI launcher, --help and usage
// errors. The exec keeps the process id, the environment and the signal dispositions
// (a nohup stays in force), and comes before anything is written or printed, so the
// user sees one program.
//
// Why: the full program loads ~170 shared libraries (OSMesa → LLVM, libavcodec and every
// codec it pulls in, PLplot, cairo, Open MPI); the dynamic loader then takes ~0.18 s,
// more than a small run's stepping. docs/performance.md, "Start-up", has the figures.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string_view>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "cli/pictures_needed.hpp"

namespace {

namespace fs = std::filesystem;

[[noreturn]] void hand_over(char** argv) {
  // /proc/self/exe is this file itself, however it was started (PATH, a symlink, a relative path);
  // without /proc, argv[0] is right whenever it holds a path.
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) self = argv[0];
  const fs::path full = self.parent_path() / "grainpulse-pictures";
  ::execv(full.c_str(), argv);
  std::fprintf(stderr, "grainpulse: this command needs grainpulse-pictures, installed next to grainpulse: %s: %s\n",
               full.c_str(), std::strerror(errno));
  std::exit(1);
}

bool run_here(std::string_view command) {
  return command == "run" || command == "sweep" || command == "export" || command == "keys" || command == "scene" ||
         command == "--version";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !run_here(argv[1])) hand_over(argv);

  CLI::App app{gp::kProgramDescription};
  gp::CoreCommands core;
  gp::add_core_commands(app, core);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError&) {
    hand_over(argv);  // help and usage errors come from the full program's parser, word for word
  }
  if ((*core.run_cmd && gp::run_needs_pictures(core.run)) || (*core.sweep_cmd && gp::sweep_needs_pictures(core.sweep)))
    hand_over(argv);
  return gp::exit_code_of([&] { return gp::run_core_command(core); });
}
