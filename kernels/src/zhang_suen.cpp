// Zhang-Suen thinning, dispatched: validate once, then run the chosen backend.
#include "weft/kernels/zhang_suen.hpp"

#include "../opencl/zhang_suen_opencl.hpp"
#include "../simd/zhang_suen_simd.hpp"
#include "weft/core/error.hpp"
#include "weft/core/trace.hpp"
#include "weft/kernels/registry.hpp"
#include "weft/reference/zhang_suen.hpp"

namespace weft::zhang_suen {
namespace {

static_assert(reference::zhang_suen_skeleton_value == skeleton_value, "every backend writes the same value");

void validate(ConstImageView<std::uint8_t> binary, ImageView<std::uint8_t> skeleton) {
  require(!binary.empty(), ErrorCode::invalid_argument,
          "Zhang-Suen thinning of an empty " + describe_size(binary) + " image");
  require(binary.planes == 1, ErrorCode::invalid_argument,
          "Zhang-Suen thinning takes one binary plane, not " + std::to_string(binary.planes));
  require(binary.row_stride >= binary.width, ErrorCode::invalid_argument, "input view rows overlap");
  require(
      !skeleton.empty() && skeleton.width == binary.width && skeleton.height == binary.height && skeleton.planes == 1,
      ErrorCode::size_mismatch,
      "skeleton is " + describe_size(skeleton) + " but the " + describe_size(binary) + " input needs " +
          std::to_string(binary.width) + "x" + std::to_string(binary.height) + "x1");
  require(skeleton.row_stride >= skeleton.width, ErrorCode::invalid_argument, "skeleton view rows overlap");
}

}  // namespace

int thin(ConstImageView<std::uint8_t> binary, ImageView<std::uint8_t> skeleton, const ExecutionContext& ctx) {
  validate(binary, skeleton);
  const Backend backend = select_backend(HotPath::zhang_suen, ctx);
  const trace::Scope scope("zhang_suen", "kernel", to_string(backend));
  switch (backend) {
    case Backend::reference: return reference::zhang_suen(binary, skeleton);
    case Backend::simd: return simd::zhang_suen(binary, skeleton, resolved_threads(ctx));
    case Backend::opencl: return opencl::zhang_suen(binary, skeleton);
  }
  throw Error(ErrorCode::invalid_argument, "unknown backend");
}

Image<std::uint8_t> thin(ConstImageView<std::uint8_t> binary, const ExecutionContext& ctx) {
  require(!binary.empty(), ErrorCode::invalid_argument,
          "Zhang-Suen thinning of an empty " + describe_size(binary) + " image");
  Image<std::uint8_t> skeleton(binary.width, binary.height);
  thin(binary, skeleton.view(), ctx);
  return skeleton;
}

}  // namespace weft::zhang_suen
