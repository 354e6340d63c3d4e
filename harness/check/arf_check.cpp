// Cross-check of Active Random Forest traversal: node indices bit-exact against the reference, in view
// mode (random seen subsets of random viewpoints) and dense mode, at two thread counts each, on random
// forests of random depth and random garment-like views with NaN holes and offsets that leave the image.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "weft/core/error.hpp"
#include "weft/harness/arf_cases.hpp"
#include "weft/harness/check.hpp"
#include "weft/harness/random_cases.hpp"
#include "weft/kernels/arf.hpp"

namespace weft::harness {
namespace {

// The reference walks every pixel of every tree; larger case sizes are halved until they fit this, so a
// hundred cases take seconds.
constexpr long long max_dense_pixels = 40000;

struct Outcome {
  std::vector<std::int32_t> nodes;  // view mode: per tree; dense: plane by plane
  std::optional<ErrorCode> error;
};

ExecutionContext context(Backend backend, int threads) {
  ExecutionContext ctx;
  ctx.backend = backend;
  ctx.threads = threads;
  return ctx;
}

Outcome run_views(const arf::ValidForest& forest, const std::vector<arf::ViewInput>& views, Backend backend,
                  int threads) {
  Outcome o;
  try {
    o.nodes = arf::traverse_views(forest, views, context(backend, threads));
  } catch (const Error& e) {
    o.error = e.code();
  }
  return o;
}

Outcome run_dense(const arf::ValidForest& forest, ConstImageView<float> view, Backend backend, int threads) {
  Outcome o;
  try {
    const Image<std::int32_t> leaves = arf::traverse_dense(forest, view, context(backend, threads));
    o.nodes.assign(leaves.data(), leaves.data() + leaves.view().pixel_count() * leaves.planes());
  } catch (const Error& e) {
    o.error = e.code();
  }
  return o;
}

void compare(const Outcome& expected, const Outcome& actual, CheckResult& result, const std::string& where) {
  if (expected.error != actual.error || expected.nodes.size() != actual.nodes.size()) {
    if (result.passed) result.failure = where + ": error outcome or result size differs from the reference";
    result.passed = false;
    return;
  }
  for (std::size_t i = 0; i < expected.nodes.size(); ++i) {
    if (expected.nodes[i] == actual.nodes[i]) continue;
    result.max_abs_error = std::max(result.max_abs_error, 1.0);
    if (result.passed) {
      result.failure = where + ": result " + std::to_string(i) + " is node " + std::to_string(actual.nodes[i]) +
                       ", reference " + std::to_string(expected.nodes[i]);
    }
    result.passed = false;
    return;
  }
}

CaseSize dense_size(CaseSize size) {
  while (static_cast<long long>(size.width) * size.height > max_dense_pixels) {
    size = {std::max(1, size.width / 2 + 1), std::max(1, size.height / 2 + 1)};
  }
  return size;
}

void check_case(Backend backend, const CheckOptions& options, int index, CheckResult& result) {
  CaseRandom random(options.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(index));
  const CaseSize size = dense_size(case_size(random, index));
  RandomForestShape shape;
  shape.trees = static_cast<int>(random.integer(1, 12));
  shape.max_depth = static_cast<int>(random.integer(0, 20));
  shape.split_chance = random.uniform(0.5, 0.95);
  shape.max_nodes_per_tree = 600;
  shape.viewpoints = static_cast<int>(random.integer(1, 8));
  shape.dense = index % 2 == 0;
  const arf::ValidForest forest(random_forest(random, shape));
  const std::string where = "case " + std::to_string(index) + " (" + std::to_string(size.width) + "x" +
                            std::to_string(size.height) + ", " + std::to_string(shape.trees) + " trees, depth " +
                            std::to_string(arf::max_depth(forest.forest())) + (shape.dense ? ", dense" : ", views") +
                            ")";
  if (shape.dense) {
    arf::GarmentBox unused;
    const Image<float> view = random_view(random, size.width, size.height, unused);
    const Outcome expected = run_dense(forest, view.view(), Backend::reference, 1);
    for (int threads : {options.threads, 1 + index % 3}) {
      compare(expected, run_dense(forest, view.view(), backend, threads), result, where + " threads " + std::to_string(threads));
    }
    return;
  }
  // Views of different sizes, each seen or not (viewpoint 0 always: inference starts from one view).
  std::vector<Image<float>> images;
  std::vector<arf::ViewInput> views(static_cast<std::size_t>(shape.viewpoints));
  images.reserve(views.size());
  for (std::size_t v = 0; v < views.size(); ++v) {
    const CaseSize s = dense_size(case_size(random, index + static_cast<int>(v)));
    arf::GarmentBox box;
    images.push_back(random_view(random, s.width, s.height, box));
    if (v == 0 || random.chance(0.6)) views[v] = {images.back().view(), box};
  }
  const Outcome expected = run_views(forest, views, Backend::reference, 1);
  for (int threads : {options.threads, 1 + index % 3}) {
    compare(expected, run_views(forest, views, backend, threads), result, where + " threads " + std::to_string(threads));
  }
}

}  // namespace

CheckResult check_arf(Backend backend, const CheckOptions& options) {
  CheckResult result;
  result.hot_path = HotPath::arf;
  result.backend = backend;
  result.tolerance = "bit-exact (node index per tree, per view set or per pixel)";
  for (int index = 0; index < options.cases; ++index) {
    check_case(backend, options, index, result);
    ++result.cases;
  }
  return result;
}

}  // namespace weft::harness
