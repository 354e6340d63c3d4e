// The normal of a seen surface around a point: the least principal axis of the points near it.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace weft::engine {

// The unit normal (sign arbitrary) of the points within `radius_m` of `at`, or nothing when fewer than
// `min_points` lie there or they do not span a plane (collinear).
std::optional<Eigen::Vector3f> surface_normal_near(const std::vector<Eigen::Vector3f>& points,
                                                   const Eigen::Vector3f& at, float radius_m, int min_points = 6);

}  // namespace weft::engine
