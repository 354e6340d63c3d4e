// Where ARF's desired grasp point lies in a view (seed 002 §IV): the trees regress its place in the
// garment's box in the image, since their pixel tests see the garment only through that box, and how far
// behind the seen surface there it lies; the surface's depth is then read from the view at inference.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "weft/core/camera.hpp"
#include "weft/kernels/arf.hpp"

namespace weft::engine {

// The camera-frame point as (x, y) fractions of the view's garment box (0 at its left or top edge, 1 at the
// other) and z the metres it lies behind the seen surface there (seen_point_at; 0 where none is). The
// point must lie in front of the camera.
Eigen::Vector3f grasp_in_view(const Eigen::Vector3f& point, const arf::ViewInput& view, const CameraIntrinsics& camera);

// The camera-frame point of grasp_in_view's coordinates: the seen surface point at the box place, pushed
// along its ray by z metres; nothing where seen_point_at finds no surface.
std::optional<Eigen::Vector3f> point_in_view(const Eigen::Vector3f& in_view, const arf::ViewInput& view,
                                             const CameraIntrinsics& camera);

// The seen surface point (camera frame) at the box place or, without a reading there, at the nearest pixel
// with one in the first square ring around it that has any, out to a quarter of the box's larger side;
// nothing when there is none.
std::optional<Eigen::Vector3f> seen_point_at(const Eigen::Vector2f& in_box, const arf::ViewInput& view,
                                             const CameraIntrinsics& camera);

}  // namespace weft::engine
