#include "cli/precision_command.hpp"

#include <cstdio>

#include <fmt/format.h>

namespace gp {

CLI::App* add_precision_command(CLI::App& app, PrecisionCliOptions& o) {
  auto* c = app.add_subcommand(
      "precision",
      "work–precision study: arrival-time and energy error against run time for verlet, gear3, yoshida4 and dopri5; "
      "writes DIR/precision.csv, DIR/precision.json and DIR/work_precision.png");
  c->add_option("scene", o.study.scene_path, "scene TOML file (omit for the embedded default)");
  c->add_option("--out", o.out_dir, "output folder")->capture_default_str();
  c->add_option("--set", o.study.overrides, "override a scene key (repeatable)")->take_all();
  c->add_option("--depths", o.study.depths, "probe depths (default 100,300,1000,3000 within the run)")->delimiter(',');
  c->add_option("--until-depth", o.study.until_depth, "run depth (default 1.25 × the deepest probe)");
  c->add_option("--levels", o.study.levels, "dt values per fixed-step method: ω_max dt = 2^-1 … 2^-levels")
      ->capture_default_str()
      ->check(CLI::Range(2, 12));
  c->add_option("--tolerances", o.study.tolerances, "dopri5 tolerances (default 1e-6,…,1e-11)")->delimiter(',');
  c->add_option("--methods", o.methods, "subset of verlet,gear3,yoshida4,dopri5")->delimiter(',');
  c->add_flag("--quiet", o.quiet, "print only the final report");
  return c;
}

int precision_command(PrecisionCliOptions& o) {
  for (const auto& name : o.methods) {
    bool found = false;
    for (Method m : {Method::Verlet, Method::Gear3, Method::Yoshida4, Method::DormandPrince})
      if (name == method_name(m)) o.study.methods.push_back(m), found = true;
    if (!found) throw std::invalid_argument(fmt::format("--methods: unknown method '{}' (verlet, gear3, yoshida4, dopri5)", name));
  }
  auto log = [&](const std::string& line) {
    if (!o.quiet) std::fprintf(stderr, "%s\n", line.c_str());
  };
  PrecisionResult r = run_precision_study(o.study, log);
  write_precision_outputs(r, o.out_dir);
  std::fputs(precision_report(r).c_str(), stdout);
  std::printf("  wrote %s/precision.csv, precision.json, work_precision.png\n", o.out_dir.c_str());
  return 0;
}

}  // namespace gp
