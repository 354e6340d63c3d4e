// FINDDD in OpenCL C 1.2 (seed 000 §5): vote planes, then descriptors read from their int integral images.
// The operations are those of weft::reference::finddd_* in the same order; the program is built with
// -cl-fp32-correctly-rounded-divide-sqrt and contraction is off, so every float result is bit-identical.
#pragma OPENCL FP_CONTRACT OFF

// Eq. (12), as finddd::soft_vote: d² added left to right, u = 1 − √d²/λ, 0 unless u > 0.
float soft_vote(__global const float* centre, const float spacing, const float nx, const float ny,
                const float nz) {
  const float dx = centre[0] - nx;
  const float dy = centre[1] - ny;
  const float dz = centre[2] - nz;
  const float dx2 = dx * dx;
  const float dy2 = dy * dy;
  const float dz2 = dz * dz;
  const float d2 = (dx2 + dy2) + dz2;
  const float u = 1.0f - sqrt(d2) / spacing;
  return u > 0.0f ? u : 0.0f;
}

uchar quantize_vote(const float u) {
  if (!(u > 0.0f)) return 0;
  const float scaled = u * (float)VOTE_SCALE;
  return (uchar)(int)(scaled + 0.5f);
}

// One work-item per pixel; plane b of `votes` follows plane b − 1, each width × height.
__kernel void finddd_votes(__global const float* normals, const int width, const int height,
                           __global const float* centres, const float spacing, const int bins,
                           const int soft_voting, __global uchar* votes) {
  const int x = get_global_id(0);
  const int y = get_global_id(1);
  if (x >= width || y >= height) return;
  const long plane = (long)width * height;
  const long at = (long)y * width + x;
  const float nx = normals[at], ny = normals[plane + at], nz = normals[2 * plane + at];
  int nearest = 0;
  float nearest_u = 0.0f;
  for (int b = 0; b < bins; ++b) {
    const float u = soft_vote(centres + 3 * b, spacing, nx, ny, nz);
    if (soft_voting) votes[b * plane + at] = quantize_vote(u);
    if (b == 0 || u > nearest_u) {
      nearest = b;
      nearest_u = u;
    }
  }
  if (soft_voting) return;
  for (int b = 0; b < bins; ++b) votes[b * plane + at] = (b == nearest && nearest_u > 0.0f) ? VOTE_SCALE : 0;
}

int box_sum(__global const int* t, const long row_stride, const int x0, const int y0, const int x1, const int y1) {
  return t[y1 * row_stride + x1] - t[y1 * row_stride + x0] - t[y0 * row_stride + x1] + t[y0 * row_stride + x0];
}

// Pass 1, one work-item per output pixel (i, j) = region pixel (origin_x + i, origin_y + j): numerator/T
// where the pixel is valid (support square fits, centre normal finite, T > 0), `invalid` elsewhere; and the
// validity mask. The float output passes 1 and NaN, the compact one S and 0.
__kernel void finddd_totals(__global const int* table, __global const float* normals, const int width,
                            const int height, const int bins, const int s, const int origin_x, const int origin_y,
                            const int out_width, const int out_height, const float numerator,
                            const float invalid, __global float* inverse_total, __global uchar* valid) {
  const int i = get_global_id(0);
  const int j = get_global_id(1);
  if (i >= out_width || j >= out_height) return;
  const int x = origin_x + i, y = origin_y + j;
  const int left = x - s / 2, top = y - s / 2;
  const long table_row = width + 1;
  const long table_plane = table_row * (height + 1);
  const long plane = (long)width * height;
  const long out_at = (long)j * out_width + i;
  const bool fits = left >= 0 && top >= 0 && left + s <= width && top + s <= height;
  int total = 0;
  for (int b = 0; fits && b < bins; ++b) total += box_sum(table + b * table_plane, table_row, left, top, left + s, top + s);
  const long at = (long)y * width + x;
  const bool finite = fits && isfinite(normals[at]) && isfinite(normals[plane + at]) && isfinite(normals[2 * plane + at]);
  const bool ok = finite && total > 0;
  valid[out_at] = ok ? 1 : 0;
  inverse_total[out_at] = ok ? numerator / (float)total : invalid;
}

// Pass 2, one work-item per (cell, bin, output row), that is one row of plane c·bins + b: the cell's sums
// (eq. 9) times 1/T, made an element by ELEMENT, in the columns [first, last) whose squares fit; OUTSIDE in the
// others and in rows that do not fit. Loops along the row, like the simd kernel's, let the compiler vectorize
// them and keep the writes contiguous; one work-item per pixel measured 20× slower. OpenCL C has no
// templates, so the body is a macro and each output below is one expansion of it.
#define FINDDD_CELLS_KERNEL(NAME, T, OUTSIDE, ELEMENT)                                                             \
  __kernel void NAME(__global const int* table, const int width, const int height, const int bins,                 \
                     __global const int* edges, const int cells, const int origin_x, const int origin_y,           \
                     const int first, const int last, const int out_width, const int out_height,                   \
                     __global const float* inverse_total, __global T* descriptors) {                               \
    const int cell = get_global_id(0);                                                                             \
    const int b = get_global_id(1);                                                                                \
    const int j = get_global_id(2);                                                                                \
    const int s = edges[cells];                                                                                    \
    const int top = origin_y + j - s / 2;                                                                          \
    __global T* out = descriptors + (cell * bins + b) * (long)out_width * out_height + (long)j * out_width;        \
    const bool row_fits = top >= 0 && top + s <= height;                                                           \
    const int outside_before = row_fits ? first : out_width;                                                       \
    for (int i = 0; i < outside_before; ++i) out[i] = OUTSIDE;                                                     \
    if (!row_fits) return;                                                                                         \
    for (int i = last; i < out_width; ++i) out[i] = OUTSIDE;                                                       \
    const int cy = cell / cells, cx = cell % cells;                                                                \
    const long table_row = width + 1;                                                                              \
    __global const int* t = table + b * table_row * (height + 1) + (origin_x - s / 2 + edges[cx]);                 \
    __global const int* r0 = t + (top + edges[cy]) * table_row;                                                    \
    __global const int* r1 = t + (top + edges[cy + 1]) * table_row;                                                \
    const int w = edges[cx + 1] - edges[cx];                                                                       \
    __global const float* inverse = inverse_total + (long)j * out_width;                                           \
    for (int i = first; i < last; ++i) {                                                                           \
      out[i] = ELEMENT((float)(r1[i + w] - r1[i] - r0[i + w] + r0[i]) * inverse[i]);                               \
    }                                                                                                              \
  }

// The float output: the value itself; 1/T is NaN at an invalid pixel, so its values come out NaN.
float float_element(const float value) { return value; }
FINDDD_CELLS_KERNEL(finddd_cells, float, NAN, float_element)

// The compact output: finddd::compact_value of the cell sum times S/T, rounded and saturated to a uchar (0 at
// invalid pixels, where S/T is 0, and in the columns and rows whose squares do not fit).
uchar compact_element(const float value) {
  const float rounded = value + 0.5f;
  return (uchar)(int)(rounded < 255.0f ? rounded : 255.0f);
}
FINDDD_CELLS_KERNEL(finddd_cells_compact, uchar, 0, compact_element)
