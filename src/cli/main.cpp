// grainpulse-pictures: every grainpulse command, pictures included. Users type `grainpulse`:
// the lean front (front.cpp) runs what draws nothing itself and execs this program for the rest.
#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "cli/figure_pictures.hpp"
#include "cli/precision_command.hpp"
#include "cli/render_command.hpp"
#include "cli/sound_command.hpp"
#include "figures/figures.hpp"
#ifdef GRAINPULSE_HAVE_UI
#include "offscreen_app.hpp"
#endif

int main(int argc, char** argv) {
  CLI::App app{gp::kProgramDescription};
  gp::CoreCommands core;
  gp::PrecisionCliOptions prec;
  gp::figures::FiguresOptions figs;
  gp::RenderOptions render;
  gp::SoundOptions sound;
  CLI::App *prec_cmd = nullptr, *figures_cmd = nullptr, *render_cmd = nullptr, *sound_cmd = nullptr;
  gp::add_core_commands(app, core, [&] {
    prec_cmd = gp::add_precision_command(app, prec);
    figures_cmd = app.add_subcommand("figures", "regenerate the paper's Figs. 1–11 from fresh runs: DIR/fig*.png + DIR/figures.json");
    figures_cmd->add_option("--out", figs.out, "output folder")->capture_default_str();
    figures_cmd->add_flag("--quick", figs.quick, "small columns (about a minute; for tests)");
    figures_cmd->add_option("--jobs", figs.jobs, "runs at a time (per rank under mpirun -n P: the runs are spread over the ranks, rank 0 draws)")->capture_default_str();
    figures_cmd->add_flag("--quiet", figs.quiet, "print nothing on success");
    render_cmd = app.add_subcommand("render", "re-render the snapshots stored in a run.h5 (scene had store.snapshots = true)");
    render_cmd->add_option("run_file", render.run_file, "DIR/run.h5 of an earlier run")->required();
    render_cmd->add_option("--set", render.overrides, "override a render.* key, e.g. --set render.colour=force_dynamic")->take_all();
    render_cmd->add_option("--movie", render.movie, "movie to write (.mp4, .mkv or .mov)");
    render_cmd->add_option("--frames", render.frames, "folder for PNG frames");
    render_cmd->add_option("--time", render.time, "draw the one snapshot stored nearest this time (with --png)");
    render_cmd->add_option("--png", render.png, "with --time: the picture's file");
    render_cmd->add_option("--out", render.out, "folder relative output paths go in (default: the run file's)");
    render_cmd->add_flag("--quiet", render.quiet, "print nothing on success");
    sound_cmd = gp::add_sound_command(app, sound);
  });
#ifdef GRAINPULSE_HAVE_UI
  gp::ui::UiOptions ui;
  auto* ui_cmd = gp::ui::add_ui_command(app, ui);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return gp::exit_code_of([&] {
    if (*figures_cmd) {
      figs.render_columns = gp::figure_column_renderer();
      return gp::figures::figures_command(figs);
    }
    if (*prec_cmd) return gp::precision_command(prec);
    if (*sound_cmd) return gp::sound_command(sound);
#ifdef GRAINPULSE_HAVE_UI
    if (*ui_cmd) return gp::ui::run_ui_script(ui);
#endif
    if (*render_cmd) {
      gp::install_stop_handlers();
      return gp::render_command(render);
    }
    return gp::run_core_command(core);
  });
}
