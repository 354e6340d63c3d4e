// Rigid ICP (Besl & McKay 1992; seed 003 §IV-A): correspondences, the optimal rigid motion between the
// source vertices and their correspondences (Umeyama 1991 / Kabsch, with Eigen), repeated until the motion
// stops changing or a maximum count is reached.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <vector>

#include "weft/core/distance_field.hpp"
#include "weft/core/rigid_transform.hpp"
#include "weft/engine/registration/exact_closest_points.hpp"
#include "weft/kernels/backend.hpp"

namespace weft::engine {

struct IcpOptions {
  int max_iterations = 50;
  // Converged when an iteration changes the rotation by less than this angle and the translation by less
  // than this distance; 0 for both runs exactly max_iterations.
  double min_rotation_change_rad = 1e-6;
  double min_translation_change_m = 1e-7;
  // Correspondences farther than this are left out of the motion (∞: none are).
  double max_correspondence_m = std::numeric_limits<double>::infinity();
};

struct IcpResult {
  RigidTransform transform;  // maps the source onto the target
  int iterations = 0;        // motions computed
  bool converged = false;    // stopped by the change thresholds rather than the maximum count
  double rms_m = 0;          // RMS distance of the transformed source to its correspondences at the end
  int correspondences = 0;   // used in the last motion
};

// A correspondence step: the closest target point of every source vertex under `transform` (NaN: none).
using ClosestPointsFn = std::function<void(const RigidTransform& transform, std::vector<Eigen::Vector3f>& closest)>;

// The loop around any correspondence step. Throws weft::Error when fewer than 3 correspondences remain.
IcpResult rigid_icp(const std::vector<Eigen::Vector3f>& source, const RigidTransform& initial,
                    const IcpOptions& options, const ClosestPointsFn& correspondences);

// With the distance field's eight-corner correspondences (the `icp` hot path, backend from ctx).
IcpResult rigid_icp(const DistanceField& field, const std::vector<Eigen::Vector3f>& source,
                    const RigidTransform& initial, const IcpOptions& options, const ExecutionContext& ctx = {});

// With exact closest points (Embree), for reference.
IcpResult rigid_icp(const ExactClosestPoints& target, const std::vector<Eigen::Vector3f>& source,
                    const RigidTransform& initial, const IcpOptions& options, int threads = 0);

// The angle of R_a·R_bᵀ, radians: how far apart two rotations are.
double rotation_angle_between(const Eigen::Matrix3f& a, const Eigen::Matrix3f& b);

}  // namespace weft::engine
