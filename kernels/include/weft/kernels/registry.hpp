// Which backend of which hot path is usable here, and the choice of backend for one call.
//
// Modelled on simdjson's implementation list: each backend reports whether it can run on this machine and
// why not; "best" is the first usable one in priority order (simd, opencl, reference); a forced backend that
// cannot run is an error unless the caller allows a fallback, which is announced once per hot path.
#pragma once

#include <string>
#include <vector>

#include "weft/kernels/backend.hpp"

namespace weft {

struct BackendStatus {
  HotPath hot_path;
  Backend backend;
  bool usable = false;
  std::string detail;  // the SIMD target, the OpenCL device, or why the backend cannot run
};

BackendStatus backend_status(HotPath hot_path, Backend backend);
std::vector<BackendStatus> backend_table();  // every hot path × every backend

// Throws weft::Error naming the variable when WEFT_BACKEND, WEFT_THREADS or WEFT_SIMD_TARGET holds a value
// weft cannot honour, so a command fails up front instead of quietly skipping a backend.
void validate_environment();

// The backend a call with this context runs on. Throws weft::Error(backend_unavailable) when the requested
// backend cannot run and ctx.allow_fallback is false.
Backend select_backend(HotPath hot_path, const ExecutionContext& ctx);

}  // namespace weft
