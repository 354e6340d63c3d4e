// FINDDD, dispatched: validate once, then votes → integral images → descriptors, each in the chosen backend.
#include "weft/kernels/finddd.hpp"

#include <algorithm>
#include <string>

#include "../opencl/finddd_opencl.hpp"
#include "../simd/finddd_simd.hpp"
#include "weft/core/error.hpp"
#include "weft/core/trace.hpp"
#include "weft/kernels/integral.hpp"
#include "weft/kernels/registry.hpp"
#include "weft/reference/finddd.hpp"

namespace weft::finddd {
namespace {

std::string describe_box(const PixelBox& b) {
  std::string text(1, '[');
  text += std::to_string(b.x0) + "," + std::to_string(b.x1) + ")x[" + std::to_string(b.y0) + "," +
          std::to_string(b.y1) + ")";
  return text;
}

void validate_params(const Params& p) {
  (void)orientation_bins(p.orientation_bins);  // throws for an unsupported count
  require(p.cells_per_side >= 1 && p.cells_per_side <= max_cells_per_side, ErrorCode::invalid_argument,
          "FINDDD cells_per_side " + std::to_string(p.cells_per_side) + " is outside 1.." +
              std::to_string(max_cells_per_side));
  require(p.support_side >= p.cells_per_side && p.support_side <= max_support_side, ErrorCode::invalid_argument,
          "FINDDD support_side " + std::to_string(p.support_side) + " must lie in " + std::to_string(p.cells_per_side) +
              ".." + std::to_string(max_support_side) + " (at least one pixel per sub-region)");
}

void validate_normals(ConstImageView<float> normals, const Params& p) {
  require(!normals.empty() && normals.planes >= 3, ErrorCode::size_mismatch,
          "FINDDD needs a normal image with planes nx, ny, nz, got " + describe_size(normals));
  require(normals.row_stride >= normals.width && normals.plane_stride >= normals.row_stride * normals.height,
          ErrorCode::invalid_argument, "normal image strides overlap its rows or planes");
  require(normals.width >= p.support_side && normals.height >= p.support_side, ErrorCode::invalid_argument,
          "a " + std::to_string(normals.width) + "x" + std::to_string(normals.height) +
              " normal image is smaller than the " + std::to_string(p.support_side) + "-pixel FINDDD support square");
}

void validate_box(ConstImageView<float> normals, const PixelBox& box) {
  require(box.x0 >= 0 && box.y0 >= 0 && box.x0 < box.x1 && box.y0 < box.y1 && box.x1 <= normals.width &&
              box.y1 <= normals.height,
          ErrorCode::invalid_argument,
          "FINDDD box " + describe_box(box) + " is empty or not inside the " + std::to_string(normals.width) + "x" +
              std::to_string(normals.height) + " frame");
}

template <class T>
void validate_outputs(const PixelBox& box, const Params& p, ImageView<T> descriptors, ImageView<std::uint8_t> valid) {
  const bool ok = !descriptors.empty() && descriptors.width == box.width() && descriptors.height == box.height() &&
                  descriptors.planes == p.descriptor_length() && !valid.empty() && valid.width == box.width() &&
                  valid.height == box.height() && valid.planes == 1;
  require(ok, ErrorCode::size_mismatch,
          "FINDDD outputs are " + describe_size(descriptors) + " and " + describe_size(valid) + " but box " +
              describe_box(box) + " needs " + std::to_string(box.width()) + "x" + std::to_string(box.height()) + "x" +
              std::to_string(p.descriptor_length()) + " and " + std::to_string(box.width()) + "x" +
              std::to_string(box.height()) + "x1");
}

// The frame pixels whose normals can vote into a descriptor of the box: the box grown by the support square.
PixelBox voting_region(ConstImageView<float> normals, const PixelBox& box, const SupportGrid& grid) {
  const int before = grid.half(), after = grid.support_side - 1 - grid.half();
  return {std::max(0, box.x0 - before), std::max(0, box.y0 - before), std::min(normals.width, box.x1 + after),
          std::min(normals.height, box.y1 + after)};
}

// Planes nx, ny, nz of the pixels in b (a fourth plane, such as the normals hot path's curvature, is dropped).
ConstImageView<float> window(ConstImageView<float> v, const PixelBox& b) {
  return {v.data + b.y0 * v.row_stride + b.x0, b.width(), b.height(), 3, v.row_stride, v.plane_stride};
}

// Steps 1 and 2 of the header: vote planes and their int32 integral images, in `backend`.
Image<std::int32_t> vote_table(ConstImageView<float> region, const OrientationBins& bins, const Params& p,
                               Backend backend, const ExecutionContext& ctx) {
  Image<std::uint8_t> votes(region.width, region.height, bins.count());
  switch (backend) {
    case Backend::reference: reference::finddd_votes(region, bins, p.soft_voting, votes.view()); break;
    case Backend::simd: simd::finddd_votes(region, bins, p.soft_voting, votes.view(), resolved_threads(ctx)); break;
    case Backend::opencl: opencl::finddd_votes(region, bins, p.soft_voting, votes.view()); break;
  }
  ExecutionContext same_backend = ctx;
  same_backend.backend = backend;
  same_backend.allow_fallback = false;
  Image<std::int32_t> table = integral::compute<std::int32_t>(votes.view(), same_backend);
  std::int64_t all_votes = 0;
  for (int b = 0; b < bins.count(); ++b) all_votes += table.at(region.width, region.height, b);
  require(all_votes > 0, ErrorCode::invalid_argument,
          "no normal in the " + std::to_string(region.width) + "x" + std::to_string(region.height) +
              " FINDDD voting region casts a vote (all NaN, or all facing away from the camera)");
  return table;
}

// compute_in_box for either output type (float, or the compact uint8).
template <class T>
void describe_in_box(ConstImageView<float> normals, const PixelBox& box, const Params& params, ImageView<T> descriptors,
                     ImageView<std::uint8_t> valid, const ExecutionContext& ctx) {
  validate_params(params);
  validate_normals(normals, params);
  validate_box(normals, box);
  validate_outputs(box, params, descriptors, valid);
  const OrientationBins bins = orientation_bins(params.orientation_bins);
  const SupportGrid grid = params.grid();
  const PixelBox region = voting_region(normals, box, grid);
  const ConstImageView<float> region_normals = window(normals, region);
  const Backend backend = select_backend(HotPath::finddd, ctx);
  const trace::Scope scope("finddd", "kernel", to_string(backend));
  const Image<std::int32_t> table = vote_table(region_normals, bins, params, backend, ctx);
  const int ox = box.x0 - region.x0, oy = box.y0 - region.y0;
  switch (backend) {
    case Backend::reference:
      reference::finddd_describe(table.view(), region_normals, grid, ox, oy, descriptors, valid);
      break;
    case Backend::simd:
      simd::finddd_describe(table.view(), region_normals, grid, ox, oy, descriptors, valid, resolved_threads(ctx));
      break;
    case Backend::opencl:
      opencl::finddd_describe(table.view(), region_normals, grid, ox, oy, descriptors, valid);
      break;
  }
}

}  // namespace

void compute_in_box(ConstImageView<float> normals, const PixelBox& box, const Params& params,
                    ImageView<float> descriptors, ImageView<std::uint8_t> valid, const ExecutionContext& ctx) {
  describe_in_box(normals, box, params, descriptors, valid, ctx);
}

void compute_in_box(ConstImageView<float> normals, const PixelBox& box, const Params& params,
                    ImageView<std::uint8_t> descriptors, ImageView<std::uint8_t> valid, const ExecutionContext& ctx) {
  describe_in_box(normals, box, params, descriptors, valid, ctx);
}

DescriptorImage compute_in_box(ConstImageView<float> normals, const PixelBox& box, const Params& params,
                               const ExecutionContext& ctx) {
  validate_params(params);
  validate_box(normals, box);
  DescriptorImage out{Image<float>(box.width(), box.height(), params.descriptor_length()),
                      Image<std::uint8_t>(box.width(), box.height())};
  compute_in_box(normals, box, params, out.descriptors.view(), out.valid.view(), ctx);
  return out;
}

DescriptorImage compute_dense(ConstImageView<float> normals, const Params& params, const ExecutionContext& ctx) {
  return compute_in_box(normals, PixelBox{0, 0, normals.width, normals.height}, params, ctx);
}

CompactDescriptorImage compute_in_box_compact(ConstImageView<float> normals, const PixelBox& box, const Params& params,
                                              const ExecutionContext& ctx) {
  validate_params(params);
  validate_box(normals, box);
  CompactDescriptorImage out{Image<std::uint8_t>(box.width(), box.height(), params.descriptor_length()),
                             Image<std::uint8_t>(box.width(), box.height())};
  compute_in_box(normals, box, params, out.descriptors.view(), out.valid.view(), ctx);
  return out;
}

CompactDescriptorImage compute_dense_compact(ConstImageView<float> normals, const Params& params,
                                             const ExecutionContext& ctx) {
  return compute_in_box_compact(normals, PixelBox{0, 0, normals.width, normals.height}, params, ctx);
}

PointDescriptors compute_at_points(ConstImageView<float> normals, const std::vector<PixelPoint>& points,
                                   const Params& params, const ExecutionContext& ctx) {
  validate_params(params);
  validate_normals(normals, params);
  PointDescriptors out;
  if (points.empty()) return out;
  PixelBox hull{normals.width, normals.height, 0, 0};
  for (const PixelPoint& q : points) {
    require(q.x >= 0 && q.y >= 0 && q.x < normals.width && q.y < normals.height, ErrorCode::invalid_argument,
            "FINDDD point (" + std::to_string(q.x) + "," + std::to_string(q.y) + ") is outside the " +
                std::to_string(normals.width) + "x" + std::to_string(normals.height) + " frame");
    hull = {std::min(hull.x0, q.x), std::min(hull.y0, q.y), std::max(hull.x1, q.x + 1), std::max(hull.y1, q.y + 1)};
  }
  const OrientationBins bins = orientation_bins(params.orientation_bins);
  const SupportGrid grid = params.grid();
  const PixelBox region = voting_region(normals, hull, grid);
  const ConstImageView<float> region_normals = window(normals, region);
  const Image<std::int32_t> table = vote_table(region_normals, bins, params, select_backend(HotPath::finddd, ctx), ctx);
  const int length = params.descriptor_length();
  out.values.resize(points.size() * static_cast<std::size_t>(length));
  out.valid.resize(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    // One pixel as a 1×1 image whose planes are the point's consecutive values.
    ImageView<float> one{out.values.data() + k * length, 1, 1, length, 1, 1};
    ImageView<std::uint8_t> one_valid{out.valid.data() + k, 1, 1, 1, 1, 1};
    reference::finddd_describe(table.view(), region_normals, grid, points[k].x - region.x0, points[k].y - region.y0,
                               one, one_valid);
  }
  return out;
}

}  // namespace weft::finddd
