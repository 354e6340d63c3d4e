// Zhang-Suen thinning in OpenCL C 1.2, bit-parallel: 64 pixels a ulong, one work-item per row.
// Layout (as in the simd backend): row y of the packed image starts at (y + 1) * stride + 1 with a zero
// guard word on each side and zero guard rows above and below; bit b of word i is pixel (64 i + b, y).
// Every decision of a sub-iteration reads `state` and writes `next`: the parallel update of Zhang & Suen
// 1984, so the result is bit-identical to weft::reference::zhang_suen.

// One work-item per (word, row): bit b set where pixel 64 i + b is non-zero.
__kernel void zs_pack(__global const uchar* pixels, const int width, const int height, const int stride,
                      __global ulong* packed) {
  const int i = get_global_id(0);
  const int y = get_global_id(1);
  const int x0 = 64 * i;
  if (x0 >= width || y >= height) return;
  __global const uchar* row = pixels + (long)y * width;
  const int end = min(width, x0 + 64);
  ulong word = 0;
  for (int x = x0; x < end; ++x) word |= (ulong)(row[x] != 0) << (x - x0);
  packed[(long)(y + 1) * stride + 1 + i] = word;
}

// One work-item per (x, row): 0 or 255.
__kernel void zs_unpack(__global const ulong* packed, const int width, const int height, const int stride,
                        __global uchar* pixels) {
  const int x = get_global_id(0);
  const int y = get_global_id(1);
  if (x >= width || y >= height) return;
  const ulong word = packed[(long)(y + 1) * stride + 1 + x / 64];
  pixels[(long)y * width + x] = ((word >> (x % 64)) & 1) ? 255 : 0;
}

// A bit-sliced count of p[0..7] saturating at two.
void count_to_two(const ulong* p, ulong* at_least_one, ulong* at_least_two) {
  ulong one = p[0];
  ulong two = 0;
  for (int k = 1; k < 8; ++k) {
    two |= one & p[k];
    one |= p[k];
  }
  *at_least_one = one;
  *at_least_two = two;
}

// The pixels of the word at `i` that the sub-iteration deletes (conditions of kernels/.../zhang_suen.hpp).
ulong deletable(__global const ulong* above, __global const ulong* row, __global const ulong* below, int i,
                int second_subiteration) {
  const ulong a = above[i], c = row[i], b = below[i];
  ulong p[8];  // P2 … P9: north, then clockwise; bit b of a word is pixel 64 i + b
  p[0] = a;
  p[1] = (a >> 1) | (above[i + 1] << 63);
  p[2] = (c >> 1) | (row[i + 1] << 63);
  p[3] = (b >> 1) | (below[i + 1] << 63);
  p[4] = b;
  p[5] = (b << 1) | (below[i - 1] >> 63);
  p[6] = (c << 1) | (row[i - 1] >> 63);
  p[7] = (a << 1) | (above[i - 1] >> 63);
  ulong background[8];
  ulong rises[8];  // 0→1 from P_k to P_(k+1) in the circular sequence P2 … P9, P2
  for (int k = 0; k < 8; ++k) background[k] = ~p[k];
  for (int k = 0; k < 8; ++k) rises[k] = background[k] & p[(k + 1) % 8];
  ulong any_set, two_set, any_clear, two_clear, any_rise, two_rises;
  count_to_two(p, &any_set, &two_set);
  count_to_two(background, &any_clear, &two_clear);
  count_to_two(rises, &any_rise, &two_rises);
  const ulong n = p[0], e = p[2], s = p[4], w = p[6];
  const ulong protected_pixels = second_subiteration ? (n & w & (e | s)) : (e & s & (n | w));
  return c & two_set & two_clear & any_rise & ~two_rises & ~protected_pixels;
}

// One sub-iteration, one work-item per row. A row is evaluated only if it or a neighbouring row changed in
// one of the two previous sub-iterations (otherwise the same kind of sub-iteration, two steps ago, already
// found nothing to delete there); an unevaluated row is the same in `state` and `next`.
__kernel void zs_subiteration(__global const ulong* state, __global ulong* next, const int words,
                              const int rows, const int stride, __global const uchar* last,
                              __global const uchar* before_last, __global uchar* now,
                              const int second_subiteration, __global int* any_deleted,
                              const int flag) {
  const int y = get_global_id(0);
  if (y >= rows) return;
  int dirty = 0;
  for (int r = max(0, y - 1); r <= min(rows - 1, y + 1); ++r) dirty |= last[r] | before_last[r];
  if (!dirty) {
    now[y] = 0;
    return;
  }
  const long offset = (long)(y + 1) * stride + 1;
  __global const ulong* row = state + offset;
  __global ulong* out = next + offset;
  ulong deleted_any = 0;
  for (int i = 0; i < words; ++i) {
    const ulong deleted = deletable(row - stride, row, row + stride, i, second_subiteration);
    out[i] = row[i] & ~deleted;
    deleted_any |= deleted;
  }
  now[y] = deleted_any != 0;
  if (deleted_any != 0) atomic_or(any_deleted + flag, 1);
}
