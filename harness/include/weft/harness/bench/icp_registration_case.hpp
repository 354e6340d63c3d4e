// The registration workload the ICP benchmarks and the PCL peer test share: a 10k-vertex source and a
// 20k-triangle target sampling the same surface, the source moved by a known motion, and PCL's ICP on them.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "weft/core/mesh.hpp"
#include "weft/core/rigid_transform.hpp"

namespace weft::harness {

struct IcpRegistrationCase {
  TriangleMesh target;                  // 20 000 triangles (bumpy_blob 100 × 100)
  std::vector<Eigen::Vector3f> source;  // 10 001 vertices of another tessellation, moved by `motion`
  RigidTransform motion;                // what was applied: ICP should find its inverse
};

// Seeded; `angle_rad` and `offset_m` size the motion.
IcpRegistrationCase icp_registration_case(std::uint64_t seed, double angle_rad, double offset_m);

// PCL 1.13's pcl::IterativeClosestPoint (kd-tree correspondences, SVD motion) from the source vertices to
// the target vertices, exactly `iterations` iterations (its convergence tests disabled), from the identity.
RigidTransform pcl_icp(const std::vector<Eigen::Vector3f>& source, const std::vector<Eigen::Vector3f>& target,
                       int iterations, double max_correspondence_m);

}  // namespace weft::harness
