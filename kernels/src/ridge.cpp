// The multiscale ridge filter, dispatched: validate once, then run the chosen backend.
#include "weft/kernels/ridge.hpp"

#include <cmath>
#include <string>

#include "../opencl/ridge_opencl.hpp"
#include "../simd/ridge_simd.hpp"
#include "weft/core/error.hpp"
#include "weft/core/trace.hpp"
#include "weft/kernels/registry.hpp"
#include "weft/reference/ridge.hpp"

namespace weft::ridge {
namespace {

void validate_sigmas(const std::vector<float>& sigmas) {
  require(!sigmas.empty() && static_cast<int>(sigmas.size()) <= max_scales, ErrorCode::invalid_argument,
          "ridge filter takes 1 to " + std::to_string(max_scales) + " scales, not " + std::to_string(sigmas.size()));
  for (float s : sigmas) {
    require(std::isfinite(s) && s >= 0.5f && s <= 32.0f, ErrorCode::invalid_argument,
            "ridge scale sigma " + std::to_string(s) + " px is outside [0.5, 32]");
  }
}

void validate_heights(ConstImageView<float> height) {
  for (int y = 0; y < height.height; ++y) {
    const float* row = height.row(y);
    // NaN is a documented hole; anything else must be a finite height within the bound. The row is tested
    // without branches (so that it vectorizes), the message built only for the offending pixel.
    bool fine = true;
    for (int x = 0; x < height.width; ++x) fine &= std::isnan(row[x]) | (std::fabs(row[x]) <= max_abs_height);
    if (fine) continue;
    for (int x = 0; x < height.width; ++x) {
      if (std::isnan(row[x]) || std::fabs(row[x]) <= max_abs_height) continue;
      throw Error(ErrorCode::invalid_argument, "ridge filter input (" + std::to_string(x) + "," + std::to_string(y) +
                                                   ") = " + std::to_string(row[x]) + " is infinite or beyond ±" +
                                                   std::to_string(max_abs_height));
    }
  }
}

void validate(ConstImageView<float> height, ImageView<float> maps, const Params& params) {
  require(!height.empty(), ErrorCode::invalid_argument, "ridge filter of an empty " + describe_size(height) + " image");
  require(height.planes == 1, ErrorCode::invalid_argument,
          "ridge filter takes one height plane, not " + std::to_string(height.planes));
  require(height.width >= min_side && height.height >= min_side, ErrorCode::invalid_argument,
          "ridge filter needs at least " + std::to_string(min_side) + "x" + std::to_string(min_side) + " pixels, not " +
              describe_size(height));
  require(height.row_stride >= height.width, ErrorCode::invalid_argument, "input view rows overlap");
  require(!maps.empty() && maps.width == height.width && maps.height == height.height && maps.planes == plane_count,
          ErrorCode::size_mismatch,
          "ridge maps are " + describe_size(maps) + " but the " + describe_size(height) + " input needs " +
              std::to_string(height.width) + "x" + std::to_string(height.height) + "x" + std::to_string(plane_count));
  require(maps.row_stride >= maps.width && maps.plane_stride >= maps.row_stride * maps.height,
          ErrorCode::invalid_argument, "ridge maps view rows or planes overlap");
  validate_sigmas(params.sigmas);
  require(params.pyramid_levels >= 0 && params.pyramid_levels <= max_pyramid_levels, ErrorCode::invalid_argument,
          "ridge pyramid levels must be 0 to " + std::to_string(max_pyramid_levels) + ", not " +
              std::to_string(params.pyramid_levels));
  validate_heights(height);
}

}  // namespace

void filter(ConstImageView<float> height, ImageView<float> maps, const Params& params, const ExecutionContext& ctx) {
  validate(height, maps, params);
  const Backend backend = select_backend(HotPath::ridge, ctx);
  const trace::Scope scope("ridge", "kernel", to_string(backend));
  switch (backend) {
    case Backend::reference: return reference::ridge(height, maps, params.sigmas, params.pyramid_levels);
    case Backend::simd: return simd::ridge(height, maps, params.sigmas, params.pyramid_levels, resolved_threads(ctx));
    case Backend::opencl: return opencl::ridge(height, maps, params.sigmas, params.pyramid_levels);
  }
  throw Error(ErrorCode::invalid_argument, "unknown backend");
}

Image<float> filter(ConstImageView<float> height, const Params& params, const ExecutionContext& ctx) {
  require(!height.empty(), ErrorCode::invalid_argument, "ridge filter of an empty " + describe_size(height) + " image");
  Image<float> maps(height.width, height.height, plane_count);
  filter(height, maps.view(), params, ctx);
  return maps;
}

}  // namespace weft::ridge
