// The SIMD instruction sets weft compiles its simd kernels for, and the one chosen on this machine.
//
// Each simd kernel body is compiled once per target into its own translation unit (cmake/WeftSimd.cmake);
// only this file's detection, which runs in baseline code, decides which one executes, so an AVX-512
// instruction never runs on a CPU without it.
#pragma once

#include <string_view>

namespace weft::simd {

enum class SimdTarget { sse4_2, avx2, avx512 };  // in increasing order of width

std::string_view to_string(SimdTarget target);

// True when this CPU (and its OS) can execute the target's instructions.
bool cpu_supports(SimdTarget target);

// The widest target this CPU supports, unless WEFT_SIMD_TARGET names a narrower one (for testing every
// target on one machine). Returns false when the CPU lacks even SSE4.2; `why` then says so. An unknown or
// unsupported WEFT_SIMD_TARGET throws weft::Error.
bool active_target(SimdTarget& target, std::string_view* why = nullptr);

}  // namespace weft::simd
