// Ridge-filter benchmarks: weft's three backends (4 scales) beside OpenCV's single-scale
// cv::ximgproc::RidgeDetectionFilter and the Gaussian blur it would need per scale, on the same 640×480
// height map: the CloPeMa polo-shirt depth frame (or the generated frame when it is absent) turned upside
// down (height = deepest reading − depth, metres; missing readings NaN), as the pick-up stage sees a pile.
#include <benchmark/benchmark.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>
#include <string>

#include "weft/harness/bench/bench.hpp"
#include "weft/harness/common/depth_input.hpp"
#include "weft/kernels/registry.hpp"
#include "weft/kernels/ridge.hpp"

namespace weft::harness {
namespace {

constexpr int bench_width = 640;
constexpr int bench_height = 480;

Image<float> height_map() { return depth_heights(load_depth_input("", bench_width, bench_height, 1).depth.view()); }

cv::Mat finite_mat(const Image<float>& height) {
  cv::Mat mat(height.height(), height.width(), CV_32F);
  for (int y = 0; y < mat.rows; ++y) {
    for (int x = 0; x < mat.cols; ++x) mat.at<float>(y, x) = std::isnan(height.at(x, y)) ? 0.0f : height.at(x, y);
  }
  return mat;
}

void set_counters(benchmark::State& state, int scales) {
  state.counters["pixels_per_second"] = benchmark::Counter(static_cast<double>(bench_width) * bench_height,
                                                           benchmark::Counter::kIsIterationInvariantRate);
  state.counters["scales"] = scales;
}

void weft_backend(benchmark::State& state, Backend backend, const Image<float>* height, int pyramid_levels,
                  int threads) {
  ExecutionContext ctx;
  ctx.backend = backend;
  ctx.threads = threads;
  const ridge::Params params{ridge::Params{}.sigmas, pyramid_levels};
  Image<float> maps(height->width(), height->height(), ridge::plane_count);
  ridge::filter(height->view(), maps.view(), params, ctx);  // warm-up: OpenCL builds here
  for (auto _ : state) {
    ridge::filter(height->view(), maps.view(), params, ctx);
    benchmark::DoNotOptimize(maps.data());
    benchmark::ClobberMemory();
  }
  set_counters(state, static_cast<int>(params.sigmas.size()));
}

// OpenCV's ridge filter: Sobel second derivatives and the Hessian's larger eigenvalue, one scale.
void opencv_ridge_filter(benchmark::State& state, const cv::Mat* height, int threads) {
  const cv::Ptr<cv::ximgproc::RidgeDetectionFilter> filter =
      cv::ximgproc::RidgeDetectionFilter::create(CV_32FC1, 1, 1, 3, CV_32FC1);
  cv::Mat out;
  const int previous_threads = cv::getNumThreads();
  cv::setNumThreads(threads);
  for (auto _ : state) {
    filter->getRidgeFilteredImage(*height, out);
    benchmark::DoNotOptimize(out.data);
    benchmark::ClobberMemory();
  }
  cv::setNumThreads(previous_threads);
  set_counters(state, 1);
}

// The Gaussian blur of one scale (weft's σ and radius, replicate border): a lower bound of any multiscale
// filter built on OpenCV, which would need four of these per scale (the image and the three products).
void opencv_gaussian(benchmark::State& state, const cv::Mat* height, float sigma, int threads) {
  cv::Mat out;
  const int ksize = 2 * static_cast<int>(std::ceil(3.0 * sigma)) + 1;
  const int previous_threads = cv::getNumThreads();
  cv::setNumThreads(threads);
  for (auto _ : state) {
    cv::GaussianBlur(*height, out, cv::Size(ksize, ksize), sigma, sigma, cv::BORDER_REPLICATE);
    benchmark::DoNotOptimize(out.data);
    benchmark::ClobberMemory();
  }
  cv::setNumThreads(previous_threads);
  set_counters(state, 1);
}

std::string name(const std::string& who, const std::string& variant, int threads) {
  return "ridge/" + who + "/" + std::to_string(bench_width) + "x" + std::to_string(bench_height) + "/" + variant +
         "/threads:" + std::to_string(threads);
}

}  // namespace

void register_ridge_benchmarks() {
  // Built once and kept for the process: the benchmarks run after registration returns.
  static const Image<float> height = height_map();
  static const cv::Mat finite = finite_mat(height);
  const bool opencl_usable = backend_status(HotPath::ridge, Backend::opencl).usable;
  const int all_cores = resolved_threads(ExecutionContext{});
  benchmark::RegisterBenchmark(name("reference", "scales:4", 1).c_str(), weft_backend, Backend::reference, &height, 0,
                               1)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  // The default (ridge::Params::pyramid_levels = 1) needs its own reference row for its × reference ratio.
  benchmark::RegisterBenchmark(name("reference", "scales:4/levels:1", 1).c_str(), weft_backend, Backend::reference,
                               &height, 1, 1)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  for (int threads : {1, 2}) {
    benchmark::RegisterBenchmark(name("simd", "scales:4", threads).c_str(), weft_backend, Backend::simd, &height, 0,
                                 threads)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    // The same scales on the pyramid's level 1 (ridge::Params::pyramid_levels).
    benchmark::RegisterBenchmark(name("simd", "scales:4/levels:1", threads).c_str(), weft_backend, Backend::simd,
                                 &height, 1, threads)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(name("opencv_ridge_detection", "scales:1", threads).c_str(), opencv_ridge_filter,
                                 &finite, threads)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  for (float sigma : ridge::Params{}.sigmas) {
    benchmark::RegisterBenchmark(name("opencv_gaussian", "sigma:" + std::to_string(static_cast<int>(sigma)), 2).c_str(),
                                 opencv_gaussian, &finite, sigma, 2)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  // POCL's CPU device runs on every core; its thread count is fixed when the device starts.
  if (opencl_usable) {
    for (int levels : {0, 1}) {
      const std::string variant = levels == 0 ? "scales:4" : "scales:4/levels:1";
      benchmark::RegisterBenchmark(name("opencl", variant, all_cores).c_str(), weft_backend, Backend::opencl, &height,
                                   levels, all_cores)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  }
}

}  // namespace weft::harness
