// Integral images in OpenCL C 1.2. IN_T and SUM_T are set at build time (-D IN_T=uchar -D SUM_T=int ...).
// The two kernels perform the reference's additions in its order: row prefixes left to right, then the
// column accumulation top to bottom; so the result is bit-identical to weft::reference::integral.
#ifdef SUM_IS_DOUBLE
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
#endif

// One work-item per (row, plane): table row y+1 = prefix sums of source row y, column 0 = 0.
__kernel void integral_rows(__global const IN_T* src, const int width, const int height,
                            __global SUM_T* table) {
  const int y = get_global_id(0);
  const int plane = get_global_id(1);
  if (y >= height) return;
  const long table_width = width + 1;
  __global const IN_T* in = src + ((long)plane * height + y) * width;
  __global SUM_T* out = table + ((long)plane * (height + 1) + y + 1) * table_width;
  SUM_T prefix = 0;
  out[0] = 0;
  for (int x = 0; x < width; ++x) {
    prefix += (SUM_T)in[x];
    out[x + 1] = prefix;
  }
}

// One work-item per (table column, plane): row 0 = 0, then each row adds the one above it.
__kernel void integral_columns(__global SUM_T* table, const int width, const int height) {
  const int x = get_global_id(0);
  const int plane = get_global_id(1);
  if (x > width) return;
  const long table_width = width + 1;
  __global SUM_T* column = table + (long)plane * (height + 1) * table_width + x;
  column[0] = 0;
  for (int y = 1; y <= height; ++y) {
    column[y * table_width] = column[(y - 1) * table_width] + column[y * table_width];
  }
}
