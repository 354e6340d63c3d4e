// Surface normals, dispatched: validate the cloud and the parameters once, then run the chosen backend.
#include "weft/kernels/normals.hpp"

#include <cmath>
#include <string>

#include "../opencl/normals_opencl.hpp"
#include "../simd/normals_simd.hpp"
#include "weft/core/error.hpp"
#include "weft/core/trace.hpp"
#include "weft/kernels/registry.hpp"
#include "weft/reference/normals.hpp"

namespace weft::normals {
namespace {

void validate_sizes(const OrganizedCloud& cloud, ConstImageView<float> out) {
  require(cloud.width() > 0 && cloud.height() > 0, ErrorCode::invalid_argument,
          "surface normals of an empty " + describe_size(cloud.z.view()) + " cloud");
  require(cloud.x.width() == cloud.width() && cloud.x.height() == cloud.height() && cloud.y.width() == cloud.width() &&
              cloud.y.height() == cloud.height(),
          ErrorCode::size_mismatch,
          "cloud planes differ in size: x " + describe_size(cloud.x.view()) + ", y " + describe_size(cloud.y.view()) +
              ", z " + describe_size(cloud.z.view()));
  require(
      out.width == cloud.width() && out.height == cloud.height() && out.planes == normal_planes && out.data != nullptr,
      ErrorCode::size_mismatch,
      "normal image is " + describe_size(out) + " but a " + std::to_string(cloud.width()) + "x" +
          std::to_string(cloud.height()) + " cloud needs " + std::to_string(cloud.width()) + "x" +
          std::to_string(cloud.height()) + "x" + std::to_string(normal_planes));
  require(out.row_stride >= out.width && out.plane_stride >= out.row_stride * out.height, ErrorCode::invalid_argument,
          "normal image view strides overlap its rows or planes");
}

// A point is either missing (NaN in x, y and z) or finite in all three; anything else is refused by name.
void validate_points(const OrganizedCloud& cloud) {
  const float* x = cloud.x.data();
  const float* y = cloud.y.data();
  const float* z = cloud.z.data();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const bool finite = std::isfinite(x[i]) && std::isfinite(y[i]) && std::isfinite(z[i]);
    const bool missing = std::isnan(x[i]) && std::isnan(y[i]) && std::isnan(z[i]);
    if (finite || missing) continue;
    const auto u = static_cast<int>(i % static_cast<std::size_t>(cloud.width()));
    const auto v = static_cast<int>(i / static_cast<std::size_t>(cloud.width()));
    throw Error(ErrorCode::invalid_argument,
                "cloud point at u=" + std::to_string(u) + ", v=" + std::to_string(v) + " is (" + std::to_string(x[i]) +
                    ", " + std::to_string(y[i]) + ", " + std::to_string(z[i]) +
                    "): a point must be finite in x, y and z, or NaN in all three (missing)");
  }
}

void validate_params(const NormalParams& params) {
  require(params.method == Method::covariance || params.method == Method::average_3d_gradient,
          ErrorCode::invalid_argument, "unknown normal estimation method");
  require(std::isfinite(params.normal_smoothing_size) && params.normal_smoothing_size > 2.0f,
          ErrorCode::invalid_argument,
          "normal_smoothing_size " + std::to_string(params.normal_smoothing_size) +
              " must be finite and > 2 (no window of side ≤ 2 px gives a normal)");
  require(std::isfinite(params.max_depth_change_factor) && params.max_depth_change_factor > 0.0f,
          ErrorCode::invalid_argument,
          "max_depth_change_factor " + std::to_string(params.max_depth_change_factor) + " must be finite and > 0");
}

}  // namespace

void compute(const OrganizedCloud& cloud, const NormalParams& params, ImageView<float> normals,
             const ExecutionContext& ctx) {
  validate_sizes(cloud, normals);
  validate_params(params);
  validate_points(cloud);
  const Backend backend = select_backend(HotPath::normals, ctx);
  const trace::Scope scope("normals", "kernel", to_string(backend));
  switch (backend) {
    case Backend::reference: reference::normals(cloud, params, normals); break;
    case Backend::simd: simd::normals(cloud, params, normals, resolved_threads(ctx)); break;
    case Backend::opencl: opencl::normals(cloud, params, normals); break;
  }
}

Image<float> compute(const OrganizedCloud& cloud, const NormalParams& params, const ExecutionContext& ctx) {
  Image<float> normals(cloud.width(), cloud.height(), normal_planes);
  compute(cloud, params, normals.view(), ctx);
  return normals;
}

}  // namespace weft::normals
