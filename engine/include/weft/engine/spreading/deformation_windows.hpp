// Where the laid garment is deformed (seed 002 §V, Algorithm 2): pairs of corresponding points of the garment
// contour C_g and the aligned template C_s farther apart than a threshold, and the sliding window of M_w
// adjacent garment points with the largest total deformation, its centre p_c and mean deformation v_m.
// Only pairs whose template point lies outside the garment count (weft's reading): cloth is missing there, as
// where a part is folded under, and a brush can pull it out; where the garment reaches beyond the template it
// is only shaped otherwise (garments of a type differ in size and proportions), eqs. (8)–(9) give a stroke
// of no length, and no brush mends it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "weft/engine/spreading/table_contour.hpp"

namespace weft::engine {

struct DeformationParams {
  double threshold_m = 0.04;  // d_thresh: the paper gives no value; its spread garments ended 3.7 cm off
  int window = 11;            // M_w (seed 002 §VII-B: 11 points of N_c = 240)
};

struct Deformation {
  bool found = false;                 // max(d_Eucl) > d_thresh
  double max_distance_m = 0;          // max(d_Eucl) over the pairs that count
  int centre = -1;                    // the window's middle garment point
  double window_norm_m = 0;           // ||C_sm − C_gm|| (Frobenius) of the chosen window
  Eigen::Vector2d centroid{0, 0};     // p_c, the centroid of C_gm
  Eigen::Vector2d mean_vector{0, 0};  // v_m, the mean of C_sm − C_gm
};

// `aligned[i]` is the C_s point corresponding to garment point i of the counter-clockwise C_g. The windows wrap around
// the closed contour; the first window of the largest norm wins. Throws weft::Error for contours of different sizes,
// fewer points than the window, an even or non-positive window, or a negative threshold.
Deformation largest_deformation(const Contour2& garment, const Contour2& aligned, const DeformationParams& params = {});

}  // namespace weft::engine
