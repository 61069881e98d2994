#include "sinks/summary.hpp"
#include "kinds/column_kind.hpp"

#include <chrono>
#include <cmath>

#include <fmt/chrono.h>
#include <fmt/format.h>

#include "builder/defects.hpp"
#include "analysis/spectrum.hpp"
#include "builder/ground_state.hpp"
#include "run/program_version.hpp"
#include "run/simulation.hpp"

namespace gp {

namespace {
// JSON has no NaN: unknown numbers are written as null.
nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

// The units every number in the summary is in (the scene's; scene/scene.hpp's header).
nlohmann::json summary_units(const char* layer) {
  return {{"length", "grain diameter (contact distance r_c = 1)"},
          {"mass", "the scene's mass unit (a pristine grain has physics.mass)"},
          {"time", "the scene's time unit (gravity physics.g in length/time^2; the paper's g = 0.01)"},
          {"depth", fmt::format("{}s below the surface (the top {} has depth 0)", layer, layer)},
          {"velocity", "length/time"},
          {"energy", "mass length^2/time^2"},
          {"force", "mass length/time^2"},
          {"wall_s", "seconds of wall-clock time"}};
}
}  // namespace

nlohmann::json make_summary(const Simulation& sim, const std::string& status, double wall_s,
                            const std::vector<FrameSinkReport>& frames) {
  const auto& sc = sim.scene();
  const auto& m = sim.model();
  const auto st = sim.stats();
  const auto fit = sim.fit();
  const auto& dt = sim.time_step();
  nlohmann::json j;
  j["status"] = status;
  j["program"] = {{"name", "grainpulse"}, {"version", program_version()}, {"commit", program_commit()}};
  j["written_utc"] = fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", fmt::gmtime(std::chrono::system_clock::to_time_t(
                                                              std::chrono::system_clock::now())));
  j["scene_hash"] = scene_hash(sc);
  j["units"] = summary_units(column_kind(m.dimension).layer);
  if (!sim.failure_reason().empty()) j["failure"] = sim.failure_reason();
  j["dimension"] = m.dimension;
  j["grains"] = m.grain_count();
  j["rows"] = m.rows;
  j["width"] = m.width;
  if (m.breadth > 1) j["breadth"] = m.breadth;
  j["kind"] = column_kind(m.dimension).name;
  j["layer"] = column_kind(m.dimension).layer;  // what depths count: grain, row or layer
  j["n"] = sc.physics.n;
  j["a"] = sc.physics.a;
  j["force_law"] = law_kind_name(law_kind_for(sc.physics.n));
  j["v_impact"] = sc.impulse.velocity;
  j["integrator"] = method_name(sc.integrator.method);
  j["dt"] = dt.dt;
  j["dt_auto"] = dt.automatic;
  j["dt_reason"] = dt.reason;
  j["dt_stability_limit"] = dt.stability_dt;
  j["steps"] = sim.state().step;
  j["time"] = sim.state().time;
  j["front_depth"] = sim.front_depth();
  j["leading_edge_depth"] = sim.leading_edge_depth();
  // Cost.
  j["wall_s"] = wall_s;
  j["wall_build_s"] = st.wall_build_s;
  j["wall_step_s"] = st.wall_step_s;
  j["grain_steps"] = st.grain_steps;
  j["grain_steps_effective"] = st.grain_steps_effective;
  j["grain_steps_per_s"] = st.wall_step_s > 0 ? st.grain_steps / st.wall_step_s : 0.0;
  j["grain_steps_per_s_effective"] = st.wall_step_s > 0 ? st.grain_steps_effective / st.wall_step_s : 0.0;
  j["force_evaluations"] = st.force_evaluations;
  if (sc.integrator.method == Method::DormandPrince) {
    j["substeps_accepted"] = st.substeps_accepted;
    j["substeps_rejected"] = st.substeps_rejected;
  }
  // Accuracy.
  j["injected_energy"] = sim.injected_energy();
  j["energy_drift_rel"] = st.energy_drift_final;
  j["energy_drift_rel_max"] = st.energy_drift_max;
  j["ground_state_residual"] = st.ground_state_residual;
  j["tolerance"] = sc.integrator.tolerance;
  if (column_kind(m.dimension).moves_sideways) {
    j["sideways_kinetic_max"] = st.sideways_ke_max;
    j["sideways_kinetic_max_rel"] = sim.injected_energy() > 0 ? st.sideways_ke_max / sim.injected_energy() : 0.0;
    j["symmetry_broken_time"] = st.symmetry_broken_time >= 0 ? nlohmann::json(st.symmetry_broken_time) : nlohmann::json(nullptr);
  }
  if (const auto& d = sim.defects(); d.any) {
    nlohmann::json dj{{"voids", d.voids}, {"void_fraction", d.void_fraction}, {"void_spacing_rows", d.void_spacing_rows},
                      {"mass_defects", d.mass_defects}, {"mass_fraction", d.mass_fraction}, {"mass_ratio", d.mass_ratio},
                      {"mean_mass", d.mean_mass}, {"c0_uses_mean_mass", d.mass_defects > 0}};
    if (d.relaxed) {
      const auto& r = d.relaxation;
      dj["relaxation"] = {{"b0", r.b0}, {"hold_time", r.hold_time}, {"ramp_time", r.ramp_time}, {"dt", r.dt},
                          {"row_corrections", r.row_corrections}, {"converged", r.converged},
                          {"net_force_before", r.force_before}, {"net_force_after", r.force_residual},
                          {"ke_peak", r.ke_peak}, {"ke_at_damping_off", r.ke_at_damping_off},
                          {"watch_time", r.watch_time}, {"residual_ke", r.ke_watch_max},
                          {"max_bond_change", r.max_bond_change}, {"min_void_gap", num(r.min_void_gap < 1e299 ? r.min_void_gap : NAN)},
                          {"void_closed", r.void_closed}, {"reorganised", r.reorganised}, {"text", r.summary()}};
    }
    j["defects"] = dj;
  }
  // Recorders the scene asked for (analysis.spectra_depths, analysis.ke_profile_times).
  if (!sim.velocity_traces().empty()) {
    nlohmann::json sp = nlohmann::json::array();
    const ContactLaw law = sc.physics.law();
    for (const auto& tr : sim.velocity_traces()) {
      // The pulse's passage and the wake after it, each its own spectrum (analysis/spectrum.hpp): a
      // window from the arrival would weight the pulse ~5e-4 and show the column's settling instead.
      PassageSpectra ps = passage_spectra(tr.vz, tr.interval);
      nlohmann::json row{{"z", tr.depth}, {"grain", tr.grain}, {"samples", tr.vz.size()}, {"interval", tr.interval},
                         {"record_time", double(tr.vz.size()) * tr.interval}};
      // ω0 = sqrt(k(δ(z))/m) of a pristine column whose grains rest on one bond (the 1D chain); no such
      // single-spring form in a lattice or with defects.
      const double w0 = column_kind(m.dimension).bonds_below == 1 && !sim.defects().any
                            ? c0_pristine(m.dimension, law, sc.physics.g, sc.physics.mass, tr.depth)
                            : NAN;
      row["omega0"] = num(w0);
      row["cutoff_2omega0"] = num(2 * w0);
      auto describe = [&](PowerSpectrum& spectrum) {
        nlohmann::json d{{"omega_90", frequency_containing(spectrum, 0.90)}, {"omega_99", frequency_containing(spectrum, 0.99)}};
        d["fraction_above_2omega0"] = std::isfinite(w0) ? num(power_fraction_above(spectrum, 2 * w0)) : nlohmann::json(nullptr);
        return d;
      };
      if (ps.passage.found && !ps.pulse.power.empty()) {
        row.update(describe(ps.pulse));  // the pulse: omega_90, omega_99, fraction_above_2omega0 at the top level
        row["pulse_fwhm"] = ps.passage.fwhm;
        row["pulse_clipped"] = ps.passage.clipped;
      }
      if (!ps.wake.power.empty()) {
        nlohmann::json wake = describe(ps.wake);
        wake["energy_over_pulse"] = ps.pulse_energy > 0 ? num(ps.wake_energy / ps.pulse_energy) : nlohmann::json(nullptr);
        row["wake"] = wake;
      } else {
        row["wake"] = nullptr;  // shorter than 20 pulse widths
      }
      sp.push_back(row);
    }
    j["spectra"] = {{"depths", sp},
                    {"normalisation", "the pulse: a window flat over ±4 FWHM of the peak of |v|, zero at ±6 FWHM; the wake: "
                                      "the rest of the record, mean removed; each a one-sided periodogram divided by its "
                                      "integral (unit area)"}};
  }
  if (!sim.kinetic_profiles().empty()) {
    nlohmann::json kp = nlohmann::json::array();
    for (const auto& p : sim.kinetic_profiles())
      kp.push_back({{"requested_time", p.requested_time}, {"time", p.time}, {"ke_by_depth", p.ke_by_depth}});
    j["ke_profiles"] = kp;  // mean kinetic energy per grain of each row, index = depth (0 = surface)
  }
  j["warnings"] = sc.warnings;
  // Physics.
  j["slope"] = num(fit.points >= 3 ? fit.slope : NAN);
  j["slope_err"] = num(fit.points >= 3 ? fit.slope_err : NAN);
  j["slope_predicted"] = sim.predicted_slope();
  j["fit_points"] = fit.points;
  j["fit_range"] = {num(fit.from), num(fit.to)};
  nlohmann::json table = nlohmann::json::array();
  for (double z : kSpeedTableDepths) {
    if (z > sim.front_depth()) continue;
    auto p = sim.speed_at(z);
    if (!std::isfinite(p.c)) continue;
    table.push_back({{"depth", z}, {"c", p.c}, {"c0", p.c0}, {"ratio", p.c / p.c0}, {"arrival", num(p.arrival)}});
  }
  j["c_table"] = table;
  nlohmann::json arrivals = nlohmann::json::array();
  auto T = sim.arrival_times();
  for (double z : {100.0, 300.0, 1000.0, 3000.0, 10000.0})
    if (z < T.size() && std::isfinite(T[std::size_t(z)])) arrivals.push_back({{"depth", z}, {"t", T[std::size_t(z)]}});
  j["arrival_times"] = arrivals;
  nlohmann::json fr = nlohmann::json::array();
  for (const auto& r : frames)
    fr.push_back({{"kind", r.kind}, {"path", r.path}, {"frames", r.frames}, {"render_s", r.render_s},
                  {"encode_s", r.encode_s}, {"render_ms_per_frame", r.frames ? 1e3 * r.render_s / r.frames : 0.0},
                  {"encode_ms_per_frame", r.frames ? 1e3 * r.encode_s / r.frames : 0.0}});
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (!frames[i].error.empty()) fr[i]["error"] = frames[i].error;
  j["outputs"] = fr;
  return j;
}

std::string human_summary(const nlohmann::json& j) {
  std::string s;
  auto d = [&](const char* k) { return j.contains(k) && j[k].is_number() ? j[k].get<double>() : NAN; };
  const std::string layer = j.value("layer", std::string("row"));
  const long grains = j["grains"].get<long>();
  const int rows = j["rows"].get<int>();
  const std::string size = grains == rows ? fmt::format("{} grains", grains) : fmt::format("{} grains ({} {}s)", grains, rows, layer);
  s += fmt::format("grainpulse: {} — {}D column, {}, n = {}, a = {:g}, v_impact = {:g}\n", j["status"].get<std::string>(),
                   j["dimension"].get<int>(), size, d("n"), d("a"), d("v_impact"));
  if (j.contains("failure")) s += fmt::format("  FAILED: {}\n", j["failure"].get<std::string>());
  s += fmt::format("  integrator {}  dt = {:.4g} ({})  steps = {}  t = {:.4g}  front depth = {:.1f} (leading edge {:.1f})\n",
                   j["integrator"].get<std::string>(), d("dt"), j["dt_auto"].get<bool>() ? "auto" : "given",
                   j["steps"].get<long>(), d("time"), d("front_depth"), d("leading_edge_depth"));
  s += fmt::format("  slope of c(z): {:.4f} ± {:.4f}   predicted {:.4f}\n", d("slope"), d("slope_err"), d("slope_predicted"));
  for (const auto& row : j["c_table"])
    s += fmt::format("    z = {:>6g}: c = {:.4f}  c0 = {:.4f}  c/c0 = {:.4f}\n", row["depth"].get<double>(),
                     row["c"].get<double>(), row["c0"].get<double>(), row["ratio"].get<double>());
  if (j.contains("defects")) {
    const auto& dj = j["defects"];
    s += fmt::format("  defects: {} voids (ε = {:.4f}), {} mass defects (fraction {:.4f}, ratio {:g}), m̄ = {:.4f}{}\n",
                     dj["voids"].get<int>(), dj["void_fraction"].get<double>(), dj["mass_defects"].get<int>(),
                     dj["mass_fraction"].get<double>(), dj["mass_ratio"].get<double>(), dj["mean_mass"].get<double>(),
                     dj["c0_uses_mean_mass"].get<bool>() ? " (c0 uses m̄, Eq. 18)" : "");
    if (dj.contains("relaxation")) s += "  relaxation: " + dj["relaxation"]["text"].get<std::string>() + "\n";
  }
  if (j.contains("spectra"))
    for (const auto& row : j["spectra"]["depths"]) {
      if (!row.contains("omega_99")) continue;
      s += fmt::format("  spectrum at z = {:g}: 90 % / 99 % of the power below ω = {:.4g} / {:.4g}", row["z"].get<double>(),
                       row["omega_90"].get<double>(), row["omega_99"].get<double>());
      if (row["cutoff_2omega0"].is_number())
        s += fmt::format("; 2ω0 = {:.4g}, power above it {:.2e}", row["cutoff_2omega0"].get<double>(),
                         row["fraction_above_2omega0"].get<double>());
      s += "\n";
    }
  if (j.contains("ke_profiles"))
    s += fmt::format("  kinetic-energy profiles at {} times in summary.json (ke_profiles)\n", j["ke_profiles"].size());
  // Error next to cost, on one line.
  std::string arrival;
  if (j.contains("error_estimate") && j["error_estimate"].is_object()) {
    const auto& ee = j["error_estimate"];
    if (ee.contains("max_relative_error") && ee["max_relative_error"].is_number())
      arrival = fmt::format(", arrival times ±{:.1e} (relative, dt/2 rerun)", ee["max_relative_error"].get<double>());
    else if (ee.contains("failed"))
      arrival = ", arrival-time estimate failed";
  }
  // After a resume, wall_s is this process's while wall_step_s counts the stepping before it too.
  const std::string stepping =
      j.contains("wall_step_s_before_resume")
          ? fmt::format("{:.2f} s wall in this process ({:.2f} s stepping; the whole run {:.2f} s stepping, {:.2f} s of it before the resume)",
                        d("wall_s"), d("wall_step_s") - d("wall_step_s_before_resume"), d("wall_step_s"), d("wall_step_s_before_resume"))
          : fmt::format("{:.2f} s wall ({:.2f} s stepping)", d("wall_s"), d("wall_step_s"));
  s += fmt::format("  accuracy: energy error {:.2e} final, {:.2e} max (of the injected energy), ground-state residual {:.1e}{} | "
                   "cost: {}, {} force evaluations, {:.3g} grain-steps/s ({:.3g} effective)\n",
                   d("energy_drift_rel"), d("energy_drift_rel_max"), d("ground_state_residual"), arrival, stepping,
                   j.value("force_evaluations", 0L), d("grain_steps_per_s"), d("grain_steps_per_s_effective"));
  if (j.contains("error_estimate") && j["error_estimate"].is_object() && j["error_estimate"].contains("depths"))
    for (const auto& row : j["error_estimate"]["depths"])
      if (row["t"].is_number() && row["error"].is_number())
        s += fmt::format("    arrival at z = {:>5g}: t = {:.6f} ± {:.1e}\n", row["depth"].get<double>(), row["t"].get<double>(),
                         row["error"].get<double>());
  if (j.contains("sideways_kinetic_max")) {
    // Voids and mass defects make the lattice asymmetric: they scatter the pulse sideways by design,
    // so sideways motion there is physics, not the round-off instability of the pristine lattice.
    const bool disordered = j.contains("defects") && j["defects"].is_object() &&
                            (j["defects"].value("voids", 0) > 0 || j["defects"].value("mass_defects", 0) > 0);
    if (j["symmetry_broken_time"].is_number() && disordered)
      s += fmt::format("  sideways motion from t = {:.4g} (max {:.2e} of the injected energy), expected: the defects scatter "
                       "the pulse sideways\n",
                       j["symmetry_broken_time"].get<double>(), d("sideways_kinetic_max_rel"));
    else if (j["symmetry_broken_time"].is_number())
      s += fmt::format("  SYMMETRY LOST: the {}s moved sideways from t = {:.4g} (sideways kinetic energy > 1e-3 of the injected "
                       "energy; max {:.2e} of it): results after that time mix in sideways motion\n",
                       layer, j["symmetry_broken_time"].get<double>(), d("sideways_kinetic_max_rel"));
    else
      s += fmt::format("  symmetry: {}s stayed symmetric (sideways kinetic energy max {:.2e} of the injected energy)\n",
                       layer, d("sideways_kinetic_max_rel"));
  }
  if (j.contains("warnings"))
    for (const auto& w : j["warnings"]) s += fmt::format("  warning: {}\n", w.get<std::string>());
  for (const auto& o : j["outputs"])
    s += fmt::format("  {}: {} frames → {}  (render {:.1f} ms/frame, encode {:.1f} ms/frame)\n", o["kind"].get<std::string>(),
                     o["frames"].get<long>(), o["path"].get<std::string>(), o["render_ms_per_frame"].get<double>(),
                     o["encode_ms_per_frame"].get<double>());
  if (j.contains("output_errors"))
    for (const auto& e : j["output_errors"])
      s += fmt::format("  FAILED output: {}: {}\n", e["output"].get<std::string>(), e["error"].get<std::string>());
  if (j.contains("frames_delay"))
    s += fmt::format("  frames held the run back {:.2f} s (the stepper waited {:.2f} s for the drawing thread, then {:.2f} s "
                     "to finish the outputs)\n",
                     j["frames_delay"]["stepper_waited_s"].get<double>() + j["frames_delay"]["finishing_s"].get<double>(),
                     j["frames_delay"]["stepper_waited_s"].get<double>(), j["frames_delay"]["finishing_s"].get<double>());
  return s;
}

}  // namespace gp
