// Google Benchmark: the step kernels on whole columns (active region off, so
// every free grain is integrated every step), reported as grain-steps/s.
//
//   ./build/bench/bench_step                                  # everything
//   ./build/bench/bench_step --benchmark_filter='Lattice/8/10000' --benchmark_repetitions=5
//
// Arguments: 1D  /grains[/threads];  2D  /width/rows/threads;  3D  /width/breadth/layers/threads. Single-thread
// rates are per CPU second of the benchmark thread (the machine is shared, and
// wall time would measure the neighbours); team rates are per wall second. The column carries a weak
// pulse (v = 0.01 on the top grain/row) like the default scene; the cost of a
// step does not depend on where the pulse is when every grain is integrated.
// cycles/grain is the same rate at an assumed core clock of 3.2 GHz (issue 21's machine:
// the clock is not measured here), for comparing with the sqrt/division bound.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <vector>

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include "builder/ground_state.hpp"
#include "kinds/column_kind.hpp"
#include "model/column.hpp"
#include "scene/scene.hpp"
#include "stepper/stepper.hpp"

namespace {

using namespace gp;

struct Column {
  Scene scene;
  ColumnModel model;
  ColumnState state;
};

Column make_column(std::vector<std::string> overrides) {
  Column c;
  overrides.insert(overrides.begin(), {"run.until_depth=10", "analysis.fit_from=2", "analysis.fit_to=8"});
  c.scene = parse_scene(default_scene_text(), "<bench>", overrides);
  c.model = column_kind(c.scene.column.dimension).build_pristine(c.scene);
  c.state = make_rest_state(c.model);
  const int per_layer = c.model.layer_size(), top = c.model.rows - 1;
  for (int j = 0; j < per_layer; ++j) c.state.vz[std::size_t(top) * per_layer + j] = -c.scene.impulse.velocity;
  return c;
}

// FTZ/DAZ as in Simulation::advance.
struct FlushDenormals {
#if defined(__SSE__)
  unsigned saved = _mm_getcsr();
  FlushDenormals() { _mm_setcsr(saved | 0x8040); }
  ~FlushDenormals() { _mm_setcsr(saved); }
#endif
};

// pass_steps = 0: one step() per iteration; else one step_many(pass_steps) (temporal blocking in 1D).
void run_steps(benchmark::State& st, Column& c, StepConfig cfg, int pass_steps = 0) {
  FlushDenormals ftz;
  Stepper stepper(c.model, cfg);
  stepper.prepare(c.state);
  for (auto _ : st) {
    if (pass_steps == 0)
      stepper.step(c.state);
    else
      stepper.step_many(c.state, pass_steps);
    benchmark::DoNotOptimize(c.state.uz.data());
  }
  const double grains = double(c.model.free_grain_count()) * std::max(1, pass_steps);
  st.counters["grain_steps/s"] = benchmark::Counter(grains * double(st.iterations()), benchmark::Counter::kIsRate);
  constexpr double kClockHz = 3.2e9;
  st.counters["cycles/grain"] =
      benchmark::Counter(grains * double(st.iterations()) / kClockHz, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  st.counters["threads_used"] = stepper.last_team_size();
  st.counters["pass_steps"] = stepper.last_pass_steps();
  st.SetLabel(stepper.kernel_name());
}

// 1D chain, n = 5/2, a = 1e4, dt = 1e-3: /grains
// a = 1e5 keeps the deepest overlap below r_c/2 for a million grains (a = 1e4 would not).
std::vector<std::string> chain_keys(long grains) {
  return {"column.grains=" + std::to_string(grains), grains > 100000 ? "physics.a=1e5" : "physics.a=1e4"};
}

void BM_Chain(benchmark::State& st) {
  Column c = make_column(chain_keys(st.range(0)));
  run_steps(st, c, {Method::Verlet, 1e-3, false, 32, 1});
}
BENCHMARK(BM_Chain)->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000);

// 1D chain on a team: /grains/threads
void BM_ChainThreads(benchmark::State& st) {
  Column c = make_column(chain_keys(st.range(0)));
  run_steps(st, c, {Method::Verlet, 1e-3, false, 32, int(st.range(1))});
}
BENCHMARK(BM_ChainThreads)->Args({10000, 1})->Args({10000, 2})->Args({100000, 1})->Args({100000, 2})->Args({1000000, 1})->Args({1000000, 2})->UseRealTime()->MeasureProcessCPUTime();

// 1D chain in multi-step passes (Stepper::step_many, stepper/chain_blocked.hpp), the
// default pass depth; one iteration is one pass: /grains
StepConfig blocked_config(int threads) {
  StepConfig cfg{Method::Verlet, 1e-3, false, 32, threads};
  return cfg;
}
void BM_ChainBlocked(benchmark::State& st) {
  Column c = make_column(chain_keys(st.range(0)));
  const StepConfig cfg = blocked_config(1);
  run_steps(st, c, cfg, cfg.chain_pass_steps);
}
BENCHMARK(BM_ChainBlocked)->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000);

// The same on a team (per wall second, as BM_ChainThreads): /grains/threads
void BM_ChainBlockedThreads(benchmark::State& st) {
  Column c = make_column(chain_keys(st.range(0)));
  const StepConfig cfg = blocked_config(int(st.range(1)));
  run_steps(st, c, cfg, cfg.chain_pass_steps);
}
BENCHMARK(BM_ChainBlockedThreads)->Args({10000, 1})->Args({10000, 2})->Args({100000, 1})->Args({100000, 2})
    ->Args({1000000, 1})->Args({1000000, 2})->UseRealTime()->MeasureProcessCPUTime();

// Choosing the pass depth: /grains/pass_steps/threads
void BM_ChainBlockedDepth(benchmark::State& st) {
  Column c = make_column(chain_keys(st.range(0)));
  StepConfig cfg = blocked_config(int(st.range(2)));
  cfg.chain_pass_steps = int(st.range(1));
  run_steps(st, c, cfg, cfg.chain_pass_steps);
}
BENCHMARK(BM_ChainBlockedDepth)->ArgsProduct({{1000000}, {2, 3, 4, 8, 16, 32, 64}, {1}});
BENCHMARK(BM_ChainBlockedDepth)->ArgsProduct({{10000, 100000}, {2}, {1}});
BENCHMARK(BM_ChainBlockedDepth)->ArgsProduct({{1000000}, {2, 8, 32}, {2}})->UseRealTime()->MeasureProcessCPUTime();

// What a pass costs beside its square roots: the same chain under other force laws
// (n = 2: linear, no root; 2.5: Hertz, one root per contact; 3: quadratic): /grains/(10 n)
void BM_ChainBlockedLaw(benchmark::State& st) {
  std::vector<std::string> keys = chain_keys(st.range(0));
  keys.push_back("physics.n=" + std::to_string(double(st.range(1)) / 10.0));
  Column c = make_column(keys);
  const StepConfig cfg = blocked_config(1);
  run_steps(st, c, cfg, cfg.chain_pass_steps);
}
BENCHMARK(BM_ChainBlockedLaw)->ArgsProduct({{1000000}, {20, 25, 30}});

// 2D lattice, row kernel: /width/rows/threads
void BM_Lattice(benchmark::State& st) {
  Column c = make_column({"column.dimension=2", "column.width=" + std::to_string(st.range(0)),
                          "column.grains=" + std::to_string(st.range(1))});
  run_steps(st, c, {Method::Verlet, 1e-3, false, 32, int(st.range(2))});
}
BENCHMARK(BM_Lattice)->Args({8, 500, 1})->Args({8, 2000, 1})->Args({8, 10000, 1})->Args({32, 2000, 1})->Args({128, 500, 1});
// Threads: wall-clock rates (CPU time of the calling thread would hide the helpers' work).
BENCHMARK(BM_Lattice)->Args({8, 10000, 1})->Args({8, 10000, 2})->UseRealTime()->MeasureProcessCPUTime();

// 2D lattice, general contact-list kernel (the reference; what the row kernel replaced): /width/rows
void BM_LatticeContactList(benchmark::State& st) {
  Column c = make_column({"column.dimension=2", "column.width=" + std::to_string(st.range(0)),
                          "column.grains=" + std::to_string(st.range(1))});
  StepConfig cfg{Method::Verlet, 1e-3, false, 32, 1};
  cfg.force_contact_list = true;
  run_steps(st, c, cfg);
}
BENCHMARK(BM_LatticeContactList)->Args({8, 2000});

// 3D fcc column, n = 5/2: the layer kernel (W = 8) or, for other widths, the contact list: /width/breadth/layers/threads
std::vector<std::string> column_3d_keys(const benchmark::State& st) {
  return {"column.dimension=3", "column.width=" + std::to_string(st.range(0)), "column.breadth=" + std::to_string(st.range(1)),
          "column.grains=" + std::to_string(st.range(2))};
}
void BM_Layers(benchmark::State& st) {
  Column c = make_column(column_3d_keys(st));
  run_steps(st, c, {Method::Verlet, 1e-3, false, 32, int(st.range(3))});
}
BENCHMARK(BM_Layers)->Args({8, 8, 1000, 1})->Args({16, 16, 1000, 1});
BENCHMARK(BM_Layers)->Args({8, 8, 1000, 1})->Args({8, 8, 1000, 2})->UseRealTime()->MeasureProcessCPUTime();

// 3D, the general contact-list kernel (the reference the layer kernel replaced): /width/breadth/layers/threads
void BM_LayersContactList(benchmark::State& st) {
  Column c = make_column(column_3d_keys(st));
  StepConfig cfg{Method::Verlet, 1e-3, false, 32, 1};
  cfg.force_contact_list = true;
  run_steps(st, c, cfg);
}
BENCHMARK(BM_LayersContactList)->Args({8, 8, 1000, 1});

// Gear predictor–corrector on the default 1D chain and a 2D column.
void BM_Gear3(benchmark::State& st) {
  const int dim = int(st.range(0));
  Column c = make_column({"column.dimension=" + std::to_string(dim), dim == 1 ? "column.grains=10000" : "column.grains=2000"});
  run_steps(st, c, {Method::Gear3, 1e-3, false, 32, 1});
}
BENCHMARK(BM_Gear3)->Arg(1)->Arg(2);

}  // namespace

BENCHMARK_MAIN();
