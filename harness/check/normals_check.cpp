// Cross-check of surface normals against the reference on random organized clouds (normal_cases.cpp).
//
// Tolerance. The validity mask must be identical: every backend decides it from the same float comparisons
// and integer chamfer distances. Normals differ because the fast backends sum float products through
// integral tables (the reference sums each window in double around its centre point). By Davis–Kahan a
// perturbation ΔC of the scatter matrix turns the smallest eigenvector by at most ‖ΔC‖/(λ1 − λ0). With
// d = q − r (r the backend's centring point, inside the cloud, so |d| ≤ 2R for R the largest distance of a
// valid point from the cloud's mean), rounding d to float moves each point by ≤ ε·2R, which changes C by
// ≤ 4ε·R·Σ|q − q̄| ≤ 4ε·R·√(n·trace C); the split products (normals_frame.hpp) round only their low parts,
// ≤ 3·2^−12·ε·|d|² each. So ‖ΔC‖ ≤ E = 4ε·R·√(n·tr C) + 3·2^−10·ε·n·R², and per pixel:
//   covariance: angle ≤ 0.01° + 2E/(λ1 − λ0) rad, |Δcurvature| ≤ 1e-4 + 2E/trace(C),
//   average_3d_gradient: angle ≤ 0.01° + 8ε·(Σ|Δq_x|/|G_x| + Σ|Δq_y|/|G_y|)/sin∠(G_x, G_y)
// (λ, G from the reference's own sums; ε = 2^−24). That worst-case bound is loose for typical pixels, so each
// case with ≥ 100 normals must also have ≥ 99 % of them within 0.05° of the reference.
// Where the reference's normal is nearly perpendicular to its viewing ray (|n·p̂| < 1e-3) the flip towards
// the camera may go either way within those errors, so such normals are compared up to sign.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "check_support.hpp"
#include "weft/core/error.hpp"
#include "weft/harness/check/check.hpp"
#include "weft/harness/check/normal_cases.hpp"
#include "weft/kernels/normals.hpp"
#include "weft/reference/normals.hpp"

namespace weft::harness {
namespace {

constexpr double degree = std::numbers::pi / 180.0;
constexpr double base_angle = 0.01 * degree;
constexpr double float_eps = 0x1.0p-24;
constexpr double typical_angle = 0.05 * degree;
constexpr double typical_share = 0.99;

Eigen::Vector3d point(const OrganizedCloud& c, int u, int v) { return {c.x.at(u, v), c.y.at(u, v), c.z.at(u, v)}; }

struct Bound {
  double angle_rad;
  double curvature;
};

// The reference's window, summed again to know how well conditioned its normal is.
// R² of the file comment: the largest squared distance of a valid point from the mean valid point.
double squared_radius(const OrganizedCloud& c) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double count = 0.0;
  for (int v = 0; v < c.height(); ++v) {
    for (int u = 0; u < c.width(); ++u) {
      if (c.valid(u, v)) sum += point(c, u, v), count += 1.0;
    }
  }
  if (count == 0.0) return 0.0;
  const Eigen::Vector3d mean = sum / count;
  double r2 = 0.0;
  for (int v = 0; v < c.height(); ++v) {
    for (int u = 0; u < c.width(); ++u) {
      if (c.valid(u, v)) r2 = std::max(r2, (point(c, u, v) - mean).squaredNorm());
    }
  }
  return r2;
}

Bound covariance_bound(const OrganizedCloud& c, int u, int v, int side, double r2) {
  const Eigen::Vector3d centre = point(c, u, v);
  Eigen::Vector3d s1 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d s2 = Eigen::Matrix3d::Zero();
  for (int qv = v - side / 2; qv < v - side / 2 + side; ++qv) {
    for (int qu = u - side / 2; qu < u - side / 2 + side; ++qu) {
      const Eigen::Vector3d d = point(c, qu, qv) - centre;
      s1 += d;
      s2 += d * d.transpose();
    }
  }
  const Eigen::Matrix3d cov = s2 - s1 * s1.transpose() / double(side * side);
  const Eigen::Vector3d lambda =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov, Eigen::EigenvaluesOnly).eigenvalues();
  const double n = double(side) * side;
  const double scatter_error =
      2.0 * (4.0 * float_eps * std::sqrt(r2 * n * std::max(cov.trace(), 0.0)) + 3.0 * 0x1.0p-10 * float_eps * n * r2);
  return {base_angle + scatter_error / std::max(lambda(1) - lambda(0), 1e-300),
          1e-4 + scatter_error / std::max(cov.trace(), 1e-300)};
}

Bound gradient_bound(const OrganizedCloud& c, int u, int v, int side) {
  Eigen::Vector3d gx = Eigen::Vector3d::Zero();
  Eigen::Vector3d gy = Eigen::Vector3d::Zero();
  double abs_x = 0.0;
  double abs_y = 0.0;
  for (int qv = v - side / 2; qv < v - side / 2 + side; ++qv) {
    for (int qu = u - side / 2; qu < u - side / 2 + side; ++qu) {
      const Eigen::Vector3d dx = point(c, qu + 1, qv) - point(c, qu - 1, qv);
      const Eigen::Vector3d dy = point(c, qu, qv + 1) - point(c, qu, qv - 1);
      gx += dx;
      gy += dy;
      abs_x += dx.norm();
      abs_y += dy.norm();
    }
  }
  const double sine = gy.cross(gx).norm() / (gx.norm() * gy.norm());
  return {base_angle + 8.0 * float_eps * (abs_x / gx.norm() + abs_y / gy.norm()) / sine, 0.0};
}

Eigen::Vector3d normal_at(const Image<float>& n, int u, int v) { return {n.at(u, v, 0), n.at(u, v, 1), n.at(u, v, 2)}; }

// Appended to "(", not "(" + std::string: GCC 12 inlines that operator+ into basic_string::insert and warns
// -Wrestrict about an overlap that cannot happen (a false positive inside libstdc++).
std::string describe(const Eigen::Vector3d& n) {
  std::string text = "(";
  text += std::to_string(n.x()) + ", " + std::to_string(n.y()) + ", " + std::to_string(n.z()) + ")";
  return text;
}

std::optional<Image<float>> run(const NormalCase& c, Backend backend, int threads, std::optional<ErrorCode>& error) {
  std::optional<Image<float>> normal_planes;
  error = error_of([&] { normal_planes = normals::compute(c.cloud, c.params, check_context(backend, threads)); });
  return normal_planes;
}

// Per-case tallies for the typical-error rule.
struct CaseTally {
  double r2 = 0.0;
  long compared = 0;
  long typical = 0;
};

void compare_pixel(const NormalCase& c, const Image<float>& expected, const Image<float>& actual, int side, int u,
                   int v, CaseTally& tally, CheckResult& result, const std::string& where) {
  const bool expected_valid = std::isfinite(expected.at(u, v, 0));
  const bool actual_valid = std::isfinite(actual.at(u, v, 0));
  const std::string at = where + " pixel (" + std::to_string(u) + "," + std::to_string(v) + ")";
  if (expected_valid != actual_valid) return fail(result, at + ": validity differs from the reference");
  if (!expected_valid) return;
  const bool covariance = c.params.method == normals::Method::covariance;
  const Bound bound =
      covariance ? covariance_bound(c.cloud, u, v, side, tally.r2) : gradient_bound(c.cloud, u, v, side);
  const Eigen::Vector3d e = normal_at(expected, u, v);
  const Eigen::Vector3d a = normal_at(actual, u, v);
  const bool grazing = std::fabs(e.dot(point(c.cloud, u, v).normalized())) < 1e-3;
  // atan2 of sine and cosine: acos near 1 would turn the float outputs' 1e-7 length error into 0.01°.
  const double cosine = grazing ? std::fabs(e.dot(a)) : e.dot(a);
  const double angle = std::atan2(e.cross(a).norm(), cosine);
  result.max_abs_error = std::max(result.max_abs_error, angle / degree);
  ++tally.compared;
  if (angle <= typical_angle) ++tally.typical;
  if (angle > bound.angle_rad) {
    return fail(result, at + " side " + std::to_string(side) + ": normal " + describe(a) + " is " +
                            std::to_string(angle / degree) + "° from the reference's " + describe(e) + ", bound " +
                            std::to_string(bound.angle_rad / degree) + "°");
  }
  if (!covariance) return;
  const double curvature_error = std::fabs(double(actual.at(u, v, 3)) - expected.at(u, v, 3));
  result.max_rel_error = std::max(result.max_rel_error, curvature_error);
  if (curvature_error > bound.curvature) {
    fail(result,
         at + ": curvature off by " + std::to_string(curvature_error) + ", bound " + std::to_string(bound.curvature));
  }
}

void check_case(Backend backend, const CheckOptions& options, int index, CheckResult& result) {
  // The index is spread by a prime rather than case_seed's unit step, as this checker always has, so that
  // its cases stay the ones it has always checked.
  CaseRandom random(case_seed(options, 0) + static_cast<std::uint64_t>(index) * 7919U);
  const NormalCase c = random_normal_case(random, index);
  const std::string where = case_where(index, c.description);
  const std::array<int, 2> threads = thread_counts(options, index);
  std::optional<ErrorCode> reference_error;
  const auto expected = run(c, Backend::reference, 1, reference_error);
  std::optional<ErrorCode> error;
  const auto actual = run(c, backend, threads[0], error);
  if (!compare_error_outcome(reference_error, error, result, where)) return;
  if (!expected) return;
  const Image<std::int32_t> sides = reference::normal_window_sides(c.cloud, c.params);
  CaseTally tally;
  tally.r2 = squared_radius(c.cloud);
  for (int v = 0; v < c.cloud.height(); ++v) {
    for (int u = 0; u < c.cloud.width(); ++u) {
      compare_pixel(c, *expected, *actual, sides.at(u, v), u, v, tally, result, where);
    }
  }
  if (tally.compared >= 100 && tally.typical < typical_share * tally.compared) {
    fail(result, where + ": only " + std::to_string(tally.typical) + " of " + std::to_string(tally.compared) +
                     " normals within 0.05° of the reference");
  }
  // Another thread count must give the same bits: bands and schedules never depend on it.
  std::optional<ErrorCode> second_error;
  const auto second = run(c, backend, threads[1], second_error);
  if (!second || !(*second == *actual)) {
    // NaN ≠ NaN, so compare bit patterns through the mask and values.
    for (std::size_t i = 0; second && i < actual->view().pixel_count() * normals::normal_planes; ++i) {
      const float x = actual->data()[i];
      const float y = second->data()[i];
      if (!(x == y || (x != x && y != y))) return fail(result, where + ": result depends on the thread count");
    }
    if (!second) fail(result, where + ": second thread count failed");
  }
}

}  // namespace

CheckResult check_normals(Backend backend, const CheckOptions& options) {
  return check_cases(HotPath::normals, backend, options,
                     "same mask; angle ≤ 0.01° + 2E/(λ1−λ0) (covariance) or 0.01° + 8ε·Σ|Δq|/|G|/sin "
                     "(gradient), 99% ≤ 0.05°; max abs = worst angle (°), max rel = worst curvature |Δ|",
                     check_case);
}

}  // namespace weft::harness
