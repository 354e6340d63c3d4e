// FINDDD's orientation bins (seed 000 §5.1): bin centres on the half sphere of normals facing the camera,
// their spacing λ, and the soft vote of eq. (12) with the fixed-point quantization every backend shares.
//
// Construction. The half sphere facing the camera (z ≤ 0 in weft's camera frame: x right, y down, z forward)
// is the image of the four lower faces of the octahedron |x| + |y| + |z| = 1. Each face is cut into k² equal
// triangles (frequency k); the lattice points (a, b, c)/k with integer a, b, c, |a| + |b| + |c| = k and c ≤ 0
// are projected onto the unit sphere. Ring j (|a| + |b| = j, j steps from the pole (0, 0, −1)) holds 4j points,
// so o = 1 + 4·(1 + … + k) = 2k(k + 1) + 1: k = 2 gives the paper's 13 bins, k = 4 its 41 (Table 3). The grid is
// quasi-regular (central projection stretches face centres a little), it keeps a bin at the pole, where
// spherical angles (eq. 10) become unstable, and it covers the equator, so every facing normal lies within
// one spacing of some centre.
//
// λ, "the distance between neighbouring centres" (eq. 12), is the mean chord length over the tessellation's
// edges: lattice points one unit step apart (L1 distance 2 in (a, b, c)) on a common face.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace weft::finddd {

// The bin counts the construction gives, k = 1 … 6: 5, 13, 25, 41, 61, 85.
std::vector<int> supported_bin_counts();

struct OrientationBins {
  std::vector<std::array<float, 3>> centres;  // unit vectors, z ≤ 0; the pole first, then ring by ring
  float spacing = 0;                          // λ of eq. (12)

  int count() const { return static_cast<int>(centres.size()); }
};

// The bins for `count` centres; an unsupported count throws weft::Error(invalid_argument) listing the
// supported ones.
OrientationBins orientation_bins(int count);

// Soft vote of normal n for bin b, seed 000 eq. (12): u = max(1 − ‖b − n‖/λ, 0), evaluated in float as
//   d² = (bx − nx)² + (by − ny)² + (bz − nz)²  (added left to right),  u = 1 − √d² / λ,
// and 0 where u is not > 0 — which includes a NaN normal (no vote) and infinite components. Every backend
// performs exactly these IEEE operations, without contraction into fused multiply-adds.
float soft_vote(const std::array<float, 3>& centre, float spacing, float nx, float ny, float nz);

// Votes are summed as integers so every backend's integral images agree bit for bit: a vote u ∈ [0, 1] is
// stored as round(255·u), computed as (int)(u·255 + 0.5) for u > 0 and 0 otherwise. The quantization
// step is 1/255 of a full vote (error ≤ 1/510 per vote).
inline constexpr int vote_scale = 255;
std::uint8_t quantize_vote(float u);

// The o quantized votes of one normal. Soft voting: quantize_vote(soft_vote(…)) for every bin. Hard voting
// (Table 3's sv = F): vote_scale for the bin nearest n (the largest soft vote u, the lowest index on ties)
// when that u is > 0, and 0 for every other bin, so both modes ignore the same normals.
void normal_votes(const OrientationBins& bins, bool soft_voting, float nx, float ny, float nz, std::uint8_t* votes);

}  // namespace weft::finddd
