// Routes `weft check HOTPATH` to the hot path's own checker; an unusable backend is reported as skipped.
#include "weft/harness/check/check.hpp"

#include "weft/core/error.hpp"
#include "weft/kernels/registry.hpp"

namespace weft::harness {

CheckResult check(HotPath hot_path, Backend backend, const CheckOptions& options) {
  const BackendStatus status = backend_status(hot_path, backend);
  if (!status.usable) {
    CheckResult skipped;
    skipped.hot_path = hot_path;
    skipped.backend = backend;
    skipped.usable = false;
    skipped.failure = status.detail;
    return skipped;
  }
  switch (hot_path) {
    case HotPath::integral: return check_integral(backend, options);
    case HotPath::finddd: return check_finddd(backend, options);
    case HotPath::normals: return check_normals(backend, options);
    case HotPath::zhang_suen: return check_zhang_suen(backend, options);
    case HotPath::ridge: return check_ridge(backend, options);
    case HotPath::normal_edges: return check_normal_edges(backend, options);
    case HotPath::icp: return check_icp(backend, options);
    case HotPath::arf: return check_arf(backend, options);
  }
  throw Error(ErrorCode::invalid_argument, "no checker for hot path " + std::string(to_string(hot_path)));
}

}  // namespace weft::harness
