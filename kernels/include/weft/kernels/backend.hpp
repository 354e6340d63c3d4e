// The three backends every hot path has, the hot paths themselves, and how a caller names them.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace weft {

// reference: scalar and single-threaded, the specification; simd: vectorized with run-time ISA dispatch and
// multi-threaded; opencl: OpenCL C kernels (POCL's CPU device unless WEFT_CL_DEVICE picks another).
enum class Backend { reference, simd, opencl };
inline constexpr std::array<Backend, 3> all_backends{Backend::reference, Backend::simd, Backend::opencl};

// Every hot path weft accelerates, in hot_paths.def's order; adding one is a line there.
enum class HotPath {
#define WEFT_HOT_PATH(name, strict_fp) name,
#include "weft/kernels/hot_paths.def"
#undef WEFT_HOT_PATH
};
inline constexpr std::array all_hot_paths{
#define WEFT_HOT_PATH(name, strict_fp) HotPath::name,
#include "weft/kernels/hot_paths.def"
#undef WEFT_HOT_PATH
};

std::string_view to_string(Backend backend);
std::string_view to_string(HotPath hot_path);

// Parses "reference", "simd" or "opencl"; "best" (and an empty string) give nullopt, meaning "pick the
// best usable one". Anything else throws weft::Error naming the bad value and the accepted ones.
std::optional<Backend> parse_backend(std::string_view name);
HotPath parse_hot_path(std::string_view name);

// How a kernel call is to run. The defaults come from WEFT_BACKEND and WEFT_THREADS (see from_environment).
struct ExecutionContext {
  std::optional<Backend> backend;  // nullopt: the best usable backend for the hot path
  int threads = 0;                 // 0: every core of this machine
  bool allow_fallback = false;     // an unusable requested backend falls back (announced on stderr) instead
                                   // of throwing

  // Reads WEFT_BACKEND (reference|simd|opencl|best) and WEFT_THREADS (a positive count); bad values throw.
  static ExecutionContext from_environment();
};

// The thread count a call will really use: ctx.threads, or the machine's core count when it is 0.
int resolved_threads(const ExecutionContext& ctx);

}  // namespace weft
