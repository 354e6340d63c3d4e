// Scalar reference of Active Random Forest traversal: one probe, one test, one node at a time.
#include "weft/reference/arf.hpp"

#include <cmath>

namespace weft::reference {
namespace {

float background(int channel) {
  return channel == static_cast<int>(arf::Channel::depth) ? arf::background_depth_m : arf::background_curvature;
}

// I_c(qx, qy), or the channel's background outside the image or on a NaN.
float probe(ConstImageView<float> view, int channel, float qx, float qy) {
  if (!(qx >= 0.0f && qx < static_cast<float>(view.width) && qy >= 0.0f && qy < static_cast<float>(view.height))) {
    return background(channel);
  }
  const float v = view.at(static_cast<int>(qx), static_cast<int>(qy), channel);
  return std::isnan(v) ? background(channel) : v;
}

// f1, f2 or f3 of seed 002 §IV-B from the three probe values.
float test_value(const arf::Node& n, float a, float b, float c) {
  switch (static_cast<arf::PixelTest>(n.test)) {
    case arf::PixelTest::two_pixel: return a - b;
    case arf::PixelTest::three_pixel: return (a - c) - (c - b);
    case arf::PixelTest::one_pixel: return std::fabs(a);
  }
  return 0.0f;
}

// The node's test at probes (qx[k], qy[k]), k = 0, 1, 2.
float response(const arf::Node& n, ConstImageView<float> view, const float (&qx)[3], const float (&qy)[3]) {
  const float a = probe(view, n.channel, qx[0], qy[0]);
  const float b = probe(view, n.channel, qx[1], qy[1]);
  const float c = probe(view, n.channel, qx[2], qy[2]);
  return test_value(n, a, b, c);
}

std::int32_t next_node(const arf::Node& n, float f) { return n.left + (f > n.threshold ? 1 : 0); }

std::int32_t traverse_view_tree(const arf::Forest& forest, std::span<const ArfView> views, std::int32_t i) {
  while (!forest.nodes[i].is_leaf()) {
    const arf::Node& n = forest.nodes[i];
    const ArfView& v = views[n.viewpoint];
    if (v.image.empty()) return i;  // the view this test needs has not been seen
    i = next_node(n, arf_view_test(n, v));
  }
  return i;
}

std::int32_t traverse_pixel_tree(const arf::Forest& forest, ConstImageView<float> view, int x, int y,
                                 float inverse_depth, std::int32_t i) {
  while (!forest.nodes[i].is_leaf()) {
    const arf::Node& n = forest.nodes[i];
    i = next_node(n, arf_pixel_test(n, view, x, y, inverse_depth));
  }
  return i;
}

}  // namespace

float arf_view_test(const arf::Node& n, const ArfView& view) {
  const float bx = static_cast<float>(view.garment.x), by = static_cast<float>(view.garment.y);
  const float bw = static_cast<float>(view.garment.width), bh = static_cast<float>(view.garment.height);
  float qx[3], qy[3];
  for (int k = 0; k < 3; ++k) {
    qx[k] = bx + std::floor(n.u[2 * k] * bw);
    qy[k] = by + std::floor(n.u[2 * k + 1] * bh);
  }
  return response(n, view.image, qx, qy);
}

float arf_pixel_test(const arf::Node& n, ConstImageView<float> view, int x, int y, float inverse_depth) {
  float qx[3], qy[3];
  for (int k = 0; k < 3; ++k) {
    qx[k] = static_cast<float>(x) + std::floor(n.u[2 * k] * inverse_depth);
    qy[k] = static_cast<float>(y) + std::floor(n.u[2 * k + 1] * inverse_depth);
  }
  return response(n, view, qx, qy);
}

void arf_traverse_views(const arf::Forest& forest, std::span<const ArfView> views, std::span<std::int32_t> reached) {
  for (int t = 0; t < forest.trees(); ++t) reached[t] = traverse_view_tree(forest, views, forest.tree_first[t]);
}

void arf_traverse_dense(const arf::Forest& forest, ConstImageView<float> view, ImageView<std::int32_t> leaves) {
  for (int y = 0; y < view.height; ++y) {
    for (int x = 0; x < view.width; ++x) {
      const float depth = view.at(x, y, static_cast<int>(arf::Channel::depth));
      const bool valid = std::isfinite(depth) && depth > 0.0f;
      for (int t = 0; t < forest.trees(); ++t) {
        leaves.at(x, y, t) = valid ? traverse_pixel_tree(forest, view, x, y, 1.0f / depth, forest.tree_first[t]) : -1;
      }
    }
  }
}

}  // namespace weft::reference
