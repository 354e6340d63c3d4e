// The multiscale ridge filter in OpenCL C 1.2 (seed 002 §III-A, eq. 1): the operations of
// weft::reference::ridge in the same order. Built with -cl-fp32-correctly-rounded-divide-sqrt and
// contraction off, so every float result is bit-identical to the reference.
#pragma OPENCL FP_CONTRACT OFF

float pos(const float v) { return v > 0.0f ? v : 0.0f; }
float smaller(const float a, const float b) { return b < a ? b : a; }

// Step 1 along rows: one work-item per pixel of `rows` stacked rows of `width` pixels.
__kernel void ridge_smooth_rows(__global const float* in, __global float* out, const int width, const int rows,
                                __constant float* w, const int radius) {
  const int x = get_global_id(0), y = get_global_id(1);
  if (x >= width || y >= rows) return;
  __global const float* row = in + (long)y * width;
  float sum = w[0] * row[x];
  for (int k = 1; k <= radius; ++k) sum = sum + w[k] * (row[max(x - k, 0)] + row[min(x + k, width - 1)]);
  out[(long)y * width + x] = sum;
}

// Step 1 down columns, each of `planes` planes clamped to its own rows.
__kernel void ridge_smooth_columns(__global const float* in, __global float* out, const int width,
                                   const int height, const int planes, __constant float* w, const int radius) {
  const int x = get_global_id(0), py = get_global_id(1);
  if (x >= width || py >= height * planes) return;
  const int y = py % height;
  __global const float* column = in + (long)(py - y) * width + x;
  float sum = w[0] * column[(long)y * width];
  for (int k = 1; k <= radius; ++k) {
    sum = sum + w[k] * (column[(long)max(y - k, 0) * width] + column[(long)min(y + k, height - 1) * width]);
  }
  out[(long)py * width + x] = sum;
}

// Steps 2–3: Sobel slopes and their products (three planes of `products`).
__kernel void ridge_sobel(__global const float* s, __global float* gx, __global float* gy,
                          __global float* products, const int width, const int height) {
  const int x = get_global_id(0), y = get_global_id(1);
  if (x >= width || y >= height) return;
  const int w = max(x - 1, 0), e = min(x + 1, width - 1);
  __global const float* above = s + (long)max(y - 1, 0) * width;
  __global const float* row = s + (long)y * width;
  __global const float* below = s + (long)min(y + 1, height - 1) * width;
  const float sx = ((above[e] - above[w]) + 2.0f * (row[e] - row[w])) + (below[e] - below[w]);
  const float sy = ((below[w] - above[w]) + 2.0f * (below[x] - above[x])) + (below[e] - above[e]);
  const float dx = sx * 0.125f, dy = sy * 0.125f;
  const long at = (long)y * width + x, plane = (long)width * height;
  gx[at] = dx;
  gy[at] = dy;
  products[at] = dx * dx;
  products[plane + at] = dx * dy;
  products[2 * plane + at] = dy * dy;
}

float bilinear(__global const float* p, const int width, const int height, const float px, const float py) {
  const float fx = floor(px), fy = floor(py);
  const int x0 = (int)fx, y0 = (int)fy;
  const int x1 = min(x0 + 1, width - 1), y1 = min(y0 + 1, height - 1);
  const float tx = px - fx, ty = py - fy;
  const float v00 = p[(long)y0 * width + x0], v10 = p[(long)y0 * width + x1];
  const float v01 = p[(long)y1 * width + x0], v11 = p[(long)y1 * width + x1];
  const float a = v00 + tx * (v10 - v00);
  const float b = v01 + tx * (v11 - v01);
  return a + ty * (b - a);
}

// Steps 4–6: the structure matrix's dominant direction, eq. (1) and the best scale so far.
__kernel void ridge_response(__global const float* gx, __global const float* gy, __global const float* j,
                             __global float* maps, const int width, const int height, const float sigma) {
  const int x = get_global_id(0), y = get_global_id(1);
  if (x >= width || y >= height) return;
  const long at = (long)y * width + x, plane = (long)width * height;
  const float d = j[at] - j[2 * plane + at];
  const float e = 2.0f * j[plane + at];
  const float q = sqrt(d * d + e * e);
  const float c2 = q > 0.0f ? d / q : 1.0f;
  const float nx = sqrt(pos((1.0f + c2) * 0.5f));
  const float m = sqrt(pos((1.0f - c2) * 0.5f));
  const float ny = e < 0.0f ? -m : m;
  const float ox = sigma * nx, oy = sigma * ny;
  const float max_x = (float)(width - 1), max_y = (float)(height - 1);
  const float xl = smaller(pos((float)x - ox), max_x), yl = smaller(pos((float)y - oy), max_y);
  const float xr = smaller(pos((float)x + ox), max_x), yr = smaller(pos((float)y + oy), max_y);
  const float sl = bilinear(gx, width, height, xl, yl) * nx + bilinear(gy, width, height, xl, yl) * ny;
  const float sr = bilinear(gx, width, height, xr, yr) * nx + bilinear(gy, width, height, xr, yr) * ny;
  const float value = sigma * smaller(pos(sl), pos(-sr));
  if (!(value > maps[at])) return;
  maps[at] = value;
  maps[plane + at] = nx;
  maps[2 * plane + at] = ny;
  maps[3 * plane + at] = sigma;
}

// Step P's column pass and decimation: out(i, j) from the row-smoothed level below, `in` (`width` ×
// `height`), at its pixel (2i, 2j); out is `out_width` × `out_height`.
__kernel void ridge_reduce_columns(__global const float* in, __global float* out, const int width, const int height,
                                   const int out_width, const int out_height, __constant float* w, const int radius) {
  const int i = get_global_id(0), j = get_global_id(1);
  if (i >= out_width || j >= out_height) return;
  __global const float* column = in + 2 * i;
  const int y = 2 * j;
  float sum = w[0] * column[(long)y * width];
  for (int k = 1; k <= radius; ++k) {
    sum = sum + w[k] * (column[(long)max(y - k, 0) * width] + column[(long)min(y + k, height - 1) * width]);
  }
  out[(long)j * out_width + i] = sum;
}

// Step M's interpolation halfway between b and c (the Catmull–Rom cubic at t = 1/2).
float halfway(const float a, const float b, const float c, const float d) {
  return 0.5625f * (b + c) - 0.0625f * (a + d);
}

float coarse_response(__global const float* coarse, const int width, const int height, const int i, const int j) {
  return coarse[(long)clamp(j, 0, height - 1) * width + clamp(i, 0, width - 1)];
}

// The coarse response interpolated down column i to fine row y.
float coarse_column(__global const float* coarse, const int width, const int height, const int i, const int y) {
  const int j = y / 2;
  if (y % 2 == 0) return coarse_response(coarse, width, height, i, j);
  return halfway(coarse_response(coarse, width, height, i, j - 1), coarse_response(coarse, width, height, i, j),
                 coarse_response(coarse, width, height, i, j + 1), coarse_response(coarse, width, height, i, j + 2));
}

// Step M: the coarse maps (`coarse_width` × `coarse_height`, 4 planes) merged into the finer level's.
__kernel void ridge_merge(__global const float* coarse, __global float* maps, const int width, const int height,
                          const int coarse_width, const int coarse_height) {
  const int x = get_global_id(0), y = get_global_id(1);
  if (x >= width || y >= height) return;
  const int i = x / 2, j = y / 2;
  const int cw = coarse_width, ch = coarse_height;
  const float up = x % 2 == 0 ? coarse_column(coarse, cw, ch, i, y)
                              : halfway(coarse_column(coarse, cw, ch, i - 1, y), coarse_column(coarse, cw, ch, i, y),
                                        coarse_column(coarse, cw, ch, i + 1, y), coarse_column(coarse, cw, ch, i + 2, y));
  const long cplane = (long)cw * ch, plane = (long)width * height;
  const long at = (long)j * cw + i;
  const float candidate = coarse[at] > 0.0f ? up : 0.0f;
  const long out = (long)y * width + x;
  if (!(candidate > maps[out])) return;
  maps[out] = candidate;
  maps[plane + out] = coarse[cplane + at];
  maps[2 * plane + out] = coarse[2 * cplane + at];
  maps[3 * plane + out] = 2.0f * coarse[3 * cplane + at];
}
