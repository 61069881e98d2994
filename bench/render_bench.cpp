// Renderer throughput at 1280×720 for a 2D column W = 8, H = 2000 with a
// Gaussian pulse (synthetic snapshot, no simulation core needed).
//
//   render_bench                       all cases
//   render_bench --benchmark_filter=Frame
//
// BM_BuildDrawList   snapshot → draw list only (pure C++)
// BM_Frame           build + rasterise (OSMesa/llvmpipe) + read back: the fps a movie renders at
//                    (arg = colouring: 0 kinetic, 1 total force, 2 dynamic force)
// BM_Frame10k        the same for H = 10 000 (the overview must keep this flat)
// BM_EncodeMp4       one frame through the yuv420p conversion + libx264 (default options)
// BM_WritePng        one frame through stb_image_write (atomic write)
#include <benchmark/benchmark.h>

#include <filesystem>

#include "draw_list.hpp"
#include "frame_renderer.hpp"
#include "mp4_encoder.hpp"
#include "png_writer.hpp"
#include "synthetic_snapshot.hpp"

using namespace gp::render;

namespace {

gp::ColumnSnapshot column(int rows) {
  SyntheticColumn spec;
  spec.width = 8;
  spec.rows = rows;
  spec.pulse_depth = 0.4 * rows;
  return synthetic_snapshot(spec);
}

ViewOptions view(gp::Colouring c = gp::Colouring::Kinetic) {
  ViewOptions v;
  v.width = 1280;
  v.height = 720;
  v.colouring = c;
  return v;
}

// Frames per second of wall time (the benchmarks use real time: llvmpipe
// rasterises on worker threads, so the calling thread's CPU time says little).
void fps_counter(benchmark::State& state) {
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_BuildDrawList(benchmark::State& state) {
  const auto snap = column(2000);
  const ViewOptions v = view(static_cast<gp::Colouring>(state.range(0)));
  DrawList list;
  for (auto _ : state) {
    build_draw_list(snap, v, list);
    benchmark::DoNotOptimize(list.column.disks.data());
  }
  fps_counter(state);
}
BENCHMARK(BM_BuildDrawList)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void frame_bench(benchmark::State& state, int rows) {
  auto snap = column(rows);
  FrameRenderer r(view(static_cast<gp::Colouring>(state.range(0))));
  for (auto _ : state) {
    snap.time += 1;  // defeat the renderer's same-snapshot cache
    benchmark::DoNotOptimize(r.render(snap).pixels.data());
  }
  fps_counter(state);
  state.SetLabel(r.describe());
}
void BM_Frame(benchmark::State& state) { frame_bench(state, 2000); }
void BM_Frame10k(benchmark::State& state) { frame_bench(state, 10000); }
BENCHMARK(BM_Frame)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Frame10k)->Arg(0)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_EncodeMp4(benchmark::State& state) {
  const auto snap = column(2000);
  FrameRenderer r(view());
  const RgbaImage& img = r.render(snap);
  const auto path = std::filesystem::temp_directory_path() / "gp_render_bench.mp4";
  {
    Mp4Encoder enc(path, img.width, img.height);
    for (auto _ : state) enc.add_frame(img.pixels.data());
    enc.finish();  // the flush is part of the cost
  }
  std::filesystem::remove(path);
  fps_counter(state);
}
BENCHMARK(BM_EncodeMp4)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WritePng(benchmark::State& state) {
  const auto snap = column(2000);
  FrameRenderer r(view());
  const RgbaImage& img = r.render(snap);
  const auto path = std::filesystem::temp_directory_path() / "gp_render_bench.png";
  for (auto _ : state) write_png(path, img);
  std::filesystem::remove(path);
  fps_counter(state);
}
BENCHMARK(BM_WritePng)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
