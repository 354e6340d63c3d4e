// ARF traversal benchmarks: weft's three backends against cv::ml::RTrees on the very same forest (trained
// by OpenCV on a pool of pixel tests over a synthetic 320×240 garment view, then converted to weft's
// layout, arf_rtrees.hpp): dense (every pixel a sample) and one view (one sample, view mode).
//
// RTrees gets its features precomputed (the pool's responses at every valid pixel); only predict() is
// timed, so the comparison favours OpenCV: weft's figures include computing every probe.
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>
#include <string>
#include <vector>

#include "weft/harness/bench/arf_rtrees.hpp"
#include "weft/harness/bench/bench.hpp"
#include "weft/harness/check/arf_cases.hpp"
#include "weft/kernels/arf.hpp"
#include "weft/kernels/registry.hpp"

namespace weft::harness {
namespace {

constexpr int bench_width = 320;
constexpr int bench_height = 240;
constexpr int bench_trees = 100;
constexpr int bench_depth = 20;
constexpr int pool_size = 32;
constexpr int training_pixels = 6000;
constexpr int classes = 5;

struct Workload {
  Image<float> view;
  arf::GarmentBox garment;
  cv::Mat features;  // the pool's responses at every valid pixel
  cv::Ptr<cv::ml::RTrees> rtrees;
  arf::Forest forest;  // the same trees in weft's layout
};

// A view mostly covered by the garment, so most pixels are samples.
Image<float> garment_view(arf::GarmentBox& garment) {
  for (std::uint64_t seed = 1;; ++seed) {
    CaseRandom random(seed);
    Image<float> view = random_view(random, bench_width, bench_height, garment);
    if (garment.width * garment.height > bench_width * bench_height / 2) return view;
  }
}

// OpenCV grows 100 trees of depth ≤ 20 on a random subset of the pixels, labelled by a random class per
// 8×8 cell: an arbitrary labelling, so the trees keep splitting down to their depth limit.
cv::Ptr<cv::ml::RTrees> train_rtrees(const cv::Mat& features, const std::vector<cv::Point>& pixels) {
  CaseRandom random(7);
  std::vector<int> cell_class(static_cast<std::size_t>((bench_width / 8 + 1) * (bench_height / 8 + 1)));
  for (int& c : cell_class) c = static_cast<int>(random.integer(0, classes - 1));
  cv::Mat samples, labels;
  for (int i = 0; i < training_pixels; ++i) {
    const int row = static_cast<int>(random.integer(0, features.rows - 1));
    samples.push_back(features.row(row));
    const cv::Point p = pixels[static_cast<std::size_t>(row)];
    labels.push_back(cell_class[static_cast<std::size_t>((p.y / 8) * (bench_width / 8 + 1) + p.x / 8)]);
  }
  cv::Ptr<cv::ml::RTrees> rtrees = cv::ml::RTrees::create();
  rtrees->setMaxDepth(bench_depth);
  rtrees->setMinSampleCount(2);
  rtrees->setUseSurrogates(false);
  rtrees->setCalculateVarImportance(false);
  rtrees->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, bench_trees, 0));
  rtrees->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, labels));
  return rtrees;
}

const Workload& workload() {
  static const Workload w = [] {
    Workload out;
    out.view = garment_view(out.garment);
    CaseRandom random(3);
    RandomForestShape shape;
    shape.dense = true;
    std::vector<arf::Node> pool;
    for (int i = 0; i < pool_size; ++i) pool.push_back(random_split(random, shape));
    std::vector<cv::Point> pixels;
    out.features = pixel_features(pool, out.view.view(), &pixels);
    out.rtrees = train_rtrees(out.features, pixels);
    std::vector<int> leaf_class;
    out.forest = forest_from_rtrees(*out.rtrees, pool, leaf_class);
    return out;
  }();
  return w;
}

void set_counters(benchmark::State& state, double samples, const arf::Forest& forest) {
  state.counters["samples_per_second"] = benchmark::Counter(samples, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["nodes"] = static_cast<double>(forest.nodes.size());
  state.counters["max_depth"] = arf::max_depth(forest);
}

// The mean depth of the leaves the dense walks reached: node steps per (pixel, tree), the kernels' work.
double mean_leaf_depth(const arf::Forest& forest, const Image<std::int32_t>& leaves) {
  std::vector<int> depth(forest.nodes.size(), 0);
  for (std::size_t i = 0; i < forest.nodes.size(); ++i) {
    const arf::Node& n = forest.nodes[i];
    if (n.is_leaf()) continue;
    depth[static_cast<std::size_t>(n.left)] = depth[static_cast<std::size_t>(n.left) + 1] = depth[i] + 1;
  }
  double sum = 0.0;
  long long walks = 0;
  const ConstImageView<std::int32_t> v = leaves.view();
  for (int t = 0; t < v.planes; ++t) {
    for (int y = 0; y < v.height; ++y) {
      for (int x = 0; x < v.width; ++x) {
        const std::int32_t leaf = v.at(x, y, t);
        if (leaf < 0) continue;
        sum += depth[static_cast<std::size_t>(leaf)];
        ++walks;
      }
    }
  }
  return walks > 0 ? sum / static_cast<double>(walks) : 0.0;
}

void weft_dense(benchmark::State& state, Backend backend, int threads) {
  const Workload& w = workload();
  const arf::ValidForest forest(w.forest);
  Image<std::int32_t> leaves(bench_width, bench_height, forest.trees());
  ExecutionContext ctx;
  ctx.backend = backend;
  ctx.threads = threads;
  arf::traverse_dense(forest, w.view.view(), leaves.view(), ctx);  // warm-up: OpenCL builds here
  for (auto _ : state) {
    arf::traverse_dense(forest, w.view.view(), leaves.view(), ctx);
    benchmark::DoNotOptimize(leaves.data());
    benchmark::ClobberMemory();
  }
  set_counters(state, w.features.rows, w.forest);
  state.counters["mean_leaf_depth"] = mean_leaf_depth(w.forest, leaves);
}

// View mode: the forest's tests read as box fractions of the garment (the same trees, another frame).
void weft_one_view(benchmark::State& state, Backend backend) {
  const Workload& w = workload();
  const arf::ValidForest forest(w.forest);
  const std::vector<arf::ViewInput> views{{w.view.view(), w.garment}};
  std::vector<std::int32_t> reached(static_cast<std::size_t>(forest.trees()));
  ExecutionContext ctx;
  ctx.backend = backend;
  ctx.threads = 1;
  arf::traverse_views(forest, views, reached, ctx);
  for (auto _ : state) {
    arf::traverse_views(forest, views, reached, ctx);
    benchmark::DoNotOptimize(reached.data());
    benchmark::ClobberMemory();
  }
  set_counters(state, 1, w.forest);
}

void rtrees_predict(benchmark::State& state, int threads, bool one_sample) {
  const Workload& w = workload();
  const cv::Mat samples = one_sample ? w.features.row(0) : w.features;
  cv::Mat results;
  const int previous_threads = cv::getNumThreads();
  cv::setNumThreads(threads);
  for (auto _ : state) {
    w.rtrees->predict(samples, results);
    benchmark::DoNotOptimize(results.data);
    benchmark::ClobberMemory();
  }
  cv::setNumThreads(previous_threads);
  set_counters(state, samples.rows, w.forest);
}

std::string name(const std::string& who, const std::string& variant, int threads) {
  return "arf/" + who + "/" + std::to_string(bench_width) + "x" + std::to_string(bench_height) +
         "/trees:" + std::to_string(bench_trees) + "/depth:" + std::to_string(bench_depth) + variant +
         "/threads:" + std::to_string(threads);
}

}  // namespace

void register_arf_benchmarks() {
  const bool opencl_usable = backend_status(HotPath::arf, Backend::opencl).usable;
  const int all_cores = resolved_threads(ExecutionContext{});
  benchmark::RegisterBenchmark(name("reference", "", 1).c_str(), weft_dense, Backend::reference, 1)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  for (int threads : {1, 2}) {
    benchmark::RegisterBenchmark(name("simd", "", threads).c_str(), weft_dense, Backend::simd, threads)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(name("opencv_rtrees", "", threads).c_str(), rtrees_predict, threads, false)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  // POCL's CPU device runs on every core; its thread count is fixed when the device starts.
  if (opencl_usable) {
    benchmark::RegisterBenchmark(name("opencl", "", all_cores).c_str(), weft_dense, Backend::opencl, all_cores)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  for (Backend b : {Backend::reference, Backend::simd}) {
    benchmark::RegisterBenchmark(name(std::string(to_string(b)), "/one_view", 1).c_str(), weft_one_view, b)
        ->Unit(benchmark::kMicrosecond)
        ->UseRealTime();
  }
  if (opencl_usable) {
    benchmark::RegisterBenchmark(name("opencl", "/one_view", all_cores).c_str(), weft_one_view, Backend::opencl)
        ->Unit(benchmark::kMicrosecond)
        ->UseRealTime();
  }
  benchmark::RegisterBenchmark(name("opencv_rtrees", "/one_view", 1).c_str(), rtrees_predict, 1, true)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
}

}  // namespace weft::harness
