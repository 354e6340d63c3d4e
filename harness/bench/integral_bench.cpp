// Integral-image benchmarks: weft's three backends against 13 (or 41) calls of cv::integral on the same
// float data, float -> double sums as FINDDD uses them.
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "weft/harness/bench/bench.hpp"
#include "weft/harness/check/random_cases.hpp"
#include "weft/kernels/integral.hpp"
#include "weft/kernels/registry.hpp"

namespace weft::harness {
namespace {

struct Shape {
  int width;
  int height;
  int planes;
};

Image<float> random_planes(const Shape& shape) {
  CaseRandom random(42);
  Image<float> image(shape.width, shape.height, shape.planes);
  for (int p = 0; p < shape.planes; ++p) {
    for (int y = 0; y < shape.height; ++y) {
      for (int x = 0; x < shape.width; ++x) image.at(x, y, p) = static_cast<float>(random.unit());
    }
  }
  return image;
}

std::string name(const std::string& who, const Shape& s, int threads) {
  return "integral/" + who + "/" + std::to_string(s.width) + "x" + std::to_string(s.height) +
         "/planes:" + std::to_string(s.planes) + "/threads:" + std::to_string(threads);
}

void set_counters(benchmark::State& state, const Shape& s) {
  const double pixels = static_cast<double>(s.width) * s.height * s.planes;
  state.counters["pixels_per_second"] = benchmark::Counter(pixels, benchmark::Counter::kIsIterationInvariantRate);
  // Bytes the kernel must move at least: the float input read once and the double table written once.
  const double bytes =
      pixels * sizeof(float) + static_cast<double>(s.width + 1) * (s.height + 1) * s.planes * sizeof(double);
  state.counters["bytes_per_second"] =
      benchmark::Counter(bytes, benchmark::Counter::kIsIterationInvariantRate, benchmark::Counter::OneK::kIs1024);
}

void weft_backend(benchmark::State& state, Backend backend, Shape shape, int threads) {
  const Image<float> input = random_planes(shape);
  Image<double> table(shape.width + 1, shape.height + 1, shape.planes);
  ExecutionContext ctx;
  ctx.backend = backend;
  ctx.threads = threads;
  integral::compute(input.view(), table.view(), ctx);  // warm-up: OpenCL builds its program on first use
  for (auto _ : state) {
    integral::compute(input.view(), table.view(), ctx);
    benchmark::DoNotOptimize(table.data());
    benchmark::ClobberMemory();
  }
  set_counters(state, shape);
}

// The peer: one cv::integral call per plane, as a caller without a multi-plane kernel would write it.
void opencv_peer(benchmark::State& state, Shape shape, int threads) {
  const Image<float> input = random_planes(shape);
  std::vector<cv::Mat> planes;
  std::vector<cv::Mat> tables(shape.planes);
  for (int p = 0; p < shape.planes; ++p) {
    planes.emplace_back(shape.height, shape.width, CV_32F, const_cast<float*>(input.view().row(0, p)));
    tables[p].create(shape.height + 1, shape.width + 1, CV_64F);
  }
  const int previous_threads = cv::getNumThreads();
  cv::setNumThreads(threads);
  for (auto _ : state) {
    for (int p = 0; p < shape.planes; ++p) cv::integral(planes[p], tables[p], CV_64F);
    benchmark::DoNotOptimize(tables.back().data);
    benchmark::ClobberMemory();
  }
  cv::setNumThreads(previous_threads);
  set_counters(state, shape);
}

}  // namespace

void register_integral_benchmarks() {
  const bool opencl_usable = backend_status(HotPath::integral, Backend::opencl).usable;
  const int all_cores = resolved_threads(ExecutionContext{});
  for (const Shape size : {Shape{640, 480, 1}, Shape{1280, 960, 1}, Shape{1920, 1080, 1}}) {
    for (int planes : {1, 13, 41}) {
      const Shape shape{size.width, size.height, planes};
      benchmark::RegisterBenchmark(name("reference", shape, 1).c_str(), weft_backend, Backend::reference, shape, 1)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
      for (int threads : {1, 2}) {
        benchmark::RegisterBenchmark(name("simd", shape, threads).c_str(), weft_backend, Backend::simd, shape, threads)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
        benchmark::RegisterBenchmark(name("opencv", shape, threads).c_str(), opencv_peer, shape, threads)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
      }
      // POCL's CPU device runs on every core; its thread count is fixed when the device starts.
      if (opencl_usable) {
        benchmark::RegisterBenchmark(name("opencl", shape, all_cores).c_str(), weft_backend, Backend::opencl, shape,
                                     all_cores)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
      }
    }
  }
}

}  // namespace weft::harness
