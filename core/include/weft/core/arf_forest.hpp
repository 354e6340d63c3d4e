// An Active Random Forest (seed 002 §IV) as the traversal hot path sees it: every tree's nodes in one flat,
// breadth-first array of 36-byte nodes (no pointers), and the views the pixel tests read.
//
// Layout. Tree t's nodes are nodes[tree_first[t] .. tree_first[t + 1]), its root first, in breadth-first
// order; a split node's children are the adjacent pair left, left + 1 (global indices, both inside the
// tree and after the node), as in treelite's and RAPIDS FIL's dense layouts, so one traversal step is one
// node load and one add. A leaf has left = -1. Every node is plain data of 4-byte fields, so a vector
// gather can fetch field k of node i at float index 9·i + k.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace weft::arf {

// The binary tests of seed 002 §IV-B (after its ref. [2]), on channel I (depth or mean curvature):
//   two_pixel    f1 = I(u1) − I(u2)
//   three_pixel  f2 = (I(u1) − I(u3)) − (I(u3) − I(u2))
//   one_pixel    f3 = |I(u1)|   (the paper's curvature test; training draws it on the curvature channel)
enum class PixelTest : std::uint8_t { two_pixel = 0, three_pixel = 1, one_pixel = 2 };
inline constexpr int pixel_test_count = 3;

// The planes of a view image: depth in metres (NaN where the sensor saw nothing) and the mean curvature of
// the depth surface (engine::mean_curvature; 0 where undefined).
enum class Channel : std::uint8_t { depth = 0, curvature = 1 };
inline constexpr int channel_count = 2;

// A probe that leaves the image or lands on a NaN reads this instead: far behind any garment for depth (the
// convention of depth-feature forests: background is "very far"), flat for curvature.
inline constexpr float background_depth_m = 10.0f;
inline constexpr float background_curvature = 0.0f;

struct Node {
  float u[6];              // u1 = (u[0], u[1]), u2 = (u[2], u[3]), u3 = (u[4], u[5]), normalized (arf.hpp)
  float threshold;         // the split goes right when f > threshold (the paper's f > t_split)
  std::int32_t left;       // global index of the left child (right = left + 1); -1: a leaf
  std::uint8_t test;       // PixelTest
  std::uint8_t channel;    // Channel
  std::uint8_t viewpoint;  // which view's image the test reads (0 … viewpoints − 1)
  std::uint8_t unused = 0;

  bool is_leaf() const { return left < 0; }
};
static_assert(sizeof(Node) == 36, "nine 4-byte fields: the gather layout of the simd and opencl backends");
inline constexpr int node_fields = 9;
inline constexpr int node_field_left = 7;
inline constexpr int node_field_meta = 8;  // test | channel << 8 | viewpoint << 16

struct Forest {
  int viewpoints = 1;                    // |V|, the discrete viewpoints about the gripper axis
  std::vector<std::int32_t> tree_first;  // trees + 1 entries; tree_first[0] = 0, the last = nodes.size()
  std::vector<Node> nodes;

  int trees() const { return tree_first.empty() ? 0 : static_cast<int>(tree_first.size()) - 1; }
};

// The most nodes one tree may have: the simd backend packs a child's index within its tree into 27 bits
// of a node word (a depth-20 tree has at most 2^21 − 1 nodes).
inline constexpr std::int32_t max_tree_nodes = 1 << 27;

// Throws weft::Error(invalid_argument) naming the first thing wrong: no trees, a tree without nodes or
// with more than max_tree_nodes,
// children outside their tree or not after their parent, an unknown test or channel, a viewpoint ≥
// viewpoints, a non-finite offset or threshold. Every backend relies on a valid forest never to read out
// of bounds or loop.
void validate(const Forest& forest);

// A forest that passed validate(): the traversals take this, so a forest of 100 000 nodes is checked once,
// not on every 1-ms view.
class ValidForest {
 public:
  explicit ValidForest(Forest forest) : forest_(std::move(forest)) { validate(forest_); }
  const Forest& forest() const { return forest_; }
  int trees() const { return forest_.trees(); }
  int viewpoints() const { return forest_.viewpoints; }

 private:
  Forest forest_;
};

// The depth of the deepest leaf (a lone root has depth 0).
int max_depth(const Forest& forest);

// The garment's bounding box in a view, in pixels: the frame of the view-mode offsets.
struct GarmentBox {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

}  // namespace weft::arf
