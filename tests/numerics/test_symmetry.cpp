// The 2D lattice's marginal stability (physics.md). In-row neighbours touch
// with zero force, so the bond network has floppy (mechanism) modes whose only
// stiffness is the geometric one of the compressed inter-row bonds,
// −(f/r)(I − n̂n̂ᵀ): negative, hence unstable. Our formulation keeps a
// symmetric lattice symmetric to the bit; a 1e-12 sideways perturbation grows
// at the rate of the most unstable mode of the linearised stiffness matrix
// (computed here independently with Eigen) until the in-row contacts stop it.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "run/time_step.hpp"
#include "sim_helpers.hpp"
#include "sinks/summary.hpp"

using namespace gp;
using Catch::Matchers::Contains;

namespace {

Scene lattice(int rows, std::vector<std::string> extra = {}) {
  std::vector<std::string> ov = {"column.dimension=2", "column.grains=" + std::to_string(rows),
                                 "run.until_depth=" + std::to_string(rows - 40), "analysis.fit_from=5",
                                 "analysis.fit_to=" + std::to_string((rows - 40) / 2)};
  ov.insert(ov.end(), extra.begin(), extra.end());
  return test::scene_with(ov);
}

// The most unstable mode of the linearised lattice: γ² = −λ_min of M^(-1/2) K M^(-1/2), K the ground state's
// stiffness matrix with K_c = k n̂n̂ᵀ − (f/r)(I − n̂n̂ᵀ) per contact (force on b = −K_c (u_b − u_a)), fixed row removed.
struct UnstableMode {
  double gamma = 0;       // amplitude growth rate (0 if stable)
  int unstable = 0;       // number of negative eigenvalues
  Eigen::VectorXd shape;  // [ux, uz] per free grain
};

UnstableMode unstable_mode(const ColumnModel& m) {
  const ContactLaw& law = m.law;
  const int free0 = m.width;  // grains of row 0 are fixed
  const int n = 2 * int(m.grain_count() - free0);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
  auto dof = [&](int g, int axis) { return 2 * (g - free0) + axis; };  // axis 0 = x, 1 = z
  for (std::size_t c = 0; c < m.contact_count(); ++c) {
    const double r = m.r0[c], k = law.stiffness(m.delta0[c]), f = law.force(m.delta0[c]);
    const double nn[2] = {m.d0x[c] / r, m.d0z[c] / r};
    const int a = m.ca[c], b = m.cb[c];
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        const double kc = k * nn[i] * nn[j] - (f / r) * ((i == j) - nn[i] * nn[j]);
        if (b >= free0) K(dof(b, i), dof(b, j)) += kc;
        if (a >= free0) K(dof(a, i), dof(a, j)) += kc;
        if (a >= free0 && b >= free0) K(dof(a, i), dof(b, j)) -= kc, K(dof(b, i), dof(a, j)) -= kc;
      }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(K / m.mass[free0]);  // pristine: equal masses
  UnstableMode u;
  for (int i = 0; i < n; ++i) u.unstable += es.eigenvalues()[i] < 0;
  if (es.eigenvalues()[0] < 0) u.gamma = std::sqrt(-es.eigenvalues()[0]);
  u.shape = es.eigenvectors().col(0);
  return u;
}

struct Growth {
  std::vector<double> t, side_ke;
};

// Stepper-level run (no impulse unless v > 0) from a random sideways displacement of amplitude noise.
Growth perturbed_run(const Scene& s, double noise, double v, double T) {
  ColumnModel m = build_lattice_2d(s);
  ColumnState st = make_rest_state(m);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-noise, noise);
  for (std::size_t i = 0; i < m.grain_count(); ++i)
    if (m.inv_mass[i] > 0) st.ux[i] = noise > 0 ? u(rng) : 0.0;
  for (int j = 0; j < m.width; ++j) st.vz[std::size_t(m.rows - 1) * m.width + j] = -v;
  const double dt = choose_time_step(m, s).dt;
  Stepper stepper(m, StepConfig{Method::Verlet, dt, false, 32});
  stepper.prepare(st);
  Growth g;
  const long every = std::max(1L, std::lround(0.25 / dt));
  for (long k = 1; k * dt <= T; ++k) {
    stepper.step(st);
    if (k % every == 0) g.t.push_back(st.time), g.side_ke.push_back(measure_energy(m, st).sideways_kinetic);
  }
  return g;
}

}  // namespace

TEST_CASE("A symmetric 2D lattice stays left–right symmetric to the bit, with and without an impulse") {
  for (double v : {0.0, 0.05}) {
    const Growth g = perturbed_run(lattice(120), 0.0, v, 20.0);
    double worst = 0;
    for (double e : g.side_ke) worst = std::max(worst, e);
    INFO("v = " << v);
    CHECK(worst == 0.0);
  }
  // Through the Simulation, with the summary saying so.
  Simulation sim(lattice(200, {"impulse.velocity=0.05"}));
  REQUIRE(test::run_to_end(sim) == "");
  for (double x : sim.state().ux) REQUIRE(x == 0.0);
  CHECK(sim.stats().sideways_ke_max == 0.0);
  CHECK_THAT(human_summary(make_summary(sim, "completed", 0.0)), Contains("rows stayed symmetric"));
}

TEST_CASE("The compacted lattice is linearly unstable, and the stepper grows its unstable mode at the predicted rate") {
  const Scene s = lattice(100);
  const ColumnModel m = build_lattice_2d(s);
  const UnstableMode u = unstable_mode(m);
  INFO(u.unstable << " unstable modes, γ = " << u.gamma);
  REQUIRE(u.gamma > 0);
  // Seed the mode at 1e-14: far below the in-row Hertz contacts' scale (their force a n δ^1.5 matches the
  // geometric one (f/r) δ at δ ~ (f/(a n r))² ~ 1e-9), so the dynamics is linear for several e-foldings.
  ColumnState st = make_rest_state(m);
  for (std::size_t g = m.width; g < m.grain_count(); ++g) {
    st.ux[g] = 1e-14 * u.shape[2 * (g - m.width)];
    st.uz[g] = 1e-14 * u.shape[2 * (g - m.width) + 1];
  }
  const double dt = choose_time_step(m, s).dt;
  Stepper stepper(m, StepConfig{Method::Verlet, dt, false, 32});
  stepper.prepare(st);
  auto amplitude = [&] {
    double a = 0;
    for (double x : st.ux) a = std::max(a, std::fabs(x));
    return a;
  };
  double a1 = 0, t1 = 0;
  for (long k = 1; k * dt <= 8.0; ++k) {
    stepper.step(st);
    if (a1 == 0 && st.time >= 2.0) a1 = amplitude(), t1 = st.time;
  }
  const double rate = std::log(amplitude() / a1) / (st.time - t1);
  INFO("simulated growth rate " << rate);
  CHECK(rate == Approx(u.gamma).epsilon(0.03));
}

TEST_CASE("A random 1e-12 sideways perturbation grows by orders of magnitude, then saturates at the in-row contacts") {
  for (double v : {0.0, 0.01}) {
    const Growth g = perturbed_run(lattice(200), 1e-12, v, 40.0);
    const double ke0 = g.side_ke.front(), ke_max = *std::max_element(g.side_ke.begin(), g.side_ke.end());
    // Growth rate of the sideways amplitude over the first decade-rich stretch: KE from 10× to 1e4× its start.
    double t_a = NAN, t_b = NAN;
    for (std::size_t i = 0; i < g.t.size(); ++i) {
      if (std::isnan(t_a) && g.side_ke[i] > 10 * ke0) t_a = g.t[i];
      if (std::isnan(t_b) && g.side_ke[i] > 1e4 * ke0) t_b = g.t[i];
    }
    REQUIRE(std::isfinite(t_b));
    const double rate = std::log(1e3) / (t_b - t_a) / 2.0;
    WARN("2D W = 8, H = 200, v = " << v << ": sideways KE " << ke0 << " → max " << ke_max << "; amplitude growth rate "
                                   << rate << " between t = " << t_a << " and " << t_b);
    CHECK(ke_max > 1e5 * ke0);
    // Saturation: the in-row Hertz contacts stop the growth near δ ~ (f/(a n r))² ~ 1e-9…1e-7 (measured KE ≈ 8e-13
    // without impulse). A passing pulse feeds the broken lattice more (measured 4.7e-9), still ≪ its own energy 4e-4.
    if (v == 0.0) CHECK(ke_max < 1e-11);
    else CHECK(ke_max < 1e-4 * 0.5 * 8 * v * v);
  }
}

TEST_CASE("A run whose rows lose their symmetry says so, with the time, in summary.json and the human summary") {
  // A deep lattice and a weak kick: the instability's saturated sideways energy outgrows 1e-3 of the injected energy.
  Simulation sim(lattice(600, {"impulse.velocity=3e-4", "impulse.sideways_noise=1e-12"}));
  REQUIRE(test::run_to_end(sim) == "");
  const auto st = sim.stats();
  INFO("sideways KE max " << st.sideways_ke_max / sim.injected_energy() << " of the injected energy");
  REQUIRE(st.symmetry_broken_time > 0);
  const auto j = make_summary(sim, "completed", 0.0);
  CHECK(j["symmetry_broken_time"].get<double>() == st.symmetry_broken_time);
  CHECK_THAT(human_summary(j), Contains("SYMMETRY LOST") && Contains(fmt::format("t = {:.4g}", st.symmetry_broken_time)));
}
