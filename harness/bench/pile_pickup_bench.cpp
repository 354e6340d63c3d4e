// The whole pick-up grasp selection of seed 002 §III (table plane, ridges, graspability, segmentation,
// region order, reachability) on the CloPeMa polo-shirt depth frame (or the generated frame when it is
// absent), 640×480, depth only (segments from the height map), with the ridge filter on each backend.
#include <benchmark/benchmark.h>

#include <string>

#include "weft/engine/pickup/pile_pickup.hpp"
#include "weft/harness/bench/bench.hpp"
#include "weft/harness/common/depth_input.hpp"
#include "weft/kernels/registry.hpp"

namespace weft::harness {
namespace {

void select_grasps(benchmark::State& state, Backend backend, const engine::DepthFrame* frame, int threads) {
  ExecutionContext ctx;
  ctx.backend = backend;
  ctx.threads = threads;
  std::size_t grasps = engine::select_pile_grasps(*frame, {}, {}, ctx).grasps.size();  // warm-up
  for (auto _ : state) {
    const engine::PileGraspSelection s = engine::select_pile_grasps(*frame, {}, {}, ctx);
    grasps = s.grasps.size();
    benchmark::DoNotOptimize(grasps);
  }
  state.counters["grasps"] = static_cast<double>(grasps);
}

}  // namespace

void register_pile_pickup_benchmarks() {
  static const engine::DepthFrame frame = [] {
    engine::DepthFrame f;
    f.depth = load_depth_input("", 640, 480, 1).depth;
    return f;
  }();
  for (int threads : {1, 2}) {
    benchmark::RegisterBenchmark(("pile_grasp_point/simd/640x480/clopema/threads:" + std::to_string(threads)).c_str(),
                                 select_grasps, Backend::simd, &frame, threads)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  benchmark::RegisterBenchmark("pile_grasp_point/reference/640x480/clopema/threads:1", select_grasps,
                               Backend::reference, &frame, 1)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
}

}  // namespace weft::harness
