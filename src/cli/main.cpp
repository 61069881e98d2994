// grainpulse: sound and shock pulses in gravity-compacted granular columns.
#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/figure_pictures.hpp"
#include "cli/precision_command.hpp"
#include "cli/render_command.hpp"
#include "cli/run_command.hpp"
#include "cli/sweep_command.hpp"
#include "figures/figures.hpp"
#include "sinks/h5md_reader.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"
#ifdef GRAINPULSE_HAVE_UI
#include "offscreen_app.hpp"
#endif

int main(int argc, char** argv) {
  CLI::App app{"grainpulse — pulses in deep, gravity-compacted granular columns (Sen, Sinkovits et al., PRE 1996)"};
  app.require_subcommand(1);

  gp::RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "simulate a scene (default: the embedded 1D Hertz column) and write DIR/run.h5 + DIR/summary.json");
  run_cmd->add_option("scene", run.scene_path, "scene TOML file (omit for the embedded default)");
  run_cmd->add_option("--set", run.overrides, "override a scene key: --set physics.n=6 (repeatable)")->take_all();
  run_cmd->add_option("--out", run.out_dir, "output folder")->capture_default_str();
  run_cmd->add_option("--movie", run.movie, "write an MP4 movie (shortcut for render.movie)");
  run_cmd->add_option("--frames", run.frames, "write PNG frames into this folder (shortcut for render.frames)");
  run_cmd->add_flag("--quiet", run.quiet, "print nothing on success");
  run_cmd->add_flag("--error-estimate", run.error_estimate,
                    "rerun at dt/2 (step doubling) and report the arrival-time error at depths 100/300/1000/3000");
  run_cmd->add_option("--resume", run.resume_dir,
                      "continue the interrupted (or killed) run in DIR from its newest checkpoint, to the same results");

  gp::PrecisionCliOptions prec;
  auto* prec_cmd = gp::add_precision_command(app, prec);

  gp::figures::FiguresOptions figs;
  auto* figures_cmd = app.add_subcommand("figures", "regenerate the paper's Figs. 1–11 from fresh runs: DIR/fig*.png + DIR/figures.json");
  figures_cmd->add_option("--out", figs.out, "output folder")->capture_default_str();
  figures_cmd->add_flag("--quick", figs.quick, "small columns (about a minute; for tests)");
  figures_cmd->add_option("--jobs", figs.jobs, "runs at a time (per rank under mpirun -n P: the runs are spread over the ranks, rank 0 draws)")->capture_default_str();
  figures_cmd->add_flag("--quiet", figs.quiet, "print nothing on success");
  gp::RenderOptions render;
  auto* render_cmd = app.add_subcommand("render", "re-render the snapshots stored in a run.h5 (scene had render.snapshots = true)");
  render_cmd->add_option("run_file", render.run_file, "DIR/run.h5 of an earlier run")->required();
  render_cmd->add_option("--set", render.overrides, "override a render.* key, e.g. --set render.colour=force_dynamic")->take_all();
  render_cmd->add_option("--movie", render.movie, "MP4 file to write");
  render_cmd->add_option("--frames", render.frames, "folder for PNG frames");
  render_cmd->add_flag("--quiet", render.quiet, "print nothing on success");

  gp::SweepOptions sweep;
  auto* sweep_cmd = gp::add_sweep_command(app, sweep);

  auto* keys_cmd = app.add_subcommand("keys", "list every scene key with its type, default and meaning");
  auto* scene_cmd = app.add_subcommand("scene", "print the embedded default scene with every key, its doc and default (a starting point for your own)");
#ifdef GRAINPULSE_HAVE_UI
  gp::ui::UiOptions ui;
  auto* ui_cmd = gp::ui::add_ui_command(app, ui);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (*keys_cmd) {
      for (const auto& k : gp::scene_keys())
        std::cout << fmt::format("{:<26} {:<28} default {:<10} {}\n", k.key, k.type, k.default_value, k.doc);
      return 0;
    }
    if (*scene_cmd) {
      // Every key (the registry's order), each with its doc, type and default: a complete starting point.
      std::cout << "# grainpulse default scene: the paper's 1D Hertzian column, weak impulse (every key; `grainpulse keys`)\n"
                << gp::scene_to_toml(gp::parse_scene(gp::default_scene_text(), "<default scene>"), true);
      return 0;
    }
    if (*figures_cmd) {
      figs.render_columns = gp::figure_column_renderer();
      return gp::figures::figures_command(figs);
    }
    if (*prec_cmd) return gp::precision_command(prec);
#ifdef GRAINPULSE_HAVE_UI
    if (*ui_cmd) return gp::ui::run_ui_script(ui);
#endif
    if (*render_cmd) {
      gp::install_stop_handlers();
      return gp::render_command(render);
    }
    if (*run_cmd) {
      gp::install_stop_handlers();
      return gp::run_command(run);
    }
    if (*sweep_cmd) {
      gp::install_stop_handlers();
      return gp::sweep_command(sweep);
    }
  } catch (const gp::SceneError& e) {
    std::fprintf(stderr, "grainpulse: bad scene: %s\n", e.what());
    return 2;
  } catch (const gp::RunFileError& e) {
    std::fprintf(stderr, "grainpulse: bad run file: %s\n", e.what());
    return 2;
  } catch (const gp::NumericalFailure& e) {
    std::fprintf(stderr, "grainpulse: refused: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "grainpulse: %s\n", e.what());
    return 1;
  }
  return 0;
}
