// What a 3D frame costs against a 2D one, measured in one run: 1280×720, a 2D column
// W = 8, H = 2000 and a 3D column 8 × 8 × 2000 (synthetic snapshots with the same pulse),
// kinetic and total-force colouring. Rounds alternate 2D and 3D so a load that changes
// during the run hits both; prints per-case medians (ms) and the median of the per-round
// 3D/2D ratios, for the draw list alone and for the whole frame (build + rasterise + read back).
//
//   build/render/render_3d_bench [ROUNDS]      (default 41)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "draw_list.hpp"
#include "frame_renderer.hpp"
#include "synthetic_snapshot.hpp"

using namespace gp::render;
using Clock = std::chrono::steady_clock;

namespace {

gp::ColumnSnapshot column(int dimension) {
  SyntheticColumn spec;
  spec.dimension = dimension;
  spec.width = 8;
  spec.breadth = 8;
  spec.rows = 2000;
  spec.pulse_depth = 800;
  return synthetic_snapshot(spec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

template <class F>
double ms(F&& f) {
  const auto t0 = Clock::now();
  f();
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 41;
  gp::ColumnSnapshot snap[2] = {column(2), column(3)};
  std::printf("1280x720, W = 8, H = 2000 (2D) and 8 x 8 x 2000 (3D), %d rounds, medians\n", rounds);
  std::printf("%-12s %-6s %12s %12s %12s\n", "colouring", "part", "2D ms", "3D ms", "3D/2D");
  for (gp::Colouring c : {gp::Colouring::Kinetic, gp::Colouring::ForceTotal}) {
    ViewOptions v;
    v.colouring = c;
    FrameRenderer renderer[2] = {FrameRenderer(v), FrameRenderer(v)};
    DrawList list;
    std::vector<double> build[2], frame[2], build_ratio, frame_ratio;
    for (int k = 0; k < 2; ++k) renderer[k].render(snap[k]);  // warm up: context, shader, buffers
    for (int r = 0; r < rounds; ++r) {
      double b[2], f[2];
      for (int k = 0; k < 2; ++k) {
        b[k] = ms([&] { build_draw_list(snap[k], v, list); });
        snap[k].time += 1;  // defeat the renderer's same-snapshot cache
        f[k] = ms([&] { (void)renderer[k].render(snap[k]).pixels.data(); });
        build[k].push_back(b[k]);
        frame[k].push_back(f[k]);
      }
      build_ratio.push_back(b[1] / b[0]);
      frame_ratio.push_back(f[1] / f[0]);
    }
    const char* name = c == gp::Colouring::Kinetic ? "kinetic" : "force_total";
    std::printf("%-12s %-6s %12.3f %12.3f %12.2f\n", name, "build", median(build[0]), median(build[1]),
                median(build_ratio));
    std::printf("%-12s %-6s %12.3f %12.3f %12.2f\n", name, "frame", median(frame[0]), median(frame[1]),
                median(frame_ratio));
  }
  return 0;
}
