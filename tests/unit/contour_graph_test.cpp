// Contour graph (seed 004, §IV-A.3) on hand-drawn skeletons whose graph is known: a Y junction, a theta
// graph (a multigraph: two nodes, three parallel edges), a loop with a tail, a ring without junctions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "weft/core/error.hpp"
#include "weft/engine/boundary/contour_graph.hpp"

namespace weft {
namespace {

// An 8-connected run from (x0, y0) to (x1, y1) along a row, a column or a 45° diagonal.
void run(Image<std::uint8_t>& image, int x0, int y0, int x1, int y1) {
  const int sx = (x1 > x0) - (x1 < x0), sy = (y1 > y0) - (y1 < y0);
  for (int x = x0, y = y0;; x += sx, y += sy) {
    image.at(x, y) = 255;
    if (x == x1 && y == y1) break;
  }
}

int pixels(const Image<std::uint8_t>& image) {
  return static_cast<int>(std::count_if(image.data(), image.data() + image.width() * image.height(),
                                        [](std::uint8_t v) { return v != 0; }));
}

bool adjacent(contour::Pixel a, contour::Pixel b) { return std::max(std::abs(a.x - b.x), std::abs(a.y - b.y)) == 1; }

// Every edge is an 8-connected chain from its `from` node to its `to` node.
void expect_connected_paths(const contour::ContourGraph& g) {
  for (const contour::ContourEdge& e : g.edges) {
    contour::Pixel previous = g.nodes[e.from];
    for (const contour::Pixel& p : e.path) {
      EXPECT_TRUE(adjacent(previous, p)) << p.x << "," << p.y;
      previous = p;
    }
    EXPECT_TRUE(adjacent(previous, g.nodes[e.to]));
  }
}

TEST(ContourGraph, YJunctionIsOneNodeWithOnlyFreeEnds) {
  Image<std::uint8_t> image(30, 30);
  run(image, 10, 10, 10, 2);
  run(image, 9, 11, 3, 17);
  run(image, 11, 11, 17, 17);
  const contour::ContourGraph g = contour::build_contour_graph(image.view());
  ASSERT_EQ(g.nodes.size(), 1u);
  EXPECT_EQ(g.nodes[0], (contour::Pixel{10, 10}));
  EXPECT_TRUE(g.edges.empty());
}

TEST(ContourGraph, ThetaGraphHasThreeParallelEdges) {
  Image<std::uint8_t> image(41, 41);
  image.at(20, 10) = image.at(20, 30) = 255;  // the two junctions
  run(image, 20, 11, 20, 29);                 // the middle line, 19 px
  for (int mirror : {0, 1}) {                 // the left line and its mirror image x → 40 − x
    const auto x = [mirror](int v) { return mirror ? 40 - v : v; };
    run(image, x(19), 9, x(15), 5);
    run(image, x(14), 6, x(10), 10);
    run(image, x(10), 11, x(10), 30);
    run(image, x(11), 31, x(15), 35);
    run(image, x(16), 34, x(19), 31);
  }
  const contour::ContourGraph g = contour::build_contour_graph(image.view());
  ASSERT_EQ(g.nodes.size(), 2u);
  EXPECT_EQ(g.nodes[0], (contour::Pixel{20, 10}));
  EXPECT_EQ(g.nodes[1], (contour::Pixel{20, 30}));
  ASSERT_EQ(g.edges.size(), 3u);
  std::size_t path_pixels = 0, shortest = g.edges[0].path.size();
  for (const contour::ContourEdge& e : g.edges) {
    EXPECT_EQ(std::min(e.from, e.to), 0);
    EXPECT_EQ(std::max(e.from, e.to), 1);
    path_pixels += e.path.size();
    shortest = std::min(shortest, e.path.size());
  }
  EXPECT_EQ(shortest, 19u);
  EXPECT_EQ(static_cast<int>(path_pixels) + 2, pixels(image));  // every pixel is on exactly one edge or a node
  expect_connected_paths(g);
}

TEST(ContourGraph, LoopReturnsToItsNodeAndTheTailIsDropped) {
  Image<std::uint8_t> image(50, 50);
  run(image, 30, 10, 39, 19);  // a diamond ring of 40 px
  run(image, 40, 20, 31, 29);
  run(image, 30, 30, 21, 21);
  run(image, 20, 20, 29, 11);
  run(image, 30, 31, 30, 40);  // a tail hanging from the ring's bottom vertex
  const contour::ContourGraph g = contour::build_contour_graph(image.view());
  ASSERT_EQ(g.nodes.size(), 1u);
  EXPECT_EQ(g.nodes[0], (contour::Pixel{30, 30}));
  ASSERT_EQ(g.edges.size(), 1u);
  EXPECT_EQ(g.edges[0].from, 0);
  EXPECT_EQ(g.edges[0].to, 0);
  EXPECT_EQ(g.edges[0].path.size(), 39u);
  expect_connected_paths(g);
}

// Junction pixels that touch (common in thinned skeletons) are joined by an edge with an empty path.
TEST(ContourGraph, AdjacentNodesShareADirectEdge) {
  Image<std::uint8_t> image(20, 20);
  image.at(10, 10) = image.at(11, 10) = 255;
  run(image, 9, 11, 6, 14);  // free ends below
  run(image, 12, 11, 15, 14);
  run(image, 9, 9, 7, 7);  // and a line over the top from one node to the other
  run(image, 7, 6, 7, 4);  // corners are cut diagonally: an L corner would itself be a junction
  run(image, 8, 3, 13, 3);
  run(image, 14, 4, 14, 7);
  run(image, 13, 8, 12, 9);
  const contour::ContourGraph g = contour::build_contour_graph(image.view());
  ASSERT_EQ(g.nodes.size(), 2u);
  ASSERT_EQ(g.edges.size(), 2u);
  const bool first_is_direct = g.edges[0].path.empty();
  const contour::ContourEdge& direct = g.edges[first_is_direct ? 0 : 1];
  const contour::ContourEdge& over_the_top = g.edges[first_is_direct ? 1 : 0];
  EXPECT_TRUE(direct.path.empty());
  EXPECT_NE(direct.from, direct.to);
  EXPECT_EQ(over_the_top.path.size(), 3u + 3u + 6u + 4u + 2u);
  expect_connected_paths(g);
}

TEST(ContourGraph, RingWithoutJunctionIsNotInTheGraph) {
  Image<std::uint8_t> image(25, 25);
  run(image, 12, 2, 20, 10);
  run(image, 19, 11, 12, 18);
  run(image, 11, 17, 4, 10);
  run(image, 5, 9, 11, 3);
  const contour::ContourGraph g = contour::build_contour_graph(image.view());
  EXPECT_TRUE(g.nodes.empty());
  EXPECT_TRUE(g.edges.empty());
}

TEST(ContourGraph, EmptyOrMultiPlaneImageIsRefused) {
  EXPECT_THROW(contour::build_contour_graph(ConstImageView<std::uint8_t>{}), Error);
  const Image<std::uint8_t> planes(4, 4, 2);
  EXPECT_THROW(contour::build_contour_graph(planes.view()), Error);
}

}  // namespace
}  // namespace weft
