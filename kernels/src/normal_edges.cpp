// Normal-based edge detection, dispatched: validate once, then run the chosen backend.
#include "weft/kernels/normal_edges.hpp"

#include <cmath>

#include "../opencl/normal_edges_opencl.hpp"
#include "../simd/normal_edges_simd.hpp"
#include "weft/core/error.hpp"
#include "weft/core/trace.hpp"
#include "weft/kernels/registry.hpp"
#include "weft/reference/normal_edges.hpp"

namespace weft::normal_edges {
namespace {

static_assert(reference::normal_edges_edge_value == edge_value, "every backend writes the same value");

void validate(ConstImageView<float> frames, const CameraIntrinsics& camera, const Params& params,
              ImageView<std::uint8_t> edges) {
  require(!frames.empty(), ErrorCode::invalid_argument,
          "normal-based edges of an empty " + describe_size(frames) + " depth input");
  require(frames.planes <= max_frames, ErrorCode::invalid_argument,
          std::to_string(frames.planes) + " depth frames to smooth over, more than " + std::to_string(max_frames));
  require(frames.row_stride >= frames.width, ErrorCode::invalid_argument, "depth view rows overlap");
  validate(camera);
  require(camera.width == frames.width && camera.height == frames.height, ErrorCode::size_mismatch,
          "camera is " + std::to_string(camera.width) + "x" + std::to_string(camera.height) + " but the depth is " +
              describe_size(frames));
  require(params.spatial_radius >= 0 && params.spatial_radius <= max_spatial_radius, ErrorCode::invalid_argument,
          "spatial smoothing radius " + std::to_string(params.spatial_radius) + " (needs 0 to " +
              std::to_string(max_spatial_radius) + ")");
  require(std::isfinite(params.threshold), ErrorCode::invalid_argument, "edge threshold is not finite");
  require(!edges.empty() && edges.width == frames.width && edges.height == frames.height && edges.planes == 1,
          ErrorCode::size_mismatch,
          "edge image is " + describe_size(edges) + " but the depth needs " + std::to_string(frames.width) + "x" +
              std::to_string(frames.height) + "x1");
  require(edges.row_stride >= edges.width, ErrorCode::invalid_argument, "edge view rows overlap");
}

}  // namespace

void detect(ConstImageView<float> frames, const CameraIntrinsics& camera, const Params& params,
            ImageView<std::uint8_t> edges, const ExecutionContext& ctx) {
  validate(frames, camera, params, edges);
  const FloatCamera c = float_camera(camera);
  const float constants[4] = {c.cx, c.cy, c.inv_fx, c.inv_fy};
  const Backend backend = select_backend(HotPath::normal_edges, ctx);
  const trace::Scope scope("normal_edges", "kernel", to_string(backend));
  switch (backend) {
    case Backend::reference:
      return reference::normal_edges(frames, c.cx, c.cy, c.inv_fx, c.inv_fy, params.spatial_radius, params.threshold,
                                     edges);
    case Backend::simd:
      return simd::normal_edges(frames, constants, params.spatial_radius, params.threshold, edges,
                                resolved_threads(ctx));
    case Backend::opencl:
      return opencl::normal_edges(frames, constants, params.spatial_radius, params.threshold, edges);
  }
  throw Error(ErrorCode::invalid_argument, "unknown backend");
}

Image<std::uint8_t> detect(ConstImageView<float> frames, const CameraIntrinsics& camera, const Params& params,
                           const ExecutionContext& ctx) {
  require(!frames.empty(), ErrorCode::invalid_argument,
          "normal-based edges of an empty " + describe_size(frames) + " depth input");
  Image<std::uint8_t> edges(frames.width, frames.height);
  detect(frames, camera, params, edges.view(), ctx);
  return edges;
}

}  // namespace weft::normal_edges
