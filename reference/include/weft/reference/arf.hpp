// Scalar reference of Active Random Forest traversal: the specification the fast backends are checked
// against (the function is stated in kernels/include/weft/kernels/arf.hpp).
#pragma once

#include <cstdint>
#include <span>

#include "weft/core/arf_forest.hpp"
#include "weft/core/image.hpp"

namespace weft::reference {

// One seen view for the reference: image (two planes) and garment box; an empty image is unseen.
struct ArfView {
  ConstImageView<float> image;
  arf::GarmentBox garment;
};

// The response f of split node n (seed 002 §IV-B) on one sample: view mode at the view's garment box,
// dense mode at pixel (x, y) whose depth d is finite and > 0, given r = 1.0f / d. Training evaluates candidate tests
// with these, so the trees it grows are traversed exactly as they were scored.
float arf_view_test(const arf::Node& n, const ArfView& view);
float arf_pixel_test(const arf::Node& n, ConstImageView<float> view, int x, int y, float inverse_depth);

// Sizes are checked by the dispatcher. reached[t]: where tree t stopped.
void arf_traverse_views(const arf::Forest& forest, std::span<const ArfView> views, std::span<std::int32_t> reached);

// leaves: one plane per tree, -1 where the pixel's depth is not finite and > 0.
void arf_traverse_dense(const arf::Forest& forest, ConstImageView<float> view, ImageView<std::int32_t> leaves);

}  // namespace weft::reference
