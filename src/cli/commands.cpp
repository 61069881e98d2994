#include "cli/commands.hpp"

#include <cstdio>
#include <iostream>

#include <fmt/format.h>

#include "run/program_version.hpp"
#include "run/simulation.hpp"
#include "scene/key_table.hpp"
#include "scene/scene.hpp"
#include "sinks/h5md_reader.hpp"

namespace gp {

const char* const kProgramDescription =
    "grainpulse — pulses in deep, gravity-compacted granular columns (Sen, Sinkovits et al., PRE 1996)";

namespace {

CLI::App* add_run_command(CLI::App& app, RunOptions& run) {
  auto* c = app.add_subcommand("run", "simulate a scene (default: the embedded 1D Hertz column) and write DIR/run.h5 + DIR/summary.json");
  c->add_option("scene", run.scene_path, "scene TOML file (omit for the embedded default)");
  c->add_option("--set", run.overrides, "override a scene key: --set physics.n=6 (repeatable)")->take_all();
  c->add_option("--out", run.out_dir, "output folder")->capture_default_str();
  c->add_option("--movie", run.movie, "write a movie, .mp4, .mkv or .mov (shortcut for render.movie; relative to --out)");
  c->add_option("--frames", run.frames, "write PNG frames into this folder (shortcut for render.frames; relative to --out)");
  c->add_flag("--quiet", run.quiet, "print nothing on success");
  c->add_flag("--error-estimate", run.error_estimate,
              "rerun at dt/2 (step doubling) and report the arrival-time error at depths 100/300/1000/3000");
  c->add_option("--resume", run.resume_dir,
                "continue the interrupted (or killed) run in DIR from its newest checkpoint, to the same results");
  return c;
}

int print_keys(bool markdown) {
  if (markdown) {
    std::cout << scene_keys_markdown();
    return 0;
  }
  for (const auto* keys : {&scene_keys(), &scene_list_keys()})
    for (const auto& k : *keys)
      std::cout << fmt::format("{:<26} {:<28} default {:<10} {}\n", k.key, k.type, k.default_value, k.doc);
  return 0;
}

int print_default_scene() {
  // Every key (the registry's order), each with its doc, type and default: a complete starting point.
  std::cout << "# grainpulse default scene: the paper's 1D Hertzian column, weak impulse (every key; `grainpulse keys`)\n"
            << scene_to_toml(parse_scene(default_scene_text(), "<default scene>"), true);
  return 0;
}

}  // namespace

void add_core_commands(CLI::App& app, CoreCommands& c, const std::function<void()>& after_run) {
  app.require_subcommand(1);
  app.set_version_flag("--version", fmt::format("grainpulse {} (commit {})", program_version(), program_commit()));
  c.run_cmd = add_run_command(app, c.run);
  after_run();
  c.sweep_cmd = add_sweep_command(app, c.sweep);
  c.export_cmd = add_export_command(app, c.exp);
  c.keys_cmd = app.add_subcommand("keys", "list every scene key with its type, default and meaning");
  c.keys_cmd->add_flag("--markdown", c.keys_markdown, "as the Markdown table of the README");
  c.scene_cmd = app.add_subcommand(
      "scene", "print the embedded default scene with every key, its doc and default (a starting point for your own)");
}

int run_core_command(const CoreCommands& c) {
  if (*c.keys_cmd) return print_keys(c.keys_markdown);
  if (*c.scene_cmd) return print_default_scene();
  if (*c.export_cmd) return export_command(c.exp);
  install_stop_handlers();
  return *c.run_cmd ? run_command(c.run) : sweep_command(c.sweep);
}

int exit_code_of(const std::function<int()>& command) {
  try {
    return command();
  } catch (const SceneError& e) {
    std::fprintf(stderr, "grainpulse: bad scene: %s\n", e.what());
    return 2;
  } catch (const RunFileError& e) {
    std::fprintf(stderr, "grainpulse: bad run file: %s\n", e.what());
    return 2;
  } catch (const NumericalFailure& e) {
    std::fprintf(stderr, "grainpulse: refused: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "grainpulse: %s\n", e.what());
    return 1;
  }
}

}  // namespace gp
