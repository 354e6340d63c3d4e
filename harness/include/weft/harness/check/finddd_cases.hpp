// Synthetic normal images for FINDDD's cross-check, unit tests and benchmarks: analytic normal fields
// (planes, spheres, sinusoidal wrinkles, random orientations) with NaN holes, in weft's camera frame
// (x right, y down, z forward; normals facing the camera have nz < 0). Seeded.
#pragma once

#include <cstdint>
#include <string>

#include "weft/core/image.hpp"
#include "weft/harness/check/random_cases.hpp"
#include "weft/kernels/finddd.hpp"

namespace weft::harness {

// Every pixel holds the unit normal (nx, ny, nz) normalized.
Image<float> constant_normals(int width, int height, float nx, float ny, float nz);

// The normals of the height field z = amplitude·sin(2π(x·cos θ + y·sin θ)/period_px) (pixel units):
// n ∝ (∂z/∂x, ∂z/∂y, −1), so the stripes sweep the normal across the half sphere.
Image<float> wrinkled_normals(int width, int height, double amplitude_px, double period_px, double angle_rad);

// A sphere of radius_px centred at (cx, cy) in front of a fronto-parallel background: n = (x − cx, y − cy,
// −√(r² − ρ²))/r inside the disc, (0, 0, −1) outside.
Image<float> sphere_normals(int width, int height, double cx, double cy, double radius_px);

// Sets `count` random discs of radius ≤ max_radius_px (all three planes) to NaN.
void punch_nan_holes(Image<float>& normals, CaseRandom& random, int count, int max_radius_px);

// One random cross-check case: a normal field, its holes and the FINDDD parameters.
struct FindddCase {
  Image<float> normals;
  finddd::Params params;
  std::string description;
};
FindddCase random_finddd_case(CaseRandom& random, int index);

}  // namespace weft::harness
