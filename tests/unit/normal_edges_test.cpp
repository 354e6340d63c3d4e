// Normal-based edges (seed 004 §IV-A.1) on depth images whose edges are known: none on a tilted plane, a
// closed ring around a raised box, temporal smoothing that removes flicker; and bad input as weft::Error.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "../usable_backend_test.hpp"
#include "weft/core/error.hpp"
#include "weft/kernels/normal_edges.hpp"
#include "weft/kernels/registry.hpp"

namespace weft {
namespace {

CameraIntrinsics camera(int w, int h) {
  CameraIntrinsics c;
  c.width = w;
  c.height = h;
  c.cx = w / 2.0;
  c.cy = h / 2.0;
  return c;
}

int count_edges(const Image<std::uint8_t>& edges, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) n += edges.at(x, y) == normal_edges::edge_value ? 1 : 0;
  return n;
}

class NormalEdges : public UsableBackendTest<HotPath::normal_edges> {
 protected:
  ExecutionContext ctx() const {
    ExecutionContext c;
    c.backend = GetParam();
    return c;
  }
};

TEST_P(NormalEdges, TiltedPlaneHasNoEdges) {
  Image<float> depth(80, 60);
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 80; ++x) depth.at(x, y) = 1.0f + 0.002f * static_cast<float>(x + y);
  const Image<std::uint8_t> edges = normal_edges::detect(depth.view(), camera(80, 60), {}, ctx());
  // Within r + 1 px of the border the spatial window is one-sided, which bends a tilted plane at its corners.
  EXPECT_EQ(count_edges(edges, 2, 2, 78, 58), 0);
}

TEST_P(NormalEdges, RaisedBoxIsRingedByEdgesAndItsInsideIsNot) {
  Image<float> depth(90, 70, 1, 1.2f);
  for (int y = 20; y < 50; ++y)
    for (int x = 25; x < 65; ++x) depth.at(x, y) = 1.0f;
  const Image<std::uint8_t> edges = normal_edges::detect(depth.view(), camera(90, 70), {}, ctx());
  EXPECT_EQ(count_edges(edges, 30, 25, 60, 45), 0);  // the flat top
  EXPECT_EQ(count_edges(edges, 0, 0, 90, 15), 0);    // the flat table
  for (int x = 28; x < 62; ++x) {                    // every column crosses the top and bottom sides
    EXPECT_GT(count_edges(edges, x, 16, x + 1, 24), 0) << x;
    EXPECT_GT(count_edges(edges, x, 46, x + 1, 54), 0) << x;
  }
}

TEST_P(NormalEdges, TemporalMeanIgnoresHolesInSomeFrames) {
  // Frame 1 loses half its readings; the mean of the remaining valid frame is the same plane, so no edges.
  Image<float> frames(40, 30, 2);
  for (int i = 0; i < 2; ++i)
    for (int y = 0; y < 30; ++y)
      for (int x = 0; x < 40; ++x)
        frames.at(x, y, i) = (i == 1 && (x + y) % 2 == 0) ? std::numeric_limits<float>::quiet_NaN() : 1.5f;
  const Image<std::uint8_t> edges = normal_edges::detect(frames.view(), camera(40, 30), {}, ctx());
  EXPECT_EQ(count_edges(edges, 0, 0, 40, 30), 0);
}

TEST_P(NormalEdges, BadInputIsAnError) {
  Image<float> depth(10, 10, 1, 1.0f);
  normal_edges::Params bad_radius;
  bad_radius.spatial_radius = normal_edges::max_spatial_radius + 1;
  EXPECT_THROW(normal_edges::detect(depth.view(), camera(10, 10), bad_radius, ctx()), Error);
  normal_edges::Params bad_threshold;
  bad_threshold.threshold = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(normal_edges::detect(depth.view(), camera(10, 10), bad_threshold, ctx()), Error);
  EXPECT_THROW(normal_edges::detect(depth.view(), camera(11, 10), {}, ctx()), Error);
  Image<std::uint8_t> small(9, 10);
  EXPECT_THROW(normal_edges::detect(depth.view(), camera(10, 10), {}, small.view(), ctx()), Error);
  EXPECT_THROW(normal_edges::detect(ConstImageView<float>{}, camera(10, 10), {}, ctx()), Error);
}

INSTANTIATE_TEST_SUITE_P(Backends, NormalEdges, testing::ValuesIn(all_backends), backend_name);

}  // namespace
}  // namespace weft
