// Cross-check of Active Random Forest traversal: node indices bit-exact against the reference, in view
// mode (random seen subsets of random viewpoints) and dense mode, at two thread counts each, on random
// forests of random depth and random garment-like views with NaN holes and offsets that leave the image.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "check_support.hpp"
#include "weft/core/error.hpp"
#include "weft/harness/check/arf_cases.hpp"
#include "weft/harness/check/check.hpp"
#include "weft/harness/check/random_cases.hpp"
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

Outcome run_views(const arf::ValidForest& forest, const std::vector<arf::ViewInput>& views, Backend backend,
                  int threads) {
  Outcome o;
  o.error = error_of([&] { o.nodes = arf::traverse_views(forest, views, check_context(backend, threads)); });
  return o;
}

Outcome run_dense(const arf::ValidForest& forest, ConstImageView<float> view, Backend backend, int threads) {
  Outcome o;
  o.error = error_of([&] {
    const Image<std::int32_t> leaves = arf::traverse_dense(forest, view, check_context(backend, threads));
    o.nodes.assign(leaves.data(), leaves.data() + leaves.view().pixel_count() * leaves.planes());
  });
  return o;
}

void compare(const Outcome& expected, const Outcome& actual, CheckResult& result, const std::string& where) {
  if (!compare_error_outcome(expected.error, actual.error, result, where)) return;
  if (expected.nodes.size() != actual.nodes.size()) {
    return fail(result, where + ": result size differs from the reference");
  }
  for (std::size_t i = 0; i < expected.nodes.size(); ++i) {
    if (expected.nodes[i] == actual.nodes[i]) continue;
    result.max_abs_error = std::max(result.max_abs_error, 1.0);
    return fail(result, where + ": result " + std::to_string(i) + " is node " + std::to_string(actual.nodes[i]) +
                            ", reference " + std::to_string(expected.nodes[i]));
  }
}

CaseSize dense_size(CaseSize size) {
  while (static_cast<long long>(size.width) * size.height > max_dense_pixels) {
    size = {std::max(1, size.width / 2 + 1), std::max(1, size.height / 2 + 1)};
  }
  return size;
}

void check_case(Backend backend, const CheckOptions& options, int index, CheckResult& result) {
  CaseRandom random(case_seed(options, index));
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
    for (int threads : thread_counts(options, index)) {
      compare(expected, run_dense(forest, view.view(), backend, threads), result, with_threads(where, threads));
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
  for (int threads : thread_counts(options, index)) {
    compare(expected, run_views(forest, views, backend, threads), result, with_threads(where, threads));
  }
}

}  // namespace

CheckResult check_arf(Backend backend, const CheckOptions& options) {
  return check_cases(HotPath::arf, backend, options, "bit-exact (node index per tree, per view set or per pixel)",
                     check_case);
}

}  // namespace weft::harness
