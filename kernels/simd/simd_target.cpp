// CPU feature detection for the simd backend (GCC/Clang's __builtin_cpu_supports, which also checks that
// the OS saves the wide registers): every ISA extension a target's copies are compiled with is checked.
#include "simd_target.hpp"

#include "simd_target_features.hpp"

#include <cstdlib>
#include <string>

#include "weft/core/error.hpp"

namespace weft::simd {

std::string_view to_string(SimdTarget target) {
  switch (target) {
    case SimdTarget::sse4_2: return "sse4.2";
    case SimdTarget::avx2: return "avx2";
    case SimdTarget::avx512: return "avx512";
  }
  return "?";
}

bool cpu_supports(SimdTarget target) {
  __builtin_cpu_init();
  switch (target) {
    case SimdTarget::sse4_2: return WEFT_SIMD_CPU_SUPPORTS_sse4_2;
    case SimdTarget::avx2: return WEFT_SIMD_CPU_SUPPORTS_avx2;
    case SimdTarget::avx512: return WEFT_SIMD_CPU_SUPPORTS_avx512;
  }
  return false;
}

std::string_view required_features(SimdTarget target) {
  switch (target) {
    case SimdTarget::sse4_2: return WEFT_SIMD_FEATURES_sse4_2;
    case SimdTarget::avx2: return WEFT_SIMD_FEATURES_avx2;
    case SimdTarget::avx512: return WEFT_SIMD_FEATURES_avx512;
  }
  return "";
}

namespace {

SimdTarget parse_target(const std::string& name) {
  for (SimdTarget t : {SimdTarget::sse4_2, SimdTarget::avx2, SimdTarget::avx512}) {
    if (name == to_string(t)) return t;
  }
  throw Error(ErrorCode::invalid_argument, "WEFT_SIMD_TARGET=" + name + " is not one of sse4.2, avx2, avx512");
}

}  // namespace

bool active_target(SimdTarget& target, std::string_view* why) {
  if (const char* forced = std::getenv("WEFT_SIMD_TARGET"); forced != nullptr && *forced != '\0') {
    target = parse_target(forced);
    require(cpu_supports(target), ErrorCode::backend_unavailable,
            "WEFT_SIMD_TARGET=" + std::string(forced) + " but this CPU does not support it");
    return true;
  }
  for (SimdTarget t : {SimdTarget::avx512, SimdTarget::avx2, SimdTarget::sse4_2}) {
    if (cpu_supports(t)) {
      target = t;
      return true;
    }
  }
  if (why != nullptr) *why = "this CPU lacks SSE4.2 or POPCNT, the narrowest SIMD target weft is built for";
  return false;
}

SimdTarget required_target() {
  SimdTarget target{};
  std::string_view why;
  require(active_target(target, &why), ErrorCode::backend_unavailable, std::string(why));
  return target;
}

}  // namespace weft::simd
