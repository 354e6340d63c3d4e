// Local refinement of a regrasp point (seed 003 §IV-B): a horizontal sweep of the gripper's IR range sensor
// across the garment, convolved with a Laplacian of Gaussian (eq. 14) whose support is the gripper's opening;
// the response's lowest point is where the gripper should close, and the zero crossing beside it is the
// garment's edge.
#pragma once

#include <vector>

namespace weft::engine {

struct IrScan {
  std::vector<float> range_m;  // one reading per sample along the sweep; NaN or ±∞: no return
  double spacing_m = 0.001;    // sweep distance between samples
};

struct IrRefinementOptions {
  double sigma_samples = 10;        // σ of eq. (14), in samples (the paper's value)
  double gripper_opening_m = 0.08;  // the kernel spans this width, centred on each sample
};

struct IrRefinement {
  int grasp_sample = 0;          // the response's lowest sample (the first, on a tie)
  double grasp_m = 0;            // its position along the sweep (sample 0 at 0), refined by a parabola
  double edge_m = 0;             // the response's zero crossing nearest the grasp; NaN when there is none
  std::vector<double> response;  // the convolution, one value per sample
};

// g''(x) of eq. (14) at x samples from the centre.
double laplacian_of_gaussian(double x, double sigma);

// Eq. (14) on the integers −half_width..half_width, minus its mean: a truncated kernel must still give no
// response to a flat or tilted (linear) scan.
std::vector<double> laplacian_of_gaussian_kernel(double sigma, int half_width);

// The convolution runs on the proximity −range, so a fold standing out towards the sensor is a positive blob
// whose LoG response has its minimum at the fold's centre, and a garment edge's minimum lies σ inside the
// cloth. Readings without a return are bridged linearly from their neighbours and the ends are extended
// with the nearest reading. Throws weft::Error for an empty scan, one without any finite reading, or σ,
// spacing or opening that are not positive and finite, or an opening narrower than two samples.
IrRefinement refine_grasp_on_scan(const IrScan& scan, const IrRefinementOptions& options = {});

}  // namespace weft::engine
