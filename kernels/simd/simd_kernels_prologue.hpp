// The opening every <hot_path>_simd_kernels.hpp shares: such a file is compiled only inside a per-target
// translation unit of cmake/WeftSimd.cmake, which defines WEFT_SIMD_ARCH (the xsimd architecture) and
// WEFT_SIMD_NAMESPACE (sse4_2, avx2, avx512) before including it; and it sees xsimd through the pragma below.
#pragma once

#if !defined(WEFT_SIMD_ARCH) || !defined(WEFT_SIMD_NAMESPACE)
#error "a *_simd_kernels.hpp is included only by the per-target translation units (cmake/WeftSimd.cmake)"
#endif

// GCC 12 reports -Wmaybe-uninitialized (and, for some gathers and shifts, -Wuninitialized) inside
// avx512fintrin.h wherever an intrinsic's pass-through operand is _mm512_undefined_*(), the deliberate
// self-initialisation `__m512i __Y = __Y`, which is never read. The warnings point at the intrinsics'
// headers, so the pragmas must precede them; each translation unit is one kernels file, so they cover that
// file and nothing else.
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <xsimd/xsimd.hpp>
