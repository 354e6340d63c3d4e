// ARF traversal against OpenCV's cv::ml::RTrees: a forest trained by OpenCV on pixel-test responses and
// converted into weft's flat layout (harness/arf_rtrees.hpp) reaches, in every weft backend, leaves whose
// class votes are exactly RTrees::getVotes on the same pixels.
#include <gtest/gtest.h>

#include <opencv2/ml.hpp>
#include <vector>

#include "weft/harness/bench/arf_rtrees.hpp"
#include "weft/harness/check/arf_cases.hpp"
#include "weft/kernels/arf.hpp"
#include "weft/kernels/registry.hpp"

namespace weft {
namespace {

TEST(ArfRtreesPeer, ConvertedForestVotesAsOpenCV) {
  harness::CaseRandom random(21);
  arf::GarmentBox box;
  Image<float> view;
  do view = harness::random_view(random, 71, 53, box);
  while (box.width * box.height < 71 * 53 / 3);
  harness::RandomForestShape shape;
  shape.dense = true;
  std::vector<arf::Node> pool;
  for (int i = 0; i < 16; ++i) pool.push_back(harness::random_split(random, shape));
  std::vector<cv::Point> pixels;
  const cv::Mat features = harness::pixel_features(pool, view.view(), &pixels);
  ASSERT_GT(features.rows, 100);
  cv::Mat labels(features.rows, 1, CV_32S);
  for (int i = 0; i < features.rows; ++i) labels.at<int>(i) = (pixels[i].x / 9 + pixels[i].y / 7) % 3;

  cv::Ptr<cv::ml::RTrees> rtrees = cv::ml::RTrees::create();
  rtrees->setMaxDepth(12);
  rtrees->setMinSampleCount(2);
  rtrees->setUseSurrogates(false);
  rtrees->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, 10, 0));
  rtrees->train(cv::ml::TrainData::create(features, cv::ml::ROW_SAMPLE, labels));
  std::vector<int> leaf_class;
  const arf::ValidForest forest(harness::forest_from_rtrees(*rtrees, pool, leaf_class));
  ASSERT_EQ(forest.trees(), 10);

  cv::Mat votes;  // row 0: the class labels; row 1 + i: sample i's votes per class
  rtrees->getVotes(features, votes, 0);
  for (Backend backend : all_backends) {
    if (!backend_status(HotPath::arf, backend).usable) continue;
    ExecutionContext ctx;
    ctx.backend = backend;
    const Image<std::int32_t> leaves = arf::traverse_dense(forest, view.view(), ctx);
    int mismatches = 0;
    for (int i = 0; i < features.rows; ++i) {
      for (int c = 0; c < votes.cols; ++c) {
        int weft_votes = 0;
        for (int t = 0; t < forest.trees(); ++t) {
          weft_votes += leaf_class[leaves.at(pixels[i].x, pixels[i].y, t)] == votes.at<int>(0, c) ? 1 : 0;
        }
        mismatches += weft_votes == votes.at<int>(i + 1, c) ? 0 : 1;
      }
    }
    EXPECT_EQ(mismatches, 0) << to_string(backend);
  }
}

}  // namespace
}  // namespace weft
