// Active Random Forest inference (seed 002 Algorithm 1) and the baselines of its Table I: a plain Random
// Forest on the single first view, and the same forest on views visited in random order.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "weft/core/camera.hpp"
#include "weft/engine/recognition/arf_model.hpp"
#include "weft/kernels/arf.hpp"

namespace weft::engine {

struct ArfEstimate {
  int garment_class = -1;
  std::vector<float> class_probability;             // the average of the reached leaves' P(c)
  Eigen::Vector3f grasp = Eigen::Vector3f::Zero();  // start view's camera frame
  Eigen::Vector3f pose = Eigen::Vector3f::Zero();   // unit vector, start view's camera frame
  int views = 0;                                    // images analysed
  int leaves = 0;                                   // leaves reached
};

// The image of relative viewpoint k (0: where inference starts), captured when first asked for; the
// returned view must stay valid until inference returns.
using ArfViewSource = std::function<arf::ViewInput(int relative_viewpoint)>;

// Maps a point or direction from relative viewpoint k's camera frame into the start view's: the robot
// knows how it rotated the garment.
using ArfFrameChange =
    std::function<Eigen::Vector3f(const Eigen::Vector3f& value, int relative_viewpoint, bool direction)>;

// Algorithm 1: trees are traversed with the seen views; trees that stop at an action-selection node vote
// for its viewpoint, the most voted one (lowest on ties) is visited next, until more than N_leaf =
// trees / 2 leaves are reached or no tree asks for a view. Class by averaging P(c), g and p by Hough
// voting of the leaves' modes for that class; each grasp mode (a place in the garment's box) is read as the
// surface point there in the view's depth, `camera` being the views' camera.
ArfEstimate infer_active(const ArfModel& model, const arf::ValidForest& forest, const ArfViewSource& source,
                         const CameraIntrinsics& camera, const ExecutionContext& ctx = {});

// Plain Random Forest on the first view only (a forest trained without action-selection nodes).
ArfEstimate infer_single_view(const ArfModel& model, const arf::ValidForest& forest, const ArfViewSource& source,
                              const CameraIntrinsics& camera, const ExecutionContext& ctx = {});

// Table I's random strategy: the single-view forest on the first view and `extra_views` further viewpoints
// drawn at random (seeded), each view's leaves mapped into the start frame and voted together.
ArfEstimate infer_random_views(const ArfModel& model, const arf::ValidForest& forest, const ArfViewSource& source,
                               const CameraIntrinsics& camera, const ArfFrameChange& to_start, int extra_views,
                               std::uint64_t seed, const ExecutionContext& ctx = {});

}  // namespace weft::engine
