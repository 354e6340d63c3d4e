// Seeded inputs for distance-field ICP: procedural target surfaces, known rigid motions, and random
// correspondence cases for the cross-check.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "weft/core/distance_field.hpp"
#include "weft/core/mesh.hpp"
#include "weft/core/rigid_transform.hpp"
#include "weft/harness/check/random_cases.hpp"

namespace weft::harness {

// A closed, garment-sized (about 0.6 × 0.4 × 0.24 m) ellipsoid with seeded Gaussian bumps: smooth and
// without symmetries, so ICP has one right answer. rings × segments vertices plus the two poles,
// 2·rings·segments triangles. The same seed with another tessellation samples the same surface.
TriangleMesh bumpy_blob(int rings, int segments, std::uint64_t seed);

// A rotation of exactly `angle_rad` about a seeded random axis and a translation of exactly `offset_m`
// in a seeded random direction.
RigidTransform random_motion(CaseRandom& random, double angle_rad, double offset_m);

// One cross-check case of the correspondence step: a field (from fast sweeping of a random blob, or
// random closest points on a grid of random shape), source vertices inside and outside it with NaN holes,
// extreme values and exact grid points (ties), and a transform.
struct IcpCase {
  DistanceField field;
  std::vector<Eigen::Vector3f> source;
  RigidTransform transform;
  std::string description;
};
IcpCase random_icp_case(CaseRandom& random, int index);

}  // namespace weft::harness
