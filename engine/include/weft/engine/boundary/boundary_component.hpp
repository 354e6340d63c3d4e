// The boundary component of a garment's opening in depth frames (seed 004, §IV): normal-based edges,
// Zhang-Suen thinning, the contour graph inside a region of interest, the edges that pass the criteria, all
// simple cycles, and the one cycle of the expected length whose points stick out best; then its corner
// polygon lifted to 3D.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "weft/core/camera.hpp"
#include "weft/core/image.hpp"
#include "weft/engine/boundary/boundary_criteria.hpp"
#include "weft/engine/boundary/contour_graph.hpp"
#include "weft/engine/boundary/contour_polygon.hpp"
#include "weft/engine/boundary/simple_cycles.hpp"
#include "weft/kernels/backend.hpp"
#include "weft/kernels/normal_edges.hpp"

namespace weft::boundary {

// A pixel rectangle [x0, x1) × [y0, y1).
struct Roi {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// §IV-C: the region of interest around the estimated garment position (here the gripper's, in the camera
// frame): the image box of a sphere of radius_m around it, clipped to the image.
Roi roi_around(const Eigen::Vector3d& centre_camera_m, double radius_m, const CameraIntrinsics& camera);

struct Params {
  normal_edges::Params edges{2, 0.95f};
  // Missing readings become this depth before edge detection: beyond the sensor's range is background, so
  // the boundary of a garment seen against nothing is a depth jump like any other.
  float background_depth_m = 6.0f;
  int max_hole_px = 40;  // pinholes in the edge bands up to this area are filled before thinning
  contour::EdgeCriteria criteria;
  double min_length_px = 60;  // the expected contour length range of the opening, in pixels
  double max_length_px = 2000;
  double min_convex_ratio = 0.6;  // of a chosen cycle's points, at least this share fulfil the convexity criterion
  contour::CornerParams corners;
  int lift_search_px = 3;
};

struct Detection {
  Image<std::uint8_t> edges;               // normal-based edges
  Image<std::uint8_t> skeleton;            // thinned, masked to the region of interest
  contour::ContourGraph graph;             // of the skeleton
  std::vector<contour::EdgeScore> scores;  // per graph edge
  std::vector<int> kept_edges;             // graph edges that passed a criterion, the graph the cycles are found in
  contour::CycleSearch search;             // cycles of the kept edges, junction clusters merged (nodes are cluster
                                           // representatives); steps index graph.edges
  std::optional<std::size_t> chosen;       // index into search.cycles
  double chosen_convex_ratio = 0;
  std::vector<contour::Pixel> contour;      // the chosen cycle's pixels, in order
  std::vector<int> corners;                 // polygon corners, indices into `contour`
  std::vector<Eigen::Vector3d> polygon_3d;  // camera frame, metres
  std::string failure;                      // why nothing was chosen
};

// The pixels of cycle `index` of d.search, in walking order (junction clusters may leave a step of a pixel
// or two between consecutive edges).
std::vector<contour::Pixel> cycle_contour(const Detection& d, std::size_t index);

// `frames`: the last k depth frames in metres (one plane each, NaN/0 = no reading); the convexity criterion
// and the lifting read their per-pixel mean. Throws weft::Error as
// normal_edges::detect does for bad input, and for an empty region of interest.
Detection detect(ConstImageView<float> frames, const CameraIntrinsics& camera, const Roi& roi, const Params& params,
                 const ExecutionContext& ctx = {});

}  // namespace weft::boundary
