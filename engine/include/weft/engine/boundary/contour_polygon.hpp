// From a closed pixel contour to a 3D polygon (seed 004, §IV-C, last paragraph): corners by a curvature-based
// detector, then each corner lifted onto the nearest surface around it along its own view ray.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "weft/core/camera.hpp"
#include "weft/core/image.hpp"
#include "weft/engine/boundary/contour_graph.hpp"

namespace weft::contour {

struct CornerParams {
  int k = 5;                      // the turning angle at p_i is between p_{i−k}→p_i and p_i→p_{i+k}
  double min_turn_deg = 30;       // a corner turns at least this much and more than its k neighbours each side
  double max_deviation_px = 2.0;  // a polygon side lies within this of the contour it replaces
};

// Indices into the closed `contour` of its polygon's corners, in contour order: the local maxima of the
// k-cosine turning angle (Rosenfeld–Johnston), then, between consecutive corners, the contour point farthest
// from their chord wherever it lies more than max_deviation_px away (repeated until none does). At least
// three corners for a contour of three or more pixels.
std::vector<int> polygon_corners(const std::vector<Pixel>& contour, const CornerParams& params);

// §IV-C: for each pixel p, the nearest valid reading z* within `search_radius_px` (metres; NaN/≤0 = none);
// the intersection of p's view ray with the plane z = z*, in the camera frame. A pixel with no reading near
// it is dropped.
std::vector<Eigen::Vector3d> lift_to_3d(ConstImageView<float> depth, const CameraIntrinsics& camera,
                                        const std::vector<Pixel>& pixels, int search_radius_px);

}  // namespace weft::contour
