// Zhang-Suen thinning benchmarks: weft's three backends against cv::ximgproc::thinning(THINNING_ZHANGSUEN)
// on the same 640×480 images: an edge image of a real depth frame, and a filled silhouette.
//
// edges: Canny edges of the CloPeMa polo-shirt depth frame (or the generated frame when it is absent),
// dilated with a 3×3 square so the lines are about three pixels wide, as the coat-check paper's
// normal-based edges are before they are thinned (seed 004, Fig. 3c-d). silhouette: scikit-image's
// horse.png (foreground = dark pixels) scaled to 640×480, a filled shape that needs many iterations.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>
#include <string>

#include "weft/harness/bench/bench.hpp"
#include "weft/harness/common/depth_input.hpp"
#include "weft/io/image_io.hpp"
#include "weft/kernels/registry.hpp"
#include "weft/kernels/zhang_suen.hpp"

namespace weft::harness {
namespace {

constexpr int bench_width = 640;
constexpr int bench_height = 480;

cv::Mat edge_image() {
  const DepthInput input = load_depth_input("", bench_width, bench_height, 1);
  cv::Mat depth(input.depth.height(), input.depth.width(), CV_16U);
  for (int y = 0; y < depth.rows; ++y) std::copy_n(input.depth.view().row(y), depth.cols, depth.ptr<std::uint16_t>(y));
  double max_mm = 0;
  cv::minMaxLoc(depth, nullptr, &max_mm);
  cv::Mat depth8;
  depth.convertTo(depth8, CV_8U, 255.0 / std::max(1.0, max_mm));
  cv::Mat edges;
  cv::Canny(depth8, edges, 10, 30);
  cv::dilate(edges, edges, cv::Mat::ones(3, 3, CV_8U));
  return edges;
}

cv::Mat silhouette_image() {
  const Image<std::uint8_t> horse = io::read_gray(data_dir() + "/skimage/horse.png");
  cv::Mat gray(horse.height(), horse.width(), CV_8U);
  for (int y = 0; y < gray.rows; ++y) std::copy_n(horse.view().row(y), gray.cols, gray.ptr<std::uint8_t>(y));
  cv::Mat scaled;
  cv::resize(gray, scaled, cv::Size(bench_width, bench_height), 0, 0, cv::INTER_NEAREST);
  return scaled < 128;  // the horse is dark on white; 255 where it is
}

Image<std::uint8_t> to_image(const cv::Mat& mat) {
  Image<std::uint8_t> image(mat.cols, mat.rows);
  for (int y = 0; y < mat.rows; ++y) std::copy_n(mat.ptr<std::uint8_t>(y), mat.cols, image.view().row(y));
  return image;
}

void set_counters(benchmark::State& state, const cv::Mat& input, int iterations) {
  state.counters["pixels_per_second"] =
      benchmark::Counter(static_cast<double>(input.total()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["foreground_px"] = cv::countNonZero(input);
  state.counters["zs_iterations"] = iterations;
}

void weft_backend(benchmark::State& state, Backend backend, const cv::Mat* input, int threads) {
  const Image<std::uint8_t> binary = to_image(*input);
  Image<std::uint8_t> skeleton(binary.width(), binary.height());
  ExecutionContext ctx;
  ctx.backend = backend;
  ctx.threads = threads;
  int iterations = zhang_suen::thin(binary.view(), skeleton.view(), ctx);  // warm-up: OpenCL builds here
  for (auto _ : state) {
    iterations = zhang_suen::thin(binary.view(), skeleton.view(), ctx);
    benchmark::DoNotOptimize(skeleton.data());
    benchmark::ClobberMemory();
  }
  set_counters(state, *input, iterations);
}

void opencv_peer(benchmark::State& state, const cv::Mat* input, int threads) {
  cv::Mat skeleton;
  const int previous_threads = cv::getNumThreads();
  cv::setNumThreads(threads);
  for (auto _ : state) {
    cv::ximgproc::thinning(*input, skeleton, cv::ximgproc::THINNING_ZHANGSUEN);
    benchmark::DoNotOptimize(skeleton.data);
    benchmark::ClobberMemory();
  }
  cv::setNumThreads(previous_threads);
  set_counters(state, *input, 0);
}

std::string name(const std::string& who, const std::string& variant, int threads) {
  return "zhang_suen/" + who + "/" + std::to_string(bench_width) + "x" + std::to_string(bench_height) + "/" + variant +
         "/threads:" + std::to_string(threads);
}

}  // namespace

void register_zhang_suen_benchmarks() {
  // Built once and kept for the process: the benchmarks run after registration returns.
  static const cv::Mat edges = edge_image();
  static const cv::Mat silhouette = silhouette_image();
  const bool opencl_usable = backend_status(HotPath::zhang_suen, Backend::opencl).usable;
  const int all_cores = resolved_threads(ExecutionContext{});
  for (const auto& [variant, input] : {std::pair{"edges", &edges}, std::pair{"silhouette", &silhouette}}) {
    benchmark::RegisterBenchmark(name("reference", variant, 1).c_str(), weft_backend, Backend::reference, input, 1)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    for (int threads : {1, 2}) {
      benchmark::RegisterBenchmark(name("simd", variant, threads).c_str(), weft_backend, Backend::simd, input, threads)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
      benchmark::RegisterBenchmark(name("opencv", variant, threads).c_str(), opencv_peer, input, threads)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
    // POCL's CPU device runs on every core; its thread count is fixed when the device starts.
    if (opencl_usable) {
      benchmark::RegisterBenchmark(name("opencl", variant, all_cores).c_str(), weft_backend, Backend::opencl, input,
                                   all_cores)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  }
}

}  // namespace weft::harness
