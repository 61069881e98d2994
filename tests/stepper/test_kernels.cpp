// The lattice row kernel against the general contact-list kernel.
#include <catch2/catch.hpp>

#include <random>

#include "columns.hpp"

using namespace gp;

namespace {

// Random displacements (~1e-3, far larger than a weak pulse's) on every free grain.
ColumnState scrambled_state(const ColumnModel& m, unsigned seed) {
  ColumnState s = make_rest_state(m);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  for (std::size_t i = 0; i < m.grain_count(); ++i) {
    if (m.inv_mass[i] == 0.0) continue;
    s.ux[i] = u(rng);
    s.uz[i] = u(rng);
  }
  return s;
}

struct LawCase {
  const char* n;
  const char* a;
};
const LawCase kLaws[] = {{"2", "1e4"}, {"2.5", "1e4"}, {"3", "1e4"}, {"6", "1e8"}, {"2.7", "1e4"}};

}  // namespace

TEST_CASE("The lattice row kernel gives the contact-list kernel's accelerations bit for bit") {
  test::FlushDenormals ftz;
  for (const auto& law : kLaws)
    for (int variant = 0; variant < 3; ++variant) {
      // 0: pristine; 1: voids (irregular rows, missing bonds); 2: voids and a static residual force.
      ColumnModel m = test::column_model({"column.dimension=2", "column.width=8", "column.grains=120",
                                          std::string("physics.n=") + law.n, std::string("physics.a=") + law.a});
      if (variant >= 1) test::punch_voids(m, test::void_sites(m, m.rows));
      if (variant == 2) {
        m.residual_fx.assign(m.grain_count(), 0.0);
        m.residual_fz.assign(m.grain_count(), 0.0);
        for (std::size_t i = m.width; i < m.grain_count(); i += 5) {
          m.residual_fx[i] = 1e-7 * double(i % 7);
          m.residual_fz[i] = -1e-7 * double(i % 3);
        }
      }
      StepConfig lattice{Method::Verlet, 1e-3, false, 32, 1};
      StepConfig reference = lattice;
      reference.force_contact_list = true;
      Stepper fast(m, lattice), slow(m, reference);
      INFO("n = " << law.n << ", variant " << variant << ": " << fast.kernel_name());
      REQUIRE(fast.kernel_name() == "lattice rows");
      REQUIRE(slow.kernel_name().rfind("contact list", 0) == 0);

      ColumnState a = scrambled_state(m, 7), b = a;
      fast.compute_accelerations(a, 1);
      slow.compute_accelerations(b, 1);
      // Rows ≥ 1: the contact-list kernel also writes zeros into the fixed bottom row.
      const std::size_t from = m.width;
      CHECK(test::same_bits(a.ax, b.ax, from));
      CHECK(test::same_bits(a.az, b.az, from));
      // The comparison is not between zeros: the scrambled state has real forces.
      double amax = 0;
      for (std::size_t i = from; i < m.grain_count(); ++i) amax = std::max(amax, std::fabs(a.az[i]));
      CHECK(amax > 1e-2);
    }
}

TEST_CASE("The lattice row kernel's trajectory equals the contact-list kernel's bit for bit") {
  test::FlushDenormals ftz;
  for (Method method : {Method::Verlet, Method::Gear3}) {
    ColumnModel m = test::column_model({"column.dimension=2", "column.width=8", "column.grains=300"});
    test::punch_voids(m, test::void_sites(m, m.rows));
    auto run = [&](bool contact_list) {
      StepConfig cfg{method, 2e-3, true, 32, 1};
      cfg.force_contact_list = contact_list;
      Stepper st(m, cfg);
      ColumnState s = make_rest_state(m);
      test::asymmetric_kick(m, s, 0.05);
      st.prepare(s);
      for (int k = 0; k < 1500; ++k) st.step(s);
      return s;
    };
    ColumnState a = run(false), b = run(true);
    INFO(method_name(method));
    CHECK(state_hash(a) == state_hash(b));
    double vx = 0;  // the asymmetric kick did set the lattice moving sideways
    for (double x : a.vx) vx = std::max(vx, std::fabs(x));
    CHECK(vx > 1e-4);
  }
}

TEST_CASE("A model whose contacts are not lattice bonds falls back to the contact-list kernel") {
  ColumnModel m = test::column_model({"column.dimension=2", "column.width=8", "column.grains=20"});
  // A long-range contact no lattice slot can hold.
  m.ca.push_back(8);
  m.cb.push_back(8 * 5 + 3);
  for (auto* v : {&m.d0x, &m.d0z, &m.r0, &m.delta0, &m.f0, &m.f0x, &m.f0z}) v->push_back(v == &m.r0 ? 4.0 : 0.0);
  m.contact_row_begin.back()++;
  Stepper st(m, {Method::Verlet, 1e-3, false, 32, 2});
  CHECK(st.kernel_name().rfind("contact list: contact", 0) == 0);
}
