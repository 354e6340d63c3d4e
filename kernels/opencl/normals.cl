// Surface normals in OpenCL C 1.2 with cl_khr_fp64: the steps of weft/kernels/normals.hpp. The window
// decision (steps 1–3) uses the reference's float comparisons and integer distances, so the validity mask is
// the reference's; the sums come from weft's integral tables of float planes, as in the simd backend.
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
#pragma OPENCL FP_CONTRACT OFF

#define AXIS_STEP 10
#define DIAGONAL_EXTRA 4

// PCL's jump test, in the reference's float order.
bool depth_jump(float z, float z_neighbour, float factor) {
  if (!isfinite(z) || !isfinite(z_neighbour)) return true;
  return fabs(z - z_neighbour) > factor * (fabs(z) + 1.0f) * 2.0f;
}

// One work-item per row: edges of the row (step 1), then each pixel's distance along the row to the nearest.
__kernel void normal_row_edges(__global const float* z, const int width, const int height, const float factor,
                               __global int* row_distance) {
  const int v = get_global_id(0);
  if (v >= height) return;
  const int none = width + height;
  __global const float* row = z + (long)v * width;
  __global int* h = row_distance + (long)v * width;
  for (int u = 0; u < width; ++u) {
    const bool edge = !isfinite(row[u]) || (u + 1 < width && depth_jump(row[u], row[u + 1], factor)) ||
                      (u > 0 && depth_jump(row[u - 1], row[u], factor)) ||
                      (v + 1 < height && depth_jump(row[u], row[u + width], factor)) ||
                      (v > 0 && depth_jump(row[u - width], row[u], factor));
    h[u] = edge ? 0 : none;
  }
  for (int u = 1; u < width; ++u) h[u] = min(h[u], h[u - 1] + 1);
  for (int u = width - 2; u >= 0; --u) h[u] = min(h[u], h[u + 1] + 1);
}

// One work-item per pixel: the chamfer distance from the rows' nearest edges (step 2), then the side (step 3).
// z/10 is divided in double and rounded to float, which equals the correctly rounded float quotient.
__kernel void normal_sides(__global const float* z, __global const int* row_distance, const int width,
                           const int height, const int reach, const float smoothing, const int depth_dependent,
                           const int margin, __global int* sides) {
  const int u = get_global_id(0);
  const int v = get_global_id(1);
  if (u >= width || v >= height) return;
  const int none = width + height;
  int distance = AXIS_STEP * none;
  for (int b = max(0, v - reach); b <= min(height - 1, v + reach); ++b) {
    const int a = row_distance[(long)b * width + u];
    if (a == none) continue;
    const int dv = abs(b - v);
    distance = min(distance, AXIS_STEP * max(a, dv) + DIAGONAL_EXTRA * min(a, dv));
  }
  const float zp = z[(long)v * width + u];
  int side = 0;
  const float cap = depth_dependent ? smoothing + (float)((double)zp / 10.0) : smoothing;
  if (isfinite(zp) && distance > 2 * AXIS_STEP && cap > 2.0f) {
    const int cap_side = (int)floor(fmin(cap, (float)(width + height)));
    side = min(distance / AXIS_STEP, cap_side);
    const int u0 = u - side / 2;
    const int v0 = v - side / 2;
    if (!(u0 >= margin && v0 >= margin && u0 + side <= width - margin && v0 + side <= height - margin)) side = 0;
  }
  sides[(long)v * width + u] = side;
}

// d's 12 leading significant bits: high·high products are exact (normals_frame.hpp's split_product).
float high12(float a) { return as_float(as_uint(a) & 0xFFFFF000u); }

// Covariance planes: d = (p − ref)·scale (the host picks ref and a power-of-two scale with |d| ≤ 1), then
// the high and low parts of d_x², d_x·d_y, d_x·d_z, d_y², d_y·d_z, d_z².
__kernel void normal_covariance_planes(__global const float* x, __global const float* y, __global const float* z,
                                       const int width, const int height, const double ref_x, const double ref_y,
                                       const double ref_z, const double scale, __global float* planes) {
  const int u = get_global_id(0);
  const int v = get_global_id(1);
  if (u >= width || v >= height) return;
  const long i = (long)v * width + u;
  const long plane = (long)width * height;
  const bool ok = isfinite(z[i]);
  const float dx = ok ? (float)(((double)x[i] - ref_x) * scale) : 0.0f;
  const float dy = ok ? (float)(((double)y[i] - ref_y) * scale) : 0.0f;
  const float dz = ok ? (float)(((double)z[i] - ref_z) * scale) : 0.0f;
  const float d[3] = {dx, dy, dz};
  const int terms[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
  for (int k = 0; k < 3; ++k) planes[i + k * plane] = d[k];
  for (int k = 0; k < 6; ++k) {
    const float a = d[terms[k][0]];
    const float b = d[terms[k][1]];
    const float ah = high12(a);
    const float bh = high12(b);
    const float al = a - ah;
    const float bl = b - bh;
    planes[i + (3 + k) * plane] = ah * bh;
    planes[i + (9 + k) * plane] = ah * bl + al * bh + al * bl;
  }
}

float half_difference(float after, float before) {
  const float d = 0.5f * after - 0.5f * before;
  return isfinite(d) ? d : 0.0f;
}

// Gradient planes: halved central differences along x (3 planes) then y (3 planes); 0 where undefined.
__kernel void normal_gradient_planes(__global const float* x, __global const float* y, __global const float* z,
                                     const int width, const int height, __global float* planes) {
  const int u = get_global_id(0);
  const int v = get_global_id(1);
  if (u >= width || v >= height) return;
  const long i = (long)v * width + u;
  const long plane = (long)width * height;
  __global const float* coords[3] = {x, y, z};
  const bool inner_u = u > 0 && u + 1 < width;
  const bool inner_v = v > 0 && v + 1 < height;
  for (int k = 0; k < 3; ++k) {
    __global const float* p = coords[k];
    planes[i + k * plane] = inner_u ? half_difference(p[i + 1], p[i - 1]) : 0.0f;
    planes[i + (3 + k) * plane] = inner_v ? half_difference(p[i + width], p[i - width]) : 0.0f;
  }
}

// A window's sum of one plane from four corners of its (width+1)×(height+1) table, box_sum's order.
double box_sum(__global const double* table, int width, int height, int plane, int x0, int y0, int side) {
  const long tw = width + 1;
  __global const double* t = table + (long)plane * (height + 1) * tw;
  const int x1 = x0 + side;
  const int y1 = y0 + side;
  return t[y1 * tw + x1] - t[y1 * tw + x0] - t[y0 * tw + x1] + t[y0 * tw + x0];
}

double3 towards_camera(double3 n, double3 p) { return dot(n, p) > 0.0 ? -n : n; }

// Smallest eigenvalue of a symmetric 3×3 matrix, trigonometric solution of the characteristic cubic.
double smallest_eigenvalue(double c00, double c01, double c02, double c11, double c12, double c22) {
  const double m = (c00 + c11 + c22) / 3.0;
  const double a = c00 - m;
  const double d = c11 - m;
  const double f = c22 - m;
  const double p2 = (a * a + d * d + f * f + 2.0 * (c01 * c01 + c02 * c02 + c12 * c12)) / 6.0;
  const double p = sqrt(p2);
  const double det = a * (d * f - c12 * c12) - c01 * (c01 * f - c12 * c02) + c02 * (c01 * c12 - d * c02);
  const double safe_p = p > 0.0 ? p : 1.0;
  const double r = clamp(det / (2.0 * safe_p * safe_p * safe_p), -1.0, 1.0);
  return m + 2.0 * p * cos(acos(r) / 3.0 + 2.0943951023931954923);
}

// Its eigenvector: the longest cross product of two rows of C − λI; (0, 0, 1) when λ is a double root.
double3 eigenvector(double c00, double c01, double c02, double c11, double c12, double c22, double lambda) {
  const double3 r0 = (double3)(c00 - lambda, c01, c02);
  const double3 r1 = (double3)(c01, c11 - lambda, c12);
  const double3 r2 = (double3)(c02, c12, c22 - lambda);
  double3 best = cross(r0, r1);
  double best_norm = dot(best, best);
  const double3 b = cross(r0, r2);
  if (dot(b, b) > best_norm) {
    best = b;
    best_norm = dot(b, b);
  }
  const double3 c = cross(r1, r2);
  if (dot(c, c) > best_norm) {
    best = c;
    best_norm = dot(c, c);
  }
  return best_norm > 0.0 ? best / sqrt(best_norm) : (double3)(0.0, 0.0, 1.0);
}

// One work-item per pixel: step 4a (covariance, 15 tables) or 4b (gradient, 6 tables).
__kernel void normal_estimate(__global const double* tables, __global const int* sides, __global const float* x,
                              __global const float* y, __global const float* z, const int width,
                              const int height, const int covariance, __global float* out) {
  const int u = get_global_id(0);
  const int v = get_global_id(1);
  if (u >= width || v >= height) return;
  const long i = (long)v * width + u;
  const long plane = (long)width * height;
  const int side = sides[i];
  float4 result = (float4)(NAN, NAN, NAN, NAN);
  if (side > 0) {
    const int x0 = u - side / 2;
    const int y0 = v - side / 2;
    double s[15];
    for (int k = 0; k < (covariance ? 15 : 6); ++k) s[k] = box_sum(tables, width, height, k, x0, y0, side);
    for (int k = 3; covariance && k < 9; ++k) s[k] += s[k + 6];  // high and low parts of each product
    const double3 p = (double3)(x[i], y[i], z[i]);
    if (covariance) {
      const double n = (double)side * side;
      const double c00 = s[3] - s[0] * s[0] / n;
      const double c01 = s[4] - s[0] * s[1] / n;
      const double c02 = s[5] - s[0] * s[2] / n;
      const double c11 = s[6] - s[1] * s[1] / n;
      const double c12 = s[7] - s[1] * s[2] / n;
      const double c22 = s[8] - s[2] * s[2] / n;
      const double trace = c00 + c11 + c22;
      if (trace > 0.0) {
        const double lambda = smallest_eigenvalue(c00, c01, c02, c11, c12, c22);
        const double3 normal = towards_camera(eigenvector(c00, c01, c02, c11, c12, c22, lambda), p);
        result = (float4)((float)normal.x, (float)normal.y, (float)normal.z, (float)(fmax(lambda, 0.0) / trace));
      }
    } else {
      const double3 g = cross((double3)(s[3], s[4], s[5]), (double3)(s[0], s[1], s[2]));
      const double length2 = dot(g, g);
      if (length2 > 0.0) {
        const double3 normal = towards_camera(g / sqrt(length2), p);
        result = (float4)((float)normal.x, (float)normal.y, (float)normal.z, NAN);
      }
    }
  }
  out[i] = result.x;
  out[i + plane] = result.y;
  out[i + 2 * plane] = result.z;
  out[i + 3 * plane] = result.w;
}
