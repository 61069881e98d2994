#include "stepper/dopri5.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <boost/numeric/odeint.hpp>
#include <fmt/format.h>

#include "run/simulation.hpp"
#include "stepper/stepper.hpp"

namespace gp {

namespace odeint = boost::numeric::odeint;
using StateVec = std::vector<double>;
using Dopri = odeint::runge_kutta_dopri5<StateVec>;
using Controlled = odeint::controlled_runge_kutta<Dopri>;

struct Dopri5Integrator::Impl {
  const ColumnModel& m;
  double eps_abs, omega;
  bool active_region;
  int margin;
  // Rebuilt whenever the state vector changes size: odeint's default (initially_) resizers size their
  // buffers only once.
  std::unique_ptr<Controlled> controller;
  StateVec y;
  int lo = -1;       // first row of the current state vector
  std::size_t first = 0, count = 0;  // grain range [first, first + count)

  Impl(const ColumnModel& model, double tol, double v_scale, double omega_ref, bool active, int mg)
      : m(model),
        eps_abs(tol * v_scale),
        // A power of two, so that u = y/ω and y = ω·u are exact both ways: a state
        // gathered again from the column (after a checkpoint) is bit for bit the same y.
        omega(std::exp2(std::round(std::log2(omega_ref)))),
        active_region(active),
        margin(mg) {}

  void new_controller() {
    using Checker = odeint::default_error_checker<double, Controlled::algebra_type, Controlled::operations_type>;
    controller = std::make_unique<Controlled>(Checker(eps_abs, 0.0));
  }

  int parts() const { return m.dimension == 2 ? 2 : 1; }

  // y = [ω uz, ω ux, vz, vx] over grains [first, first + count).
  void gather(const ColumnState& s) {
    const std::size_t n = count;
    y.assign(2 * parts() * n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      y[k] = omega * s.uz[first + k];
      y[parts() * n + k] = s.vz[first + k];
      if (parts() == 2) {
        y[n + k] = omega * s.ux[first + k];
        y[3 * n + k] = s.vx[first + k];
      }
    }
  }
  void scatter_positions(const StateVec& x, ColumnState& s) const {
    const std::size_t n = count;
    const double inv = 1.0 / omega;
    for (std::size_t k = 0; k < n; ++k) s.uz[first + k] = x[k] * inv;
    if (parts() == 2)
      for (std::size_t k = 0; k < n; ++k) s.ux[first + k] = x[n + k] * inv;
  }
  void scatter(const StateVec& x, ColumnState& s) const {
    scatter_positions(x, s);
    const std::size_t n = count;
    for (std::size_t k = 0; k < n; ++k) s.vz[first + k] = x[parts() * n + k];
    if (parts() == 2)
      for (std::size_t k = 0; k < n; ++k) s.vx[first + k] = x[3 * n + k];
  }

  // Rows [lo, lo + 8) exactly at rest in the odeint state.
  bool edge_quiet(int rows_needed) const {
    const int W = m.width;
    const std::size_t n = count;
    const int top = std::min(lo + rows_needed, m.rows);
    for (int r = lo; r < top; ++r)
      for (int j = 0; j < W; ++j) {
        const std::size_t k = std::size_t(r) * W + j - first;
        for (int p = 0; p < 2 * parts(); ++p)
          if (y[p * n + k] != 0.0) return false;
      }
    return true;
  }

  // (Re)builds y for rows >= new_lo. Growing keeps the old entries bit for bit and adds zeros for the
  // new rows (at rest by construction): a round trip through s (ω·(y/ω)) would change the last bits.
  void rebuild(const ColumnState& s, int new_lo) {
    const bool extend = !y.empty() && new_lo < lo;
    const std::size_t old_count = count;
    const StateVec old = extend ? y : StateVec{};
    lo = new_lo;
    first = first_grain_of_row(m, lo);
    count = m.grain_count() - first;
    if (extend) {
      const std::size_t added = count - old_count;
      y.assign(2 * parts() * count, 0.0);
      for (int p = 0; p < 2 * parts(); ++p)
        std::copy(old.begin() + p * old_count, old.begin() + (p + 1) * old_count, y.begin() + p * count + added);
    } else {
      gather(s);
    }
    new_controller();
  }
};

Dopri5Integrator::Dopri5Integrator(const ColumnModel& m, double tolerance, double v_scale, double omega_ref,
                                   bool active_region, int margin)
    : impl_(std::make_unique<Impl>(m, tolerance, v_scale, omega_ref, active_region, margin)) {}
Dopri5Integrator::~Dopri5Integrator() = default;

std::int64_t Dopri5Integrator::advance(Stepper& st, ColumnState& s, int& lo, double dt) {
  Impl& I = *impl_;
  const std::int64_t evals0 = counters_.evaluations;
  if (I.lo != lo) I.rebuild(s, lo);
  double& proposal = s.substep;  // the controller's proposed substep, kept across intervals
  if (proposal <= 0) proposal = dt;

  auto system = [&](const StateVec& x, StateVec& dxdt, double) {
    const std::size_t n = I.count;
    I.scatter_positions(x, s);
    st.compute_accelerations(s, I.lo);
    ++counters_.evaluations;
    dxdt.resize(x.size());
    const int P = I.parts();
    for (std::size_t k = 0; k < P * n; ++k) dxdt[k] = I.omega * x[P * n + k];
    for (std::size_t k = 0; k < n; ++k) dxdt[P * n + k] = s.az[I.first + k];
    if (P == 2)
      for (std::size_t k = 0; k < n; ++k) dxdt[3 * n + k] = s.ax[I.first + k];
  };

  const int quiet_rows = 8;
  double t = 0.0;
  int guard = 0;
  std::int64_t substeps = 0;
  for (;;) {
    if (I.active_region && I.lo > 1 && !I.edge_quiet(quiet_rows)) {
      I.rebuild(s, std::max(1, I.lo - I.margin));
      continue;
    }
    const bool last = t + proposal >= dt;
    double h = last ? dt - t : proposal;
    const double h_tried = h;
    if (I.controller->try_step(system, I.y, t, h) == odeint::success) {
      ++counters_.accepted;
      counters_.smallest = counters_.accepted == 1 ? h_tried : std::min(counters_.smallest, h_tried);
      counters_.largest = std::max(counters_.largest, h_tried);
      // A substep clipped to land on dt says nothing about the next one: keep the previous proposal.
      if (!last || h < proposal) proposal = h;
      guard = 0;
      if (last) break;  // landed on dt (t is not compared: its rounding could leave a sliver)
      if (++substeps > 10000000)
        throw NumericalFailure(fmt::format(
            "dopri5: more than 1e7 substeps in one interval of {:.3g} (substep {:.3g}): the problem is too stiff for "
            "integrator.tolerance = {:g}; raise it or use verlet/yoshida4",
            dt, proposal, I.eps_abs));
    } else {
      ++counters_.rejected;
      proposal = h;
      if (++guard > 200 || !(h > 1e-14 * dt))
        throw NumericalFailure(fmt::format(
            "dopri5: the error controller rejected {} substeps in a row (substep {:.3g}): the state is not smooth "
            "(blow-up or overlap beyond r_c/2?); raise integrator.tolerance or check the scene",
            guard, h));
    }
  }
  I.scatter(I.y, s);
  st.compute_accelerations(s, I.lo);  // accelerations of the final state, for observers and the edge test
  ++counters_.evaluations;
  if (I.active_region) s.active_from = std::min(s.active_from, I.lo);
  lo = I.lo;
  return counters_.evaluations - evals0;
}

}  // namespace gp
