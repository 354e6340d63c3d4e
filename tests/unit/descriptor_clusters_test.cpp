// k-means clusters of dense FINDDD descriptors: regions of different surface orientation get different
// labels, invalid pixels get none, the same seed repeats, and bad parameters are refused.
#include <gtest/gtest.h>

#include "weft/core/error.hpp"
#include "weft/engine/recognition/descriptor_clusters.hpp"
#include "weft/harness/check/finddd_cases.hpp"

namespace weft {
namespace {

// Left half faces the camera, right half is tilted 45° about the vertical axis; descriptors near the seam mix.
finddd::DescriptorImage two_planes() {
  Image<float> normals = harness::constant_normals(120, 80, 0.0f, 0.0f, -1.0f);
  const float t = 0.70710678f;
  for (int y = 0; y < normals.height(); ++y) {
    for (int x = normals.width() / 2; x < normals.width(); ++x) {
      normals.at(x, y, 0) = t;
      normals.at(x, y, 1) = 0.0f;
      normals.at(x, y, 2) = -t;
    }
  }
  finddd::Params params;
  params.support_side = 21;
  return finddd::compute_dense(normals.view(), params);
}

engine::ClusterParams two_clusters() {
  engine::ClusterParams params;
  params.clusters = 2;
  params.sample_step = 2;
  return params;
}

TEST(DescriptorClusters, SeparatesTwoOrientationsAndSkipsInvalidPixels) {
  const finddd::DescriptorImage d = two_planes();
  const engine::DescriptorClusters c = engine::cluster_descriptors(d, two_clusters());
  EXPECT_EQ(c.labels.at(0, 0), -1);  // the support square does not fit at the corner
  const std::int32_t left = c.labels.at(20, 40), right = c.labels.at(99, 40);
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  EXPECT_NE(left, right);
  std::int64_t valid = 0;
  for (int y = 0; y < d.valid.height(); ++y) {
    for (int x = 0; x < d.valid.width(); ++x) {
      valid += d.valid.at(x, y);
      EXPECT_EQ(c.labels.at(x, y) >= 0, d.valid.at(x, y) == 1);
      // Pixels whose support square lies wholly on one plane see the same descriptor as the probes above.
      if (d.valid.at(x, y) == 1 && x + 10 < 60) {
        EXPECT_EQ(c.labels.at(x, y), left);
      }
      if (d.valid.at(x, y) == 1 && x - 10 >= 60) {
        EXPECT_EQ(c.labels.at(x, y), right);
      }
    }
  }
  EXPECT_EQ(c.sizes[0] + c.sizes[1], valid);
}

TEST(DescriptorClusters, TheSameSeedGivesTheSameLabels) {
  const finddd::DescriptorImage d = two_planes();
  engine::ClusterParams params = two_clusters();
  params.clusters = 5;
  params.seed = 7;
  EXPECT_EQ(engine::cluster_descriptors(d, params).labels, engine::cluster_descriptors(d, params).labels);
}

TEST(DescriptorClusters, RefusesBadParameters) {
  const finddd::DescriptorImage d = two_planes();
  engine::ClusterParams params = two_clusters();
  params.clusters = 1;
  EXPECT_THROW(engine::cluster_descriptors(d, params), Error);
  params.clusters = engine::max_clusters + 1;
  EXPECT_THROW(engine::cluster_descriptors(d, params), Error);
  params = two_clusters();
  params.sample_step = 0;
  EXPECT_THROW(engine::cluster_descriptors(d, params), Error);
  params = two_clusters();
  params.sample_step = 1000;  // one sampled pixel, and it is invalid
  EXPECT_THROW(engine::cluster_descriptors(d, params), Error);
}

}  // namespace
}  // namespace weft
