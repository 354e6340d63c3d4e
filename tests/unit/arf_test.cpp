// ARF unit tests: the forest layout's checks, the traversal's definition on hand-built trees, the
// dispatcher's errors, the model file (round trip, truncated, tampered), training determinism across
// thread counts and inference on procedural garments. Reference backend unless stated; the fast backends
// are held to it by tests/crosscheck/arf_crosscheck_test.cpp.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include "weft/core/error.hpp"
#include "weft/engine/recognition/arf_inference.hpp"
#include "weft/engine/recognition/arf_model.hpp"
#include "weft/engine/recognition/arf_training.hpp"
#include "weft/engine/recognition/mean_curvature.hpp"
#include "weft/harness/arf/arf_dataset.hpp"
#include "weft/harness/check/arf_cases.hpp"
#include "weft/kernels/arf.hpp"

namespace weft {
namespace {

ExecutionContext reference_backend() {
  ExecutionContext ctx;
  ctx.backend = Backend::reference;
  return ctx;
}

// A root testing f1 = I(u1) − I(u2) on depth with threshold 0, and two leaves.
arf::Forest one_split(arf::PixelTest test, arf::Channel channel, float threshold) {
  arf::Forest f;
  f.tree_first = {0, 3};
  arf::Node root{};
  root.test = static_cast<std::uint8_t>(test);
  root.channel = static_cast<std::uint8_t>(channel);
  root.threshold = threshold;
  root.left = 1;
  arf::Node leaf{};
  leaf.left = -1;
  f.nodes = {root, leaf, leaf};
  return f;
}

Image<float> ramp(int width, int height) {
  Image<float> view(width, height, 2);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      view.at(x, y, 0) = 1.0f + 0.01f * static_cast<float>(x);
      view.at(x, y, 1) = -0.02f;
    }
  }
  return view;
}

void expect_error(ErrorCode code, const std::function<void()>& f) {
  try {
    f();
    ADD_FAILURE() << "no weft::Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
  }
}

TEST(ArfForest, ValidationNamesWhatIsWrong) {
  arf::Forest f = one_split(arf::PixelTest::two_pixel, arf::Channel::depth, 0);
  EXPECT_NO_THROW(arf::validate(f));
  EXPECT_EQ(arf::max_depth(f), 1);
  arf::Forest backwards = f;
  backwards.nodes[0].left = 0;  // a child at or before its parent would loop
  expect_error(ErrorCode::invalid_argument, [&] { arf::validate(backwards); });
  arf::Forest outside = f;
  outside.nodes[0].left = 2;  // right child past the tree
  expect_error(ErrorCode::invalid_argument, [&] { arf::validate(outside); });
  arf::Forest bad_view = f;
  bad_view.nodes[0].viewpoint = 1;
  expect_error(ErrorCode::invalid_argument, [&] { arf::validate(bad_view); });
  arf::Forest nan_threshold = f;
  nan_threshold.nodes[0].threshold = std::numeric_limits<float>::quiet_NaN();
  expect_error(ErrorCode::invalid_argument, [&] { arf::validate(nan_threshold); });
  expect_error(ErrorCode::invalid_argument, [] { arf::validate(arf::Forest{}); });
}

TEST(ArfTraversal, DenseOffsetsScaleWithInverseDepth) {
  // u1 = (+0.5, 0) px·m: at depth 1.0–1.1 m floor(0.5 / d) = 0, at u1 = (2.5, 0) it is 2 (d < 1.25).
  arf::Forest f = one_split(arf::PixelTest::two_pixel, arf::Channel::depth, 0.015f);
  f.nodes[0].u[0] = 2.5f;
  const arf::ValidForest forest(f);
  const Image<float> view = ramp(9, 3);
  const Image<std::int32_t> leaves = arf::traverse_dense(forest, view.view(), reference_backend());
  // f1 = I(x + 2) − I(x) = 0.02 > 0.015 → right (node 2), except where x + 2 leaves the image: the probe
  // reads background_depth_m = 10 m, so f1 is even larger.
  for (int x = 0; x < 9; ++x) EXPECT_EQ(leaves.at(x, 1), 2) << x;
  // floor(−2.5 / d) = −3: I(x − 3) − I(x) = −0.03 → left, but left of x = 3 the background wins.
  f.nodes[0].u[0] = -2.5f;
  const Image<std::int32_t> back = arf::traverse_dense(arf::ValidForest(f), view.view(), reference_backend());
  EXPECT_EQ(back.at(0, 0), 2);
  EXPECT_EQ(back.at(2, 0), 2);
  EXPECT_EQ(back.at(3, 0), 1);
  EXPECT_EQ(back.at(8, 0), 1);
}

TEST(ArfTraversal, InvalidDepthPixelsGetMinusOne) {
  const arf::ValidForest forest(one_split(arf::PixelTest::one_pixel, arf::Channel::curvature, 0.01f));
  Image<float> view = ramp(4, 1);
  view.at(0, 0, 0) = std::numeric_limits<float>::quiet_NaN();
  view.at(1, 0, 0) = 0.0f;
  view.at(2, 0, 0) = -1.0f;
  const Image<std::int32_t> leaves = arf::traverse_dense(forest, view.view(), reference_backend());
  EXPECT_EQ(leaves.at(0, 0), -1);
  EXPECT_EQ(leaves.at(1, 0), -1);
  EXPECT_EQ(leaves.at(2, 0), -1);
  EXPECT_EQ(leaves.at(3, 0), 2);  // f3 = |−0.02| > 0.01
}

TEST(ArfTraversal, ViewModeStopsWhereAViewIsMissing) {
  arf::Forest f = one_split(arf::PixelTest::two_pixel, arf::Channel::depth, 0.0f);
  f.viewpoints = 2;
  f.nodes[0].viewpoint = 1;
  f.nodes[0].u[0] = 1.0f;  // the box's right edge + 1 px … vs its left edge
  const arf::ValidForest forest(f);
  const Image<float> view = ramp(8, 4);
  std::vector<arf::ViewInput> views(2);
  views[0] = {view.view(), {0, 0, 8, 4}};
  EXPECT_EQ(arf::traverse_views(forest, views, reference_backend()), std::vector<std::int32_t>{0});
  views[1] = {view.view(), {1, 0, 4, 4}};  // probe x = 1 + floor(1·4) = 5 vs 1 + 0: f1 = 0.04 > 0
  EXPECT_EQ(arf::traverse_views(forest, views, reference_backend()), std::vector<std::int32_t>{2});
}

TEST(ArfTraversal, BadInputIsAnError) {
  const arf::ValidForest forest(one_split(arf::PixelTest::two_pixel, arf::Channel::depth, 0));
  const Image<float> one_plane(4, 4, 1);
  expect_error(ErrorCode::invalid_argument, [&] { arf::traverse_dense(forest, one_plane.view()); });
  const Image<float> view = ramp(4, 4);
  Image<std::int32_t> wrong(4, 4, 2);
  expect_error(ErrorCode::size_mismatch, [&] { arf::traverse_dense(forest, view.view(), wrong.view()); });
  std::vector<arf::ViewInput> views{{view.view(), {2, 2, 4, 4}}};  // box beyond the image
  expect_error(ErrorCode::invalid_argument, [&] { arf::traverse_views(forest, views); });
  std::vector<arf::ViewInput> two(2);
  expect_error(ErrorCode::size_mismatch, [&] { arf::traverse_views(forest, two); });
  // Leaf planes whose rows are too far apart for the simd kernel's 32-bit offsets: refused before any
  // write, whichever backend runs (the view is never touched).
  Image<std::int32_t> leaves(4, 4, 1);
  ImageView<std::int32_t> far = leaves.view();
  far.row_stride = std::ptrdiff_t{1} << 30;
  far.plane_stride = far.row_stride * 4;
  expect_error(ErrorCode::invalid_argument, [&] { arf::traverse_dense(forest, view.view(), far); });
}

TEST(ArfChannels, MeanCurvatureOfACylinder) {
  // A horizontal cylinder of radius 0.5 m facing the camera: z ≈ D + y²/(2r) near its crest, so
  // H = z_yy / 2 = 1/(2r) = 1 per metre there.
  const float focal = 500.0f, radius = 0.5f, distance = 2.0f;
  Image<float> depth(41, 41);
  for (int y = 0; y < 41; ++y) {
    for (int x = 0; x < 41; ++x) {
      const float yy = (static_cast<float>(y) - 20.0f) * distance / focal;
      depth.at(x, y) = distance + radius - std::sqrt(radius * radius - yy * yy);
    }
  }
  const Image<float> channels = engine::arf_view_channels(depth.view(), focal);
  EXPECT_NEAR(channels.at(20, 20, 1), 1.0f, 0.05f);
  EXPECT_EQ(channels.at(0, 20, 1), 0.0f);  // border
}

harness::ArfDataset small_data(std::uint64_t seed, int instances) {
  harness::ArfDatasetOptions o;
  o.instances_per_class = instances;
  o.viewpoints = 6;
  o.width = o.height = 32;
  o.focal_px = 30.0f;
  o.seed = seed;
  return harness::synthetic_hanging_garments(o);
}

engine::ArfTrainingParameters small_forest(int threads) {
  engine::ArfTrainingParameters p;
  p.trees = 6;
  p.max_depth = 10;
  p.tests_per_node = 20;
  p.divergence_threshold = 0.1;
  p.threads = threads;
  p.seed = 5;
  return p;
}

TEST(ArfTraining, SameSeedSameForestAtAnyThreadCount) {
  const harness::ArfDataset data = small_data(3, 2);
  const engine::ArfModel one = engine::train_arf(data.garments, data.samples, data.classes, small_forest(1));
  const engine::ArfModel two = engine::train_arf(data.garments, data.samples, data.classes, small_forest(2));
  ASSERT_EQ(one.forest.nodes.size(), two.forest.nodes.size());
  EXPECT_EQ(0,
            std::memcmp(one.forest.nodes.data(), two.forest.nodes.data(), one.forest.nodes.size() * sizeof(arf::Node)));
  EXPECT_EQ(one.class_probability, two.class_probability);
  EXPECT_GT(arf::max_depth(one.forest), 1);
  // Leaves hold distributions; some test reads a view other than the first (an action-selection node).
  bool other_view = false;
  for (const arf::Node& n : one.forest.nodes) other_view |= !n.is_leaf() && n.viewpoint != 0;
  EXPECT_TRUE(other_view);
}

class ArfModelFile : public testing::Test {
 protected:
  void SetUp() override {
    const harness::ArfDataset data = small_data(4, 1);
    model_ = engine::train_arf(data.garments, data.samples, data.classes, small_forest(0));
    path_ =
        (std::filesystem::temp_directory_path() / ("weft_arf_test_" + std::to_string(::getpid()) + ".warf")).string();
    engine::save(model_, path_);
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::string bytes() const {
    std::ifstream in(path_, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  void write(const std::string& b) const {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(b.data(), static_cast<std::streamsize>(b.size()));
  }
  engine::ArfModel model_;
  std::string path_;
};

TEST_F(ArfModelFile, RoundTripsBitForBit) {
  const engine::ArfModel loaded = engine::load_arf_model(path_);
  EXPECT_EQ(loaded.classes, model_.classes);
  EXPECT_EQ(loaded.forest.tree_first, model_.forest.tree_first);
  ASSERT_EQ(loaded.forest.nodes.size(), model_.forest.nodes.size());
  EXPECT_EQ(0, std::memcmp(loaded.forest.nodes.data(), model_.forest.nodes.data(),
                           model_.forest.nodes.size() * sizeof(arf::Node)));
  EXPECT_EQ(loaded.class_probability, model_.class_probability);
}

TEST_F(ArfModelFile, TruncatedFileIsRejected) {
  const std::string b = bytes();
  for (std::size_t keep : {std::size_t{0}, std::size_t{5}, std::size_t{40}, b.size() / 2, b.size() - 1}) {
    write(b.substr(0, keep));
    expect_error(ErrorCode::bad_file, [&] { engine::load_arf_model(path_); });
  }
}

TEST_F(ArfModelFile, TamperedFileIsRejected) {
  std::string b = bytes();
  b[b.size() / 2] = static_cast<char>(b[b.size() / 2] ^ 0x10);
  write(b);
  try {
    engine::load_arf_model(path_);
    ADD_FAILURE() << "tampered file loaded";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::bad_file);
    EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos) << e.what();
  }
  std::string version = bytes();
  version[8] = static_cast<char>(engine::arf_file_version + 1);  // the version follows the 8-byte magic
  write(version);
  expect_error(ErrorCode::bad_file, [&] { engine::load_arf_model(path_); });
  expect_error(ErrorCode::bad_file, [&] { engine::load_arf_model(path_ + ".missing"); });
}

TEST(ArfInference, BeatsChanceOnHeldOutGarmentsAndUsesMoreViews) {
  const harness::ArfDataset train = small_data(11, 3), test = small_data(12, 1);
  const engine::ArfModel model = engine::train_arf(train.garments, train.samples, train.classes, small_forest(0));
  const arf::ValidForest forest(model.forest);
  int correct = 0, views = 0;
  for (const engine::ArfSample& s : test.samples) {
    const engine::ArfGarmentViews& g = test.garments[s.garment];
    const engine::ArfEstimate e = engine::infer_active(
        model, forest,
        [&](int k) {
          const int a = (s.start + k) % test.viewpoints;
          return arf::ViewInput{g.views[a].view(), g.boxes[a]};
        },
        g.camera);
    correct += e.garment_class == g.garment_class ? 1 : 0;
    views += e.views;
    EXPECT_GT(e.leaves, forest.trees() / 2);
  }
  const double n = static_cast<double>(test.samples.size());
  EXPECT_GT(correct / n, 2.0 / test.classes);  // chance is 1/7
  EXPECT_GT(views / n, 1.0);
}

}  // namespace
}  // namespace weft
