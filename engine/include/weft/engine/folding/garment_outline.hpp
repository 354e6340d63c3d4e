// The garment contour on the table as folding pose estimation reads it (seed 002 §VI-A): the colour
// segmentation of an RGB-D frame, the Moore contour of its largest region, each contour pixel's view ray
// met with the table plane, and the polygon of N points approximating it, in table coordinates.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "weft/engine/folding/garment_segmentation.hpp"
#include "weft/engine/folding/polyline_approximation.hpp"
#include "weft/engine/perception/contour_types.hpp"
#include "weft/engine/perception/table_plane.hpp"
#include "weft/engine/robot/rgbd_camera.hpp"

namespace weft::folding {

// Where the table camera is: its intrinsics, its pose (camera frame → world: x, y on the table, z up) and
// the table plane in the camera frame.
struct TableCamera {
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  engine::TablePlane plane;
};

struct OutlineParams {
  SegmentationParams segmentation;
  PolylineParams polyline;
  float min_height_m = -0.02f;  // pixels outside [min, max] height over the table are not on it
  float max_height_m = 0.12f;
  // Where the garment may lie (world x, y), e.g. the robot's folding area: pixels seen outside it are not on
  // the table as far as segmentation goes (the rest of the pile). None: the whole view.
  std::optional<Eigen::AlignedBox2d> area;
};

struct GarmentOutline {
  Image<std::uint8_t> mask;              // the garment's region (largest of the segmentation), 0/255
  std::vector<contour::Pixel> contour;   // its Moore contour
  std::vector<Eigen::Vector2d> polygon;  // p_1 … p_N on the table (world x, y), counter-clockwise
};

// The point of the table plane seen at pixel (u, v), in world x, y; NaN when the ray misses the plane.
Eigen::Vector2d table_point(const TableCamera& camera, double u, double v);
// The image pixel where the table point (x, y) is seen.
Eigen::Vector2d table_pixel(const TableCamera& camera, const Eigen::Vector2d& point);

// The pixels of `frame` on the table (a finite height within the params' range, inside their area if any), 0/255.
Image<std::uint8_t> on_table(const engine::RgbdFrame& frame, const TableCamera& camera,
                             const OutlineParams& params = {});

// What the table camera knows of the table without the garment: where it is and its colours (§VI-A's
// mixture, over the pixels on the table within the params' area).
struct TableBackground {
  TableCamera camera;
  ColourMixture colours;
};

// Learns the table from `empty`, a frame of the camera at `camera_pose` (camera → world) without the
// garment. Throws weft::Error as train_colour_mixture does.
TableBackground learn_table_background(const engine::RgbdFrame& empty, const Eigen::Isometry3d& camera_pose,
                                       const OutlineParams& params, int components);

// The garment's region in `frame` (0/255): the largest region of its segmentation against the background's
// colours, among the pixels on the table. All 0 when none is garment. Throws weft::Error for mismatched sizes.
Image<std::uint8_t> garment_mask(const engine::RgbdFrame& frame, const ColourMixture& background,
                                 const TableCamera& camera, const OutlineParams& params = {});

// Segments `frame` against the `background` colours and traces and simplifies the garment contour. The
// polygon is empty when fewer than max(N, max_samples / 4) contour pixels meet the table (no garment, or a
// speck). Throws weft::Error for mismatched frame sizes.
GarmentOutline garment_outline(const engine::RgbdFrame& frame, const ColourMixture& background,
                               const TableCamera& camera, const OutlineParams& params = {});

// Intersection over union of `mask` (0/255) and the table polygon drawn into the image.
double overlap(ConstImageView<std::uint8_t> mask, const std::vector<Eigen::Vector2d>& polygon,
               const TableCamera& camera);

}  // namespace weft::folding
