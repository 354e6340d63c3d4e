// The IR range-scan refinement of seed 003 §IV-B: Laplacian-of-Gaussian filtering (eq. 14) of one sweep.
#include "weft/engine/regrasp/ir_scan_refinement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "weft/core/error.hpp"

namespace weft::engine {
namespace {

bool positive_finite(double v) { return std::isfinite(v) && v > 0; }

void validate(const IrScan& scan, const IrRefinementOptions& options) {
  require(!scan.range_m.empty(), ErrorCode::invalid_argument, "IR scan: no readings");
  require(positive_finite(scan.spacing_m), ErrorCode::invalid_argument,
          "IR scan: sample spacing must be positive and finite");
  require(positive_finite(options.sigma_samples), ErrorCode::invalid_argument,
          "IR scan refinement: σ must be positive and finite");
  require(positive_finite(options.gripper_opening_m) && options.gripper_opening_m >= 2 * scan.spacing_m,
          ErrorCode::invalid_argument,
          "IR scan refinement: the gripper opening must be finite and span at least two samples");
}

// Proximity (−range) with the holes bridged: linearly between finite readings, constant beyond the ends.
std::vector<double> filled_proximity(const std::vector<float>& range_m) {
  const int n = static_cast<int>(range_m.size());
  std::vector<int> valid;
  for (int i = 0; i < n; ++i)
    if (std::isfinite(range_m[i])) valid.push_back(i);
  require(!valid.empty(), ErrorCode::invalid_argument, "IR scan: no reading has a return");
  std::vector<double> out(n);
  std::size_t next = 0;  // first valid index ≥ i
  for (int i = 0; i < n; ++i) {
    while (next < valid.size() && valid[next] < i) ++next;
    if (next == valid.size()) {
      out[i] = -range_m[valid.back()];
    } else if (valid[next] == i || next == 0) {
      out[i] = -range_m[valid[next]];
    } else {
      const int a = valid[next - 1], b = valid[next];
      const double t = static_cast<double>(i - a) / (b - a);
      out[i] = -((1 - t) * range_m[a] + t * range_m[b]);
    }
  }
  return out;
}

std::vector<double> convolved(const std::vector<double>& signal, const std::vector<double>& kernel) {
  const int n = static_cast<int>(signal.size()), half = static_cast<int>(kernel.size() / 2);
  std::vector<double> out(n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int k = -half; k <= half; ++k) out[i] += kernel[k + half] * signal[std::clamp(i - k, 0, n - 1)];
  return out;
}

// The vertex of the parabola through the minimum and its neighbours, in samples from the minimum.
double parabola_offset(const std::vector<double>& r, int i) {
  if (i == 0 || i + 1 == static_cast<int>(r.size())) return 0;
  const double curvature = r[i - 1] - 2 * r[i] + r[i + 1];
  return curvature > 0 ? 0.5 * (r[i - 1] - r[i + 1]) / curvature : 0;
}

// The sign change of r nearest to sample i, linearly interpolated; NaN when r never changes sign. Values
// within rounding of zero (flat stretches of the scan) carry no sign, so they make no crossing.
double nearest_zero_crossing(const std::vector<double>& r, int i) {
  const int n = static_cast<int>(r.size());
  double largest = 0;
  for (double v : r) largest = std::max(largest, std::abs(v));
  const double tolerance = 1e-9 * largest;
  const auto sign = [&](double v) { return v > tolerance ? 1 : v < -tolerance ? -1 : 0; };
  for (int step = 0; step < n; ++step) {
    for (int j : {i + step, i - step - 1}) {
      if (j < 0 || j + 1 >= n) continue;
      if (sign(r[j]) * sign(r[j + 1]) < 0) return j + r[j] / (r[j] - r[j + 1]);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

double laplacian_of_gaussian(double x, double sigma) {
  const double s2 = sigma * sigma;
  return (x * x / (s2 * s2) - 1 / s2) * std::exp(-x * x / (2 * s2));
}

std::vector<double> laplacian_of_gaussian_kernel(double sigma, int half_width) {
  require(positive_finite(sigma) && half_width >= 1, ErrorCode::invalid_argument,
          "LoG kernel: σ must be positive and the half width at least one sample");
  std::vector<double> kernel(2 * half_width + 1);
  for (int k = -half_width; k <= half_width; ++k) kernel[k + half_width] = laplacian_of_gaussian(k, sigma);
  const double mean = std::accumulate(kernel.begin(), kernel.end(), 0.0) / static_cast<double>(kernel.size());
  for (double& v : kernel) v -= mean;
  return kernel;
}

IrRefinement refine_grasp_on_scan(const IrScan& scan, const IrRefinementOptions& options) {
  validate(scan, options);
  const int half_width = static_cast<int>(std::lround(0.5 * options.gripper_opening_m / scan.spacing_m));
  IrRefinement out;
  out.response =
      convolved(filled_proximity(scan.range_m), laplacian_of_gaussian_kernel(options.sigma_samples, half_width));
  out.grasp_sample =
      static_cast<int>(std::min_element(out.response.begin(), out.response.end()) - out.response.begin());
  out.grasp_m = (out.grasp_sample + parabola_offset(out.response, out.grasp_sample)) * scan.spacing_m;
  out.edge_m = nearest_zero_crossing(out.response, out.grasp_sample) * scan.spacing_m;
  return out;
}

}  // namespace weft::engine
