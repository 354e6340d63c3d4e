// The SIMD instruction sets weft compiles its simd kernels for, and the one chosen on this machine.
//
// Each simd kernel body is compiled once per target into its own translation unit (cmake/WeftSimd.cmake);
// only this file's detection, which runs in baseline code, decides which one executes, so an AVX-512
// instruction never runs on a CPU without it.
#pragma once

#include <string_view>

#include "weft/core/error.hpp"

namespace weft::simd {

enum class SimdTarget { sse4_2, avx2, avx512 };  // in increasing order of width

std::string_view to_string(SimdTarget target);

// True when this CPU (and its OS) has every ISA extension the target's copies are compiled with.
bool cpu_supports(SimdTarget target);

// Those extensions, in GCC's names ("avx2 fma bmi2 popcnt"): cmake/WeftSimd.cmake's one list.
std::string_view required_features(SimdTarget target);

// The widest target this CPU supports, unless WEFT_SIMD_TARGET names a narrower one (for testing every
// target on one machine). Returns false when the CPU lacks even SSE4.2; `why` then says so. An unknown or
// unsupported WEFT_SIMD_TARGET throws weft::Error.
bool active_target(SimdTarget& target, std::string_view* why = nullptr);

// The target whose kernels run here (active_target's); throws weft::Error(backend_unavailable), saying why,
// where there is none.
SimdTarget required_target();

// A hot path's kernel table for required_target(), chosen among its per-target copies: every
// <hot_path>_simd.cpp passes its sse4_2::, avx2:: and avx512:: table functions.
template <class Kernels>
Kernels kernels_for_target(Kernels (*sse4_2_kernels)(), Kernels (*avx2_kernels)(), Kernels (*avx512_kernels)()) {
  switch (required_target()) {
    case SimdTarget::sse4_2: return sse4_2_kernels();
    case SimdTarget::avx2: return avx2_kernels();
    case SimdTarget::avx512: return avx512_kernels();
  }
  throw Error(ErrorCode::backend_unavailable, "unknown SIMD target");
}

}  // namespace weft::simd
