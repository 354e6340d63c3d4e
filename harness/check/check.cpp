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
#define WEFT_HOT_PATH(name, strict_fp) \
  case HotPath::name:                  \
    return check_##name(backend, options);
#include "weft/kernels/hot_paths.def"
#undef WEFT_HOT_PATH
  }
  throw Error(ErrorCode::invalid_argument, "no checker for hot path " + std::string(to_string(hot_path)));
}

}  // namespace weft::harness
