// FINDDD's compact (uint8) output value, shared by every backend: scale S and rounding, as
// weft/kernels/finddd.hpp's "Compact output" states.
#pragma once

#include <cstdint>

namespace weft::finddd {

// S for g cells per side: 255 · max(1, g²/2), exact in float (a uniform cell holds 1/g² of the descriptor).
inline float compact_scale(int cells_per_side) {
  return cells_per_side <= 1 ? 255.0f : 127.5f * static_cast<float>(cells_per_side * cells_per_side);
}

// u from q = h · (S / T): round half up, saturating at 255, the same IEEE add and compare in every backend.
inline std::uint8_t compact_value(float scaled) {
  const float rounded = scaled + 0.5f;
  return static_cast<std::uint8_t>(static_cast<int>(rounded < 255.0f ? rounded : 255.0f));
}

}  // namespace weft::finddd
