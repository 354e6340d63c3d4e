// Active Random Forest traversal, dispatched: validate once, then run the chosen backend.
#include "weft/kernels/arf.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "../opencl/arf_opencl.hpp"
#include "../simd/arf_simd.hpp"
#include "weft/core/error.hpp"
#include "weft/core/trace.hpp"
#include "weft/kernels/registry.hpp"
#include "weft/reference/arf.hpp"

namespace weft::arf {
namespace {

void validate_view(ConstImageView<float> view, const std::string& what) {
  require(!view.empty(), ErrorCode::invalid_argument, what + " is an empty " + describe_size(view) + " image");
  require(view.planes == channel_count, ErrorCode::invalid_argument,
          what + " needs " + std::to_string(channel_count) + " planes (depth, mean curvature), not " +
              std::to_string(view.planes));
  require(view.row_stride >= view.width && view.plane_stride >= view.row_stride * view.height,
          ErrorCode::invalid_argument, what + " rows or planes overlap");
  // The simd and opencl kernels index a view, and simd its copy with a one-pixel border, with 32-bit integers.
  const auto padded_plane = static_cast<std::ptrdiff_t>(view.width + 2) * (view.height + 2);
  require(std::max(view.plane_stride, padded_plane) * channel_count <= std::numeric_limits<std::int32_t>::max(),
          ErrorCode::invalid_argument, what + " " + describe_size(view) + " is too large to index with 32 bits");
}

std::vector<reference::ArfView> checked_views(const ValidForest& forest, std::span<const ViewInput> views) {
  require(
      static_cast<int>(views.size()) == forest.viewpoints(), ErrorCode::size_mismatch,
      std::to_string(views.size()) + " views for a forest of " + std::to_string(forest.viewpoints()) + " viewpoints");
  std::vector<reference::ArfView> out;
  for (std::size_t v = 0; v < views.size(); ++v) {
    const ViewInput& in = views[v];
    out.push_back({in.image, in.garment});
    if (in.image.empty()) continue;
    const std::string what = "view " + std::to_string(v);
    validate_view(in.image, what);
    const GarmentBox& b = in.garment;
    require(b.width >= 1 && b.height >= 1 && b.x >= 0 && b.y >= 0 && b.x + b.width <= in.image.width &&
                b.y + b.height <= in.image.height,
            ErrorCode::invalid_argument,
            what + ": garment box " + std::to_string(b.width) + "x" + std::to_string(b.height) + " at (" +
                std::to_string(b.x) + "," + std::to_string(b.y) + ") is empty or outside the " +
                describe_size(in.image) + " image");
  }
  return out;
}

}  // namespace

void traverse_views(const ValidForest& forest, std::span<const ViewInput> views, std::span<std::int32_t> reached,
                    const ExecutionContext& ctx) {
  const std::vector<reference::ArfView> checked = checked_views(forest, views);
  require(static_cast<int>(reached.size()) == forest.trees(), ErrorCode::size_mismatch,
          std::to_string(reached.size()) + " results for a forest of " + std::to_string(forest.trees()) + " trees");
  const Backend backend = select_backend(HotPath::arf, ctx);
  const trace::Scope scope("arf_views", "kernel", to_string(backend));
  switch (backend) {
    case Backend::reference: return reference::arf_traverse_views(forest.forest(), checked, reached);
    case Backend::simd: return simd::arf_traverse_views(forest.forest(), checked, reached);
    case Backend::opencl: return opencl::arf_traverse_views(forest.forest(), checked, reached);
  }
  throw Error(ErrorCode::invalid_argument, "unknown backend");
}

std::vector<std::int32_t> traverse_views(const ValidForest& forest, std::span<const ViewInput> views,
                                         const ExecutionContext& ctx) {
  std::vector<std::int32_t> reached(static_cast<std::size_t>(forest.trees()));
  traverse_views(forest, views, reached, ctx);
  return reached;
}

void traverse_dense(const ValidForest& forest, ConstImageView<float> view, ImageView<std::int32_t> leaves,
                    const ExecutionContext& ctx) {
  validate_view(view, "ARF dense view");
  require(
      !leaves.empty() && leaves.width == view.width && leaves.height == view.height && leaves.planes == forest.trees(),
      ErrorCode::size_mismatch,
      "leaves are " + describe_size(leaves) + " but the " + describe_size(view) + " view and " +
          std::to_string(forest.trees()) + " trees need " + std::to_string(view.width) + "x" +
          std::to_string(view.height) + "x" + std::to_string(forest.trees()));
  // The simd kernel addresses a pixel's result in a leaf plane with a 32-bit offset.
  require(leaves.row_stride * leaves.height <= std::numeric_limits<std::int32_t>::max(), ErrorCode::invalid_argument,
          "leaf planes of " + describe_size(leaves) + " are too large to index with 32 bits");
  const Backend backend = select_backend(HotPath::arf, ctx);
  const trace::Scope scope("arf_dense", "kernel", to_string(backend));
  switch (backend) {
    case Backend::reference: return reference::arf_traverse_dense(forest.forest(), view, leaves);
    case Backend::simd: return simd::arf_traverse_dense(forest.forest(), view, leaves, resolved_threads(ctx));
    case Backend::opencl: return opencl::arf_traverse_dense(forest.forest(), view, leaves);
  }
  throw Error(ErrorCode::invalid_argument, "unknown backend");
}

Image<std::int32_t> traverse_dense(const ValidForest& forest, ConstImageView<float> view, const ExecutionContext& ctx) {
  validate_view(view, "ARF dense view");
  Image<std::int32_t> leaves(view.width, view.height, forest.trees());
  traverse_dense(forest, view, leaves.view(), ctx);
  return leaves;
}

}  // namespace weft::arf
