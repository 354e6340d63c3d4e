// The backend registry: usability of each (hot path, backend) pair and the per-call choice with fallback.
#include "weft/kernels/registry.hpp"

#include <array>
#include <cstdio>
#include <map>
#include <mutex>
#include <set>
#include <utility>

#include "../opencl/opencl_support.hpp"
#include "../simd/simd_target.hpp"
#include "weft/core/error.hpp"

namespace weft {
namespace {

BackendStatus simd_status(HotPath hot_path) {
  simd::SimdTarget target{};
  std::string_view why;
  try {
    if (simd::active_target(target, &why)) return {hot_path, Backend::simd, true, std::string(to_string(target))};
  } catch (const Error& e) {
    return {hot_path, Backend::simd, false, e.what()};
  }
  return {hot_path, Backend::simd, false, std::string(why)};
}

BackendStatus opencl_status(HotPath hot_path) {
  std::string detail;
  bool usable = false;
  switch (hot_path) {
#define WEFT_HOT_PATH(name, strict_fp)         \
  case HotPath::name:                          \
    usable = opencl::name##_supported(detail); \
    break;
#include "weft/kernels/hot_paths.def"
#undef WEFT_HOT_PATH
  }
  return {hot_path, Backend::opencl, usable, detail};
}

// Priority for "best": the fastest backend on a CPU-only machine first (bench_results/ has the figures).
constexpr std::array<Backend, 3> best_first{Backend::simd, Backend::opencl, Backend::reference};

void announce_fallback_once(HotPath hot_path, Backend wanted, Backend used, const std::string& why) {
  static std::mutex mutex;
  static std::set<std::pair<HotPath, Backend>> announced;
  std::lock_guard lock(mutex);
  if (!announced.insert({hot_path, wanted}).second) return;
  std::fprintf(stderr, "weft: %s backend unusable for %s (%s); falling back to %s\n",
               std::string(to_string(wanted)).c_str(), std::string(to_string(hot_path)).c_str(), why.c_str(),
               std::string(to_string(used)).c_str());
}

}  // namespace

BackendStatus backend_status(HotPath hot_path, Backend backend) {
  switch (backend) {
    case Backend::reference: return {hot_path, backend, true, "scalar, single-threaded"};
    case Backend::simd: return simd_status(hot_path);
    case Backend::opencl: return opencl_status(hot_path);
  }
  throw Error(ErrorCode::invalid_argument, "unknown backend");
}

std::vector<BackendStatus> backend_table() {
  std::vector<BackendStatus> table;
  for (HotPath h : all_hot_paths) {
    for (Backend b : all_backends) table.push_back(backend_status(h, b));
  }
  return table;
}

void validate_environment() {
  (void)ExecutionContext::from_environment();
  simd::SimdTarget target{};
  (void)simd::active_target(target);
}

Backend select_backend(HotPath hot_path, const ExecutionContext& ctx) {
  // Usability cannot change during a process (the CPU and the OpenCL device are fixed), so it is cached.
  static std::mutex mutex;
  static std::map<std::pair<HotPath, Backend>, BackendStatus> cache;
  const auto status = [&](Backend b) -> const BackendStatus& {
    std::lock_guard lock(mutex);
    auto it = cache.find({hot_path, b});
    if (it == cache.end()) it = cache.emplace(std::pair{hot_path, b}, backend_status(hot_path, b)).first;
    return it->second;
  };

  if (ctx.backend) {
    const BackendStatus& wanted = status(*ctx.backend);
    if (wanted.usable) return *ctx.backend;
    if (!ctx.allow_fallback) {
      throw Error(ErrorCode::backend_unavailable, std::string(to_string(*ctx.backend)) + " backend for " +
                                                      std::string(to_string(hot_path)) + ": " + wanted.detail);
    }
    for (Backend b : best_first) {
      if (status(b).usable) {
        announce_fallback_once(hot_path, *ctx.backend, b, wanted.detail);
        return b;
      }
    }
  }
  for (Backend b : best_first) {
    if (status(b).usable) return b;
  }
  return Backend::reference;
}

}  // namespace weft
