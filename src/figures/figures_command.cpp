#include <cstdio>
#include <functional>

#include <fmt/format.h>

#include "figures/catalogue.hpp"
#include "run/wall_clock.hpp"
#include "figures/figures.hpp"
#include "sinks/atomic_file.hpp"
#include "sweep/ranks.hpp"

namespace gp::figures {

namespace {

// Runs the figures' runs on every rank; draws and writes on rank 0.
int make_figures(const FiguresOptions& opt, const sweep::Ranks& ranks) {
  const auto t0 = WallClock::now();
  FigureConfig cfg = make_config(opt.quick);
  cfg.jobs = std::max(1, opt.jobs);
  const bool coordinator = ranks.rank == 0;
  if (coordinator) ensure_writable_dir(opt.out);
  auto say = [&](const std::string& s) {
    if (!opt.quiet && coordinator) std::fprintf(stderr, "%s\n", s.c_str());
  };
  const auto specs = all_runs(cfg);
  say(fmt::format("grainpulse figures{}: {} runs on {}{} thread{}, dearest first", opt.quick ? " --quick" : "", specs.size(),
                  ranks.size > 1 ? fmt::format("{} ranks × ", ranks.size) : "", cfg.jobs, cfg.jobs > 1 ? "s" : ""));
  const RunSet runs(specs, RunEngine{ranks, cfg.jobs, opt.out / ".runs"}, say);
  if (!coordinator) return 0;

  json j;
  j["quick"] = opt.quick;
  json figs = json::object(), errors = json::object();
  using Maker = std::function<FigureResult()>;
  const std::vector<std::pair<std::string, Maker>> makers = {
      {"fig1", [&] { return figure_void_picture(cfg, runs, opt.out, opt.render_columns); }},
      {"fig2", [&] { return figure_ke_profile(cfg, runs, opt.out); }},
      {"fig3", [&] { return figure_speed(3, 1, 2.5, cfg, runs, opt.out); }},
      {"fig4", [&] { return figure_speed(4, 1, 6.0, cfg, runs, opt.out); }},
      {"fig5", [&] { return figure_speed(5, 2, 2.5, cfg, runs, opt.out); }},
      {"fig6", [&] { return figure_speed(6, 2, 6.0, cfg, runs, opt.out); }},
      {"fig7", [&] { return figure_shock(cfg, runs, opt.out); }},
      {"fig8", [&] { return figure_spectra(cfg, runs, opt.out); }},
      {"fig9", [&] { return figure_void_prefactor(cfg, runs, opt.out); }},
      {"fig10", [&] { return figure_mass_picture(cfg, runs, opt.out, opt.render_columns); }},
      {"fig11", [&] { return figure_mass_collapse(cfg, runs, opt.out); }},
      {"speed_1d_vs_2d", [&] { return figure_speed_same_units(cfg, runs, opt.out); }},
      {"slopes", [&] { return figure_slopes(cfg, runs, opt.out); }},
      {"noise_2d", [&] { return figure_noise_2d(cfg, runs, opt.out); }},
      {"fig9_noise", [&] { return figure_voids_noise(cfg, runs, opt.out); }},
      {"mass_ratios", [&] { return figure_mass_ratios(cfg, runs, opt.out); }},
      {"columns_3d", [&] { return figure_3d(cfg, runs, opt.out); }},
  };
  for (const auto& [key, make] : makers) {
    try {
      FigureResult r = make();
      figs[key] = r.numbers;
      say(fmt::format("  wrote {}", (opt.out / r.file).string()));
    } catch (const std::exception& e) {
      errors[key] = e.what();
      say(fmt::format("  {} FAILED: {}", key, e.what()));
    }
  }
  // The headline numbers, beside the paper's.
  auto pick = [&](const char* fig, const char* field) -> json {
    return figs.contains(fig) && figs[fig].contains(field) ? figs[fig][field] : json(nullptr);
  };
  j["slope_1d_n2.5"] = pick("fig3", "slope");
  j["slope_1d_n6"] = pick("fig4", "slope");
  j["slope_2d_n2.5"] = pick("fig5", "slope");
  j["slope_2d_n6"] = pick("fig6", "slope");
  // The other n (figures.slopes): {measured, err, predicted} as for Figs. 3–6.
  if (figs.contains("slopes"))
    for (const auto& r : figs["slopes"]["runs"])
      if (r.contains("measured") && r["n"].get<double>() != 2.5 && r["n"].get<double>() != 6.0)
        j[fmt::format("slope_{}d_n{:g}", r["dim"].get<int>(), r["n"].get<double>())] = {
            {"measured", r["measured"]}, {"err", r["err"]}, {"predicted", r["predicted"]}, {"a", r["a"]}};
  j["void_prefactor"] = pick("fig9", "void_prefactor");
  // The 3D figure: {measured, err, predicted, …} as for Figs. 3–6, and the 3D void prefactor.
  if (figs.contains("columns_3d")) {
    const json& f3 = figs["columns_3d"];
    j["slope_3d_n2.5"] = f3["slopes"].value("n2.5", json(nullptr));
    j["slope_3d_n6"] = f3["slopes"].value("n6", json(nullptr));
    j["void_prefactor_3d"] = f3["void_prefactor"];
    j["c0_prefactors"] = f3["c0_prefactors"];
  } else {
    j["slope_3d_n2.5"] = j["slope_3d_n6"] = j["void_prefactor_3d"] = j["c0_prefactors"] = nullptr;
  }
  if (figs.contains("fig11")) {
    const auto& m = figs["fig11"];
    j["mass_collapse"] = {{"spread_rel", m["2d"]["spread_rel"]}, {"spread_rel_rms", m["2d"]["spread_rel_rms"]},
                          {"spread_rel_unscaled", m["2d"]["spread_rel_unscaled"]}, {"fractions", m["2d"]["fractions"]},
                          {"mean_mass", m["2d"]["mean_mass"]}, {"mass_ratio", m["mass_ratio"]},
                          {"spread_rel_1d", m["1d"]["spread_rel"]}, {"definition", "max over depths of (max − min)/mean of m̄^(1/3) c(z)"},
                          {"exponent", m["2d"]["collapse_exponent"]["q"]}, {"exponent_1d", m["1d"]["collapse_exponent"]["q"]},
                          {"exponent_predicted", 1.0 / 3.0}};
    // Light and heavy defects (figures.mass_ratios): per ratio μ, the spread of m̄^(1/3) c and the best q.
    if (figs.contains("mass_ratios")) {
      json by = json::array();
      for (const char* d : {"1d", "2d"})
        for (const auto& r : figs["mass_ratios"][d]["by_ratio"])
          by.push_back({{"dim", d}, {"mass_ratio", r["mass_ratio"]}, {"fractions", r["fractions"]}, {"spread_rel", r["spread_rel"]},
                        {"spread_rel_unscaled", r["spread_rel_unscaled"]}, {"q", r["collapse_exponent"]["q"]},
                        {"q_err", r["collapse_exponent"]["q_err"]}, {"stopped", r["stopped"].size()}});
      j["mass_collapse"]["by_ratio"] = by;
      j["mass_collapse"]["exponent_all_ratios"] = figs["mass_ratios"]["2d"]["all_ratios"]["q"];
      j["mass_collapse"]["exponent_all_ratios_1d"] = figs["mass_ratios"]["1d"]["all_ratios"]["q"];
    }
  } else {
    j["mass_collapse"] = nullptr;
  }
  j["xi_fit"] = pick("fig7", "xi_fit");
  j["shocks"] = pick("fig7", "table");
  j["spectra"] = pick("fig8", "depths");
  j["spectra_2d"] = pick("fig8", "depths_2d");
  j["spectra_verdict"] = {{"1d", pick("fig8", "verdict")}, {"2d", pick("fig8", "verdict_2d")}};
  j["figures"] = figs;
  if (!errors.empty()) j["errors"] = errors;
  json run_list = json::array();
  for (const auto& s : specs) {
    const auto& r = runs.at(s.name);
    run_list.push_back({{"name", s.name}, {"overrides", s.overrides}, {"wall_s", r.wall_s}, {"worker", r.worker},
                        {"status", r.sim ? "completed" : "refused"}, {"error", r.error}});
  }
  j["runs"] = run_list;
  j["wall_s"] = seconds_since(t0);
  j["runs_wall_s"] = runs.total_wall_s();
  j["threads"] = cfg.jobs;
  j["ranks"] = ranks.size;
  j["handback_s"] = runs.handback_s();
  write_file_atomically(opt.out / "figures.json", j.dump(2) + "\n");
  say(fmt::format("  wrote {} ({:.1f} s)", (opt.out / "figures.json").string(), j["wall_s"].get<double>()));
  return errors.empty() ? 0 : 4;
}

}  // namespace

int figures_command(const FiguresOptions& opt) {
  if (const std::string why = sweep::mpi_launch_refusal("figures"); !why.empty()) {
    std::fprintf(stderr, "grainpulse: %s\n", why.c_str());
    return 2;
  }
  const sweep::Ranks ranks = sweep::start_ranks();
  int code = 0;
  try {
    code = make_figures(opt, ranks);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "grainpulse: %s%s\n", ranks.size > 1 ? fmt::format("rank {}: ", ranks.rank).c_str() : "", e.what());
    if (ranks.size > 1) sweep::abort_ranks(ranks, 1);
    code = 1;
  }
  sweep::finish_ranks(ranks);
  return code;
}

}  // namespace gp::figures
