// A held garment's ARF view (seed 002 §IV): from one depth frame, the pixels of the garment hanging from
// the gripper, and the two-plane view the forest reads. The robot loop and the forest's training data cut
// the garment out the same way, so the forest learns from views like the ones it is shown.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "weft/core/image.hpp"
#include "weft/engine/perception/depth_frame.hpp"
#include "weft/engine/perception/table_plane.hpp"
#include "weft/kernels/arf.hpp"

namespace weft::engine {

struct HangingViewParams {
  float min_height_m = 0.12f;  // above the table: what lies on it (the pile, the garment's slack) is not held
  float max_radius_m = 0.6f;   // across from the gripper's vertical: the garment's half width at most
};

struct HangingView {
  Image<float> channels;               // arf_view_channels of the garment's depth, NaN elsewhere
  arf::GarmentBox box;                 // the garment's pixels; width 0 when none were seen
  std::vector<Eigen::Vector3f> cloth;  // the garment's points, camera frame
};

// `table` and `gripper` are in the frame's camera frame: the table's plane and the holding gripper's
// fingertips. A pixel is the garment's when it stands more than min_height_m above the table and at most
// max_radius_m from the vertical (the table's normal) through the gripper.
HangingView hanging_view(const DepthFrame& frame, const TablePlane& table, const Eigen::Vector3f& gripper,
                         const HangingViewParams& params = {});

}  // namespace weft::engine
