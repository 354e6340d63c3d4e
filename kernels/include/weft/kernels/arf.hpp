// Active Random Forest traversal (seed 002 §IV): the pixel tests f1, f2, f3 over a view's depth and
// mean-curvature channels, evaluated down every tree of a flat forest (weft/core/arf_forest.hpp), for
// one garment seen from a set of viewpoints (view mode) or for every pixel of one view (dense mode).
//
// The function, exactly. A view is a two-plane float image: plane 0 depth in metres, plane 1 mean
// curvature (Channel). A probe at (qx, qy) on channel c reads I_c(qx, qy) when 0 ≤ qx < width and
// 0 ≤ qy < height and the value is not NaN, else background_depth_m or background_curvature. A node's test
// f is PixelTest on its channel at probes p1, p2, p3 (each test using the ones it names; a backend may skip
// reading the others, which cannot change f), and traversal goes to left + 1 when f > threshold, else to
// left. Where the probes are:
//
//  - View mode: one sample per garment (the paper's unit of classification). Offsets are fractions of the
//    garment's bounding box in the view the node names: qx = box.x + floor(ux · box.width), qy likewise.
//    Why the box: the garment hangs at a varying distance and its size varies within a class, and a test
//    placed relative to the box ("the upper left of the garment") means the same thing on every sample;
//    offsets outside [0, 1] reach beside the garment, and may leave the image.
//  - Dense mode: one sample per pixel (x, y) whose depth d is finite and > 0 (others get -1 in every tree).
//    Offsets are in pixel·metres scaled by 1/depth: with r = 1 / d (one division per pixel),
//    qx = x + floor(ux · r), qy likewise, so a test spans the same metric distance on the garment at any
//    range (Shotton et al.'s depth-invariant offsets).
//    Every test reads this one view whatever its viewpoint.
//
// Every step is one IEEE float operation in this order (r = 1 / d once; a multiply, floor, an add; the
// differences of f2 left to right; |·| and one compare), with no contraction into fused multiply-adds and
// a correctly rounded divide in OpenCL, so every backend and every thread count reaches the same node:
// leaf indices are bit-identical.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "weft/core/arf_forest.hpp"
#include "weft/core/image.hpp"
#include "weft/kernels/backend.hpp"

namespace weft::arf {

// One viewpoint's image and garment box; an empty image means the viewpoint has not been seen.
struct ViewInput {
  ConstImageView<float> image;
  GarmentBox garment;
};

// View mode. views[v] is viewpoint v (views.size() == forest.viewpoints()); views[v].image two planes of
// any size (sizes may differ between views). reached[t] is the node where tree t stopped: a leaf, or the
// first split node whose viewpoint has not been seen (an action-selection boundary, seed 002 Alg. 1).
// Throws weft::Error: size_mismatch for a wrong views or reached size, invalid_argument for a seen view
// without two planes or with a box outside it or empty.
void traverse_views(const ValidForest& forest, std::span<const ViewInput> views, std::span<std::int32_t> reached,
                    const ExecutionContext& ctx = {});
std::vector<std::int32_t> traverse_views(const ValidForest& forest, std::span<const ViewInput> views,
                                         const ExecutionContext& ctx = {});

// Dense mode. leaves has the view's width and height and one plane per tree: plane t, pixel (x, y) is
// the global index of the leaf tree t reaches from that pixel, or -1 where the pixel's depth is invalid.
// Throws weft::Error: invalid_argument for an empty view or one without two planes, or a view or leaf
// plane too large to index with 32 bits; size_mismatch for leaves of another shape.
void traverse_dense(const ValidForest& forest, ConstImageView<float> view, ImageView<std::int32_t> leaves,
                    const ExecutionContext& ctx = {});
Image<std::int32_t> traverse_dense(const ValidForest& forest, ConstImageView<float> view,
                                   const ExecutionContext& ctx = {});

}  // namespace weft::arf
