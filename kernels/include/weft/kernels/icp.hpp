// ICP's correspondence step on a distance field (seed 003 §IV-A): for each source vertex under the current
// rigid transform, the approximate closest point on the target mesh, chosen among the closest points stored
// at the eight grid points that surround it. O(1) per vertex; the rigid loop around it is engine/rigid_icp.
//
// The function, exactly (every backend computes these float operations in this order, FMA contraction off):
//   p      = R·v + t, each coordinate ((r0·vx + r1·vy) + r2·vz) + t;
//   p is invalid when a coordinate is NaN: grid_point = −1, closest and distance NaN;
//   u      = (p − origin) · inverse_spacing per axis, clamped to [0, n − 2] (points outside the grid use
//            the nearest boundary cell), the cell's lower corner c = (int)u (truncation of a value ≥ 0);
//   for the eight corners c + (dx, dy, dz), visited with dz outermost and dx innermost (0 before 1),
//            d² = ((p − q)ₓ² + (p − q)ᵧ²) + (p − q)_z² with q that corner's stored closest point;
//   the chosen corner is the first with the smallest d² (a strict < keeps earlier ones on ties);
//   grid_point = its linear index;
//   the tangent plane at q: g = origin + spacing·(float)index per axis is the chosen grid point, e = g − q,
//            l² = (eₓ² + eᵧ²) + e_z²; when l² > grid.min_normal_squared() = (spacing/1024)², n = e / sqrt(l²)
//            (three divisions), s = ((p − q)ₓnₓ + (p − q)ᵧnᵧ) + (p − q)_z n_z, closest = p − s·n and
//            distance = |s|; otherwise (g on the surface: no normal) closest = q and distance = sqrt(d²).
// Why the plane: q is the closest point of a grid point up to half a cell away, not of p, and its
// tangential offset from p's true closest point is biased where closest points crowd (convex parts);
// that bias turned the rotation ICP converges to by 0.6° on a 96³ grid. The surface normal at q is e's
// direction, so projecting p on q's tangent plane removes the tangential offset to first order, using only
// what the grid stores.
// Tolerance: grid_point is bit-exact in every backend and at every thread count, and so are closest and
// distance where the device rounds ÷ and sqrt correctly (OpenCL is built with
// -cl-fp32-correctly-rounded-divide-sqrt); the cross-check allows 2 ulp of each coordinate and distance.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "weft/core/distance_field.hpp"
#include "weft/core/rigid_transform.hpp"
#include "weft/kernels/backend.hpp"

namespace weft::icp {

struct Correspondences {
  std::vector<std::int32_t> grid_point;  // linear grid index of the chosen corner, −1 for an invalid vertex
  std::vector<Eigen::Vector3f> closest;  // the approximate closest point on the target, metres
  std::vector<float> distance_m;         // |R·v + t − closest|
};

// Fills `out` (resized to source.size()) with the correspondences of every source vertex. Throws
// weft::Error(invalid_argument) for a malformed field (weft::validate), a non-finite transform or a field
// with more than 2³¹ − 1 grid points.
void correspond(const DistanceField& field, const std::vector<Eigen::Vector3f>& source, const RigidTransform& transform,
                Correspondences& out, const ExecutionContext& ctx = {});

}  // namespace weft::icp
