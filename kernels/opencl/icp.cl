// ICP's correspondence step on a distance field, one work-item per source vertex: the function of
// kernels/include/weft/kernels/icp.hpp with the same float operations in the same order.
#pragma OPENCL FP_CONTRACT OFF

int cell(float p, float origin, float inverse_spacing, int n) {
  // fmin/fmax on a non-NaN value: the reference's clamp. Truncation of the non-negative u is its floor.
  return (int)fmin(fmax((p - origin) * inverse_spacing, 0.0f), (float)(n - 2));
}

__kernel void icp_correspond(__global const float* source, int count, __global const float* field_x,
                             __global const float* field_y, __global const float* field_z, float origin_x,
                             float origin_y, float origin_z, float spacing, float inverse_spacing,
                             float min_normal_squared, int nx, int ny, int nz,
                             __constant float* rt,  // rotation row-major, then translation
                             __global int* grid_point, __global float* closest, __global float* distance) {
  const int j = get_global_id(0);
  if (j >= count) return;
  const float vx = source[3 * j], vy = source[3 * j + 1], vz = source[3 * j + 2];
  float p[3];
  for (int k = 0; k < 3; ++k) p[k] = ((rt[3 * k] * vx + rt[3 * k + 1] * vy) + rt[3 * k + 2] * vz) + rt[9 + k];
  if (isnan(p[0]) || isnan(p[1]) || isnan(p[2])) {
    grid_point[j] = -1;
    closest[3 * j] = closest[3 * j + 1] = closest[3 * j + 2] = distance[j] = NAN;
    return;
  }
  const int cx = cell(p[0], origin_x, inverse_spacing, nx), cy = cell(p[1], origin_y, inverse_spacing, ny),
            cz = cell(p[2], origin_z, inverse_spacing, nz);
  const int base = (cz * ny + cy) * nx + cx;
  int chosen_corner = 0;
  float best = 0.0f;
  for (int corner = 0; corner < 8; ++corner) {
    const int i = base + (corner & 1) + ((corner >> 1) & 1) * nx + (corner >> 2) * nx * ny;
    const float ex = p[0] - field_x[i], ey = p[1] - field_y[i], ez = p[2] - field_z[i];
    const float d2 = (ex * ex + ey * ey) + ez * ez;
    if (corner == 0 || d2 < best) {
      best = d2;
      chosen_corner = corner;
    }
  }
  const int at[3] = {cx + (chosen_corner & 1), cy + ((chosen_corner >> 1) & 1), cz + (chosen_corner >> 2)};
  const int chosen = (at[2] * ny + at[1]) * nx + at[0];
  grid_point[j] = chosen;
  const float q[3] = {field_x[chosen], field_y[chosen], field_z[chosen]};
  const float origin[3] = {origin_x, origin_y, origin_z};
  float e[3];
  for (int k = 0; k < 3; ++k) e[k] = (origin[k] + spacing * (float)at[k]) - q[k];
  const float l2 = (e[0] * e[0] + e[1] * e[1]) + e[2] * e[2];
  if (!(l2 > min_normal_squared)) {  // a grid point on the surface: no tangent plane
    for (int k = 0; k < 3; ++k) closest[3 * j + k] = q[k];
    distance[j] = sqrt(best);
    return;
  }
  const float l = sqrt(l2);
  const float n[3] = {e[0] / l, e[1] / l, e[2] / l};
  const float s = ((p[0] - q[0]) * n[0] + (p[1] - q[1]) * n[1]) + (p[2] - q[2]) * n[2];
  for (int k = 0; k < 3; ++k) closest[3 * j + k] = p[k] - s * n[k];
  distance[j] = fabs(s);
}
