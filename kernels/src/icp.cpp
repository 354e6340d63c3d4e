// ICP correspondences, dispatched: validate once, size the outputs, then run the chosen backend.
#include "weft/kernels/icp.hpp"

#include <limits>
#include <string>

#include "../opencl/icp_opencl.hpp"
#include "../simd/icp_simd.hpp"
#include "weft/core/error.hpp"
#include "weft/core/trace.hpp"
#include "weft/kernels/registry.hpp"
#include "weft/reference/icp.hpp"

namespace weft::icp {
namespace {

void validate_call(const DistanceField& field, const std::vector<Eigen::Vector3f>& source,
                   const RigidTransform& transform) {
  validate(field, "ICP distance field");
  // Linear grid indices and interleaved source offsets (3j) are 32-bit in every backend.
  constexpr auto int_max = static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  require(field.grid.point_count() <= int_max, ErrorCode::invalid_argument,
          "ICP distance field of " + std::to_string(field.grid.point_count()) + " grid points (at most 2^31 - 1)");
  require(source.size() <= int_max / 3, ErrorCode::invalid_argument,
          "ICP source of " + std::to_string(source.size()) + " vertices (at most 715827882)");
  require(transform.rotation.allFinite() && transform.translation.allFinite(), ErrorCode::invalid_argument,
          "ICP transform is not finite");
}

}  // namespace

void correspond(const DistanceField& field, const std::vector<Eigen::Vector3f>& source, const RigidTransform& transform,
                Correspondences& out, const ExecutionContext& ctx) {
  validate_call(field, source, transform);
  out.grid_point.resize(source.size());
  out.closest.resize(source.size());
  out.distance_m.resize(source.size());
  if (source.empty()) return;
  const Backend backend = select_backend(HotPath::icp, ctx);
  const trace::Scope scope("icp", "kernel", to_string(backend));
  switch (backend) {
    case Backend::reference:
      return reference::icp_correspond(field, source, transform, out.grid_point.data(), out.closest.data(),
                                       out.distance_m.data());
    case Backend::simd:
      return simd::icp_correspond(field, source, transform, out.grid_point.data(), out.closest.data(),
                                  out.distance_m.data(), resolved_threads(ctx));
    case Backend::opencl:
      return opencl::icp_correspond(field, source, transform, out.grid_point.data(), out.closest.data(),
                                    out.distance_m.data());
  }
  throw Error(ErrorCode::invalid_argument, "unknown backend");
}

}  // namespace weft::icp
