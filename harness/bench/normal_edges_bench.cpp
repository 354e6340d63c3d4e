// Normal-based edge detection benchmarks: weft's three backends on the same 640×480 input, the CloPeMa
// polo-shirt depth frame (or the generated frame when it is absent) repeated as k = 3 frames with their own
// sensor-like noise, spatial radius 1. No library computes this function, so there is no peer here.
#include <benchmark/benchmark.h>

#include <string>

#include "weft/harness/bench/bench.hpp"
#include "weft/harness/common/depth_input.hpp"
#include "weft/kernels/normal_edges.hpp"
#include "weft/kernels/registry.hpp"

namespace weft::harness {
namespace {

constexpr int bench_width = 640;
constexpr int bench_height = 480;
constexpr int bench_frames = 3;

Image<float> depth_sequence() {
  return noisy_depth_sequence(load_depth_input("", bench_width, bench_height, 1).depth.view(), bench_frames, 4);
}

CameraIntrinsics bench_camera() {
  CameraIntrinsics camera;
  camera.width = bench_width;
  camera.height = bench_height;
  return camera;
}

void weft_backend(benchmark::State& state, Backend backend, const Image<float>* frames, int threads) {
  ExecutionContext ctx;
  ctx.backend = backend;
  ctx.threads = threads;
  const normal_edges::Params params;
  Image<std::uint8_t> edges(frames->width(), frames->height());
  normal_edges::detect(frames->view(), bench_camera(), params, edges.view(), ctx);  // warm-up: OpenCL builds
  for (auto _ : state) {
    normal_edges::detect(frames->view(), bench_camera(), params, edges.view(), ctx);
    benchmark::DoNotOptimize(edges.data());
    benchmark::ClobberMemory();
  }
  long edge_pixels = 0;
  for (int y = 0; y < edges.height(); ++y)
    for (int x = 0; x < edges.width(); ++x) edge_pixels += edges.at(x, y) != 0 ? 1 : 0;
  state.counters["pixels_per_second"] = benchmark::Counter(static_cast<double>(edges.width()) * edges.height(),
                                                           benchmark::Counter::kIsIterationInvariantRate);
  state.counters["edge_px"] = static_cast<double>(edge_pixels);
}

std::string name(const std::string& who, int threads) {
  return "normal_edges/" + who + "/" + std::to_string(bench_width) + "x" + std::to_string(bench_height) + "/k" +
         std::to_string(bench_frames) + "_r1/threads:" + std::to_string(threads);
}

}  // namespace

void register_normal_edges_benchmarks() {
  static const Image<float> frames = depth_sequence();  // kept for the process: benchmarks run later
  benchmark::RegisterBenchmark(name("reference", 1).c_str(), weft_backend, Backend::reference, &frames, 1)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  for (int threads : {1, 2})
    benchmark::RegisterBenchmark(name("simd", threads).c_str(), weft_backend, Backend::simd, &frames, threads)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  // POCL's CPU device runs on every core; its thread count is fixed when the device starts.
  if (backend_status(HotPath::normal_edges, Backend::opencl).usable) {
    const int all_cores = resolved_threads(ExecutionContext{});
    benchmark::RegisterBenchmark(name("opencl", all_cores).c_str(), weft_backend, Backend::opencl, &frames, all_cores)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
}

}  // namespace weft::harness
