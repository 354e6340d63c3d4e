// ARF traversal: each fast backend bit-exact against the reference on random forests and views, on a
// forest as deep as the benchmark's at several thread counts, and on trained forests over every viewpoint.
// An unusable backend is skipped visibly.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "../usable_backend_test.hpp"
#include "weft/engine/recognition/arf_training.hpp"
#include "weft/harness/arf/arf_dataset.hpp"
#include "weft/harness/check/arf_cases.hpp"
#include "weft/harness/check/check.hpp"
#include "weft/kernels/arf.hpp"
#include "weft/kernels/registry.hpp"

namespace weft {
namespace {

class ArfCrosscheck : public UsableBackendTest<HotPath::arf> {};

ExecutionContext context(Backend backend, int threads) {
  ExecutionContext ctx;
  ctx.backend = backend;
  ctx.threads = threads;
  return ctx;
}

// A dense random forest of `trees` trees up to `max_depth` deep, a random garment view of width × height
// drawn after it from the same seed, and the reference's leaves for them.
struct DenseCase {
  arf::ValidForest forest;
  Image<float> view;
  Image<std::int32_t> expected;
};

DenseCase dense_case(std::uint64_t seed, int trees, int max_depth, double split_chance, int width, int height) {
  harness::CaseRandom random(seed);
  harness::RandomForestShape shape;
  shape.trees = trees;
  shape.max_depth = max_depth;
  shape.split_chance = split_chance;
  shape.dense = true;
  arf::ValidForest forest(harness::random_forest(random, shape));
  arf::GarmentBox box;
  Image<float> view = harness::random_view(random, width, height, box);
  Image<std::int32_t> expected = arf::traverse_dense(forest, view.view(), context(Backend::reference, 1));
  return {std::move(forest), std::move(view), std::move(expected)};
}

TEST_P(ArfCrosscheck, RandomCasesAreBitExact) {
  harness::CheckOptions options;
  options.cases = 60;
  options.seed = 2026;
  const harness::CheckResult r = harness::check_arf(GetParam(), options);
  EXPECT_EQ(r.cases, 60);
  EXPECT_TRUE(r.passed) << r.failure;
}

// Depth-20 trees over a garment view of odd size: vector tails, lanes finishing at different depths and
// rows shared among threads.
TEST_P(ArfCrosscheck, DeepForestAgreesAtEveryThreadCount) {
  const DenseCase c = dense_case(77, 12, 20, 0.9, 97, 61);
  for (int threads : {1, 2, 3, 7}) {
    EXPECT_EQ(arf::traverse_dense(c.forest, c.view.view(), context(GetParam(), threads)), c.expected)
        << threads << " threads";
  }
}

// Leaf planes inside a larger buffer (rows and planes further apart than the view's width and height),
// with more threads than trees, so that trees are split into pixel chunks: every value the reference
// writes, and nothing between the rows.
TEST_P(ArfCrosscheck, StridedLeafPlanesAndSplitTreesAgree) {
  const DenseCase c = dense_case(91, 2, 14, 0.85, 131, 53);
  const int row_stride = 131 + 7, plane_stride = row_stride * 53 + 5;
  std::vector<std::int32_t> buffer(static_cast<std::size_t>(plane_stride) * 2, -7);
  const ImageView<std::int32_t> leaves{buffer.data(), 131, 53, 2, row_stride, plane_stride};
  arf::traverse_dense(c.forest, c.view.view(), leaves, context(GetParam(), 5));
  for (int t = 0; t < 2; ++t) {
    for (int y = 0; y < 53; ++y) {
      for (int x = 0; x < 131; ++x) {
        ASSERT_EQ(leaves.at(x, y, t), c.expected.at(x, y, t)) << x << "," << y << " tree " << t;
      }
      for (int x = 131; x < row_stride && y * row_stride + x < plane_stride; ++x) {
        ASSERT_EQ(buffer[static_cast<std::size_t>(t * plane_stride + y * row_stride + x)], -7) << "row gap written";
      }
    }
  }
}

// A trained forest's tests read every viewpoint; every subset of seen views must stop each tree at the same node.
TEST_P(ArfCrosscheck, TrainedForestAgreesOnEverySeenSet) {
  harness::ArfDatasetOptions o;
  o.instances_per_class = 1;
  o.viewpoints = 4;
  o.width = o.height = 32;
  o.focal_px = 30.0f;
  const harness::ArfDataset data = harness::synthetic_hanging_garments(o);
  engine::ArfTrainingParameters p;
  p.trees = 8;
  p.tests_per_node = 15;
  p.divergence_threshold = 0.05;
  const engine::ArfModel model = engine::train_arf(data.garments, data.samples, data.classes, p);
  const arf::ValidForest forest(model.forest);
  const engine::ArfGarmentViews& g = data.garments.front();
  for (int mask = 1; mask < 16; ++mask) {
    std::vector<arf::ViewInput> views(4);
    for (int v = 0; v < 4; ++v) {
      if (mask & (1 << v)) views[v] = {g.views[v].view(), g.boxes[v]};
    }
    EXPECT_EQ(arf::traverse_views(forest, views, context(GetParam(), 2)),
              arf::traverse_views(forest, views, context(Backend::reference, 1)))
        << "seen mask " << mask;
  }
}

INSTANTIATE_TEST_SUITE_P(FastBackends, ArfCrosscheck, testing::Values(Backend::simd, Backend::opencl), backend_name);

}  // namespace
}  // namespace weft
