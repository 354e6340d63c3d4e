// Surface-normal row kernels, written once and compiled per SIMD target (cmake/WeftSimd.cmake), each copy in
// its own namespace. Lanes are pixels: box sums of a whole vector of pixels load contiguously when they share
// one window side (the common case away from edges), else each lane's four corners are read one by one.
#pragma once

#include "simd_kernels_prologue.hpp"

#include <algorithm>
#include <limits>

#include "normals_simd.hpp"

namespace weft::simd::WEFT_SIMD_NAMESPACE {
namespace {

using Batch = xsimd::batch<double, WEFT_SIMD_ARCH>;
constexpr int lanes = static_cast<int>(Batch::size);

struct Vec3 {
  Batch x, y, z;
};

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

Batch squared_norm(const Vec3& a) { return a.x * a.x + a.y * a.y + a.z * a.z; }

Vec3 select(const xsimd::batch_bool<double, WEFT_SIMD_ARCH>& m, const Vec3& a, const Vec3& b) {
  return {xsimd::select(m, a.x, b.x), xsimd::select(m, a.y, b.y), xsimd::select(m, a.z, b.z)};
}

// Box sums of `count` planes for the pixels u … u+lanes−1 of job.v. Lanes without a window get zeros.
// Corner order is weft::integral::box_sum's in both paths, so they give the same bits.
void box_sums(const NormalRowJob& job, int u, int count, Batch* sums) {
  const std::int32_t* side = job.sides + u;
  const bool full = u + lanes <= job.width;
  const bool uniform = full && side[0] > 0 && std::all_of(side, side + lanes, [&](int s) { return s == side[0]; });
  if (uniform) {
    const int s = side[0];
    const double* top = job.table + static_cast<std::ptrdiff_t>(job.v - s / 2 - job.first_row) * job.row_stride;
    const double* bottom = top + s * job.row_stride;
    const int x0 = u - s / 2;
    for (int k = 0; k < count; ++k) {
      const std::ptrdiff_t off = k * job.plane_stride;
      sums[k] = Batch::load_unaligned(bottom + off + x0 + s) - Batch::load_unaligned(bottom + off + x0) -
                Batch::load_unaligned(top + off + x0 + s) + Batch::load_unaligned(top + off + x0);
    }
    return;
  }
  alignas(64) double lane_sums[15][lanes] = {};
  for (int l = 0; l < lanes && u + l < job.width; ++l) {
    const int s = side[l];
    if (s == 0) continue;
    const double* top = job.table + static_cast<std::ptrdiff_t>(job.v - s / 2 - job.first_row) * job.row_stride;
    const double* bottom = top + s * job.row_stride;
    const int x0 = u + l - s / 2;
    for (int k = 0; k < count; ++k) {
      const std::ptrdiff_t off = k * job.plane_stride;
      lane_sums[k][l] = bottom[off + x0 + s] - bottom[off + x0] - top[off + x0 + s] + top[off + x0];
    }
  }
  for (int k = 0; k < count; ++k) sums[k] = Batch::load_aligned(lane_sums[k]);
}

Vec3 load_points(const NormalRowJob& job, int u) {
  alignas(64) double p[3][lanes] = {};
  for (int l = 0; l < lanes && u + l < job.width; ++l) {
    p[0][l] = job.x[u + l];
    p[1][l] = job.y[u + l];
    p[2][l] = job.z[u + l];
  }
  return {Batch::load_aligned(p[0]), Batch::load_aligned(p[1]), Batch::load_aligned(p[2])};
}

// Viewpoint at the origin: flip n when it points away from the camera, p·n > 0.
Vec3 towards_camera(const Vec3& n, const Vec3& p) {
  const auto away = (n.x * p.x + n.y * p.y + n.z * p.z) > Batch(0.0);
  return select(away, Vec3{-n.x, -n.y, -n.z}, n);
}

void store(const NormalRowJob& job, int u, const Vec3& n, const Batch& curvature,
           const xsimd::batch_bool<double, WEFT_SIMD_ARCH>& valid) {
  const Batch nan(std::numeric_limits<double>::quiet_NaN());
  alignas(64) double planes[4][lanes];
  xsimd::select(valid, n.x, nan).store_aligned(planes[0]);
  xsimd::select(valid, n.y, nan).store_aligned(planes[1]);
  xsimd::select(valid, n.z, nan).store_aligned(planes[2]);
  xsimd::select(valid, curvature, nan).store_aligned(planes[3]);
  for (int l = 0; l < lanes && u + l < job.width; ++l) {
    for (int k = 0; k < 4; ++k) job.out[k][u + l] = static_cast<float>(planes[k][l]);
  }
}

// Smallest eigenvalue of a symmetric 3×3 matrix by the trigonometric solution of its characteristic cubic
// (Smith 1961): λ = m + 2·p·cos(φ + 2π/3), with m = trace/3, p² = ‖C − mI‖²_F/6, φ = acos(det((C − mI)/p)/2)/3.
Batch smallest_eigenvalue(Batch c00, Batch c01, Batch c02, Batch c11, Batch c12, Batch c22) {
  const Batch m = (c00 + c11 + c22) / Batch(3.0);
  const Batch a = c00 - m;
  const Batch d = c11 - m;
  const Batch f = c22 - m;
  const Batch p2 = (a * a + d * d + f * f + Batch(2.0) * (c01 * c01 + c02 * c02 + c12 * c12)) / Batch(6.0);
  const Batch p = xsimd::sqrt(p2);
  const Batch det = a * (d * f - c12 * c12) - c01 * (c01 * f - c12 * c02) + c02 * (c01 * c12 - d * c02);
  const Batch safe_p = xsimd::select(p > Batch(0.0), p, Batch(1.0));
  const Batch r = xsimd::clip(det / (Batch(2.0) * safe_p * safe_p * safe_p), Batch(-1.0), Batch(1.0));
  const Batch phi = xsimd::acos(r) / Batch(3.0);
  return m + Batch(2.0) * p * xsimd::cos(phi + Batch(2.0943951023931954923));
}

// Its eigenvector: the longest cross product of two rows of C − λI (rows that span its 2-D row space).
Vec3 eigenvector(Batch c00, Batch c01, Batch c02, Batch c11, Batch c12, Batch c22, Batch lambda) {
  const Vec3 r0{c00 - lambda, c01, c02};
  const Vec3 r1{c01, c11 - lambda, c12};
  const Vec3 r2{c02, c12, c22 - lambda};
  Vec3 best = cross(r0, r1);
  Batch best_norm = squared_norm(best);
  const Vec3 b = cross(r0, r2);
  const Batch b_norm = squared_norm(b);
  best = select(b_norm > best_norm, b, best);
  best_norm = xsimd::max(b_norm, best_norm);
  const Vec3 c = cross(r1, r2);
  const Batch c_norm = squared_norm(c);
  best = select(c_norm > best_norm, c, best);
  best_norm = xsimd::max(c_norm, best_norm);
  // A double smallest eigenvalue leaves no unique normal; (0, 0, 1) stands in, as any unit vector would.
  const auto degenerate = best_norm <= Batch(0.0);
  const Batch inv = Batch(1.0) / xsimd::sqrt(xsimd::select(degenerate, Batch(1.0), best_norm));
  return select(degenerate, Vec3{Batch(0.0), Batch(0.0), Batch(1.0)}, Vec3{best.x * inv, best.y * inv, best.z * inv});
}

// Step 4a of weft/kernels/normals.hpp on integral-table sums: C = S2 − S1·S1ᵀ/n.
void covariance_row(const NormalRowJob& job) {
  for (int u = 0; u < job.width; u += lanes) {
    Batch s[15];
    box_sums(job, u, 15, s);
    for (int k = 3; k < 9; ++k) s[k] = s[k] + s[k + 6];  // high and low parts of each second-order sum
    alignas(64) double count[lanes] = {};
    for (int l = 0; l < lanes && u + l < job.width; ++l) count[l] = double(job.sides[u + l]) * job.sides[u + l];
    const Batch n = xsimd::max(Batch::load_aligned(count), Batch(1.0));
    const Batch c00 = s[3] - s[0] * s[0] / n;
    const Batch c01 = s[4] - s[0] * s[1] / n;
    const Batch c02 = s[5] - s[0] * s[2] / n;
    const Batch c11 = s[6] - s[1] * s[1] / n;
    const Batch c12 = s[7] - s[1] * s[2] / n;
    const Batch c22 = s[8] - s[2] * s[2] / n;
    const Batch trace = c00 + c11 + c22;
    const auto valid = trace > Batch(0.0);
    const Batch safe_trace = xsimd::select(valid, trace, Batch(1.0));
    const Batch lambda = smallest_eigenvalue(c00, c01, c02, c11, c12, c22);
    const Vec3 normal = towards_camera(eigenvector(c00, c01, c02, c11, c12, c22, lambda), load_points(job, u));
    store(job, u, normal, xsimd::max(lambda, Batch(0.0)) / safe_trace, valid);
  }
}

// Step 4b: n = G_y × G_x from the summed central differences.
void gradient_row(const NormalRowJob& job) {
  for (int u = 0; u < job.width; u += lanes) {
    Batch s[6];
    box_sums(job, u, 6, s);
    const Vec3 n = cross(Vec3{s[3], s[4], s[5]}, Vec3{s[0], s[1], s[2]});
    const Batch length2 = squared_norm(n);
    const auto valid = length2 > Batch(0.0);
    const Batch inv = Batch(1.0) / xsimd::sqrt(xsimd::select(valid, length2, Batch(1.0)));
    const Vec3 normal = towards_camera(Vec3{n.x * inv, n.y * inv, n.z * inv}, load_points(job, u));
    store(job, u, normal, Batch(std::numeric_limits<double>::quiet_NaN()), valid);
  }
}

}  // namespace

NormalRowKernels normal_row_kernels() { return {&covariance_row, &gradient_row}; }

}  // namespace weft::simd::WEFT_SIMD_NAMESPACE
