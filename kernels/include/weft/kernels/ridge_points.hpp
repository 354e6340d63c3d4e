// From ridge maps to ridge points (seed 002 §III-A): non-maxima suppression of the response across the
// line direction, giving thin skeletal lines, then pruning to a sparse set of candidate grasp points.
//
// Both steps read only the maps of weft::ridge::filter, which every backend computes to the bit, and make
// only comparisons, so their output is the same whatever backend produced the maps.
#pragma once

#include <cstdint>
#include <vector>

#include "weft/core/image.hpp"

namespace weft::ridge {

// A candidate ridge point: its pixel, response (a height, the input's unit), the scale σ (px) that gave it,
// the unit normal n across the fold (the fold runs along (−ny, nx)) and its sub-pixel offset from the
// pixel (0 after pruning; crest_refinement.hpp's refine_to_crest sets it, within ±0.5 px).
struct RidgePoint {
  int x = 0;
  int y = 0;
  float response = 0;
  float sigma = 0;
  float normal_x = 0;
  float normal_y = 0;
  float offset_x = 0;
  float offset_y = 0;
};

// Value of a ridge pixel in suppress_non_maxima's output (0 elsewhere).
inline constexpr std::uint8_t ridge_value = 255;

// Non-maxima suppression across the line: pixel u survives when response(u) > min_response,
// response(u) > response(u − s) and response(u) ≥ response(u + s) (the asymmetric tie keeps one pixel of a
// two-pixel plateau), s the 8-neighbour step nearest to n (n's angle quantized to 0°, 45°, 90° or 135°,
// sectors split at 22.5° by |ny| ≤ tan 22.5°·|nx| comparisons); outside the image the response is 0.
// Throws weft::Error(size_mismatch) unless `maps` has ridge::plane_count planes, (invalid_argument) for
// a negative or NaN min_response.
Image<std::uint8_t> suppress_non_maxima(ConstImageView<float> maps, float min_response = 0.0f);

struct PruneParams {
  float radius_sigmas = 3.0f;    // a kept point deletes similar points within radius_sigmas·σ of it (px)
  float max_scale_ratio = 1.6f;  // "similar scale": max(σa, σb) / min(σa, σb) ≤ this
  float max_angle_deg = 30.0f;   // "similar orientation": the normals differ by at most this
};

// The paper's pruning: starting from the strongest ridge pixel (ties: lower y, then lower x), keep it and
// delete the ridge pixels in its vicinity with a similar scale and orientation; repeat with the strongest
// one left. Returns the kept points, strongest first. Throws weft::Error for maps and a skeleton of other
// sizes, or parameters out of range (radius < 0, ratio < 1, angle outside [0, 90]).
std::vector<RidgePoint> prune(ConstImageView<float> maps, ConstImageView<std::uint8_t> ridges,
                              const PruneParams& params = {});

}  // namespace weft::ridge
