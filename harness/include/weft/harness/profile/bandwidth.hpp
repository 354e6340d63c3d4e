// This machine's memory bandwidth, measured as STREAM does (McCalpin's copy and triad kernels), for
// `weft profile --bandwidth` and the "share of bandwidth" of a profiled hot path.
#pragma once

#include <cstddef>

namespace weft::harness {

struct Bandwidth {
  double copy_gb_s = 0;   // c[i] = a[i]: 16 bytes per element (one read, one write)
  double triad_gb_s = 0;  // a[i] = b[i] + s·c[i]: 24 bytes per element
  std::size_t array_bytes = 0;
  int threads = 0;
};

// Best of `passes` over arrays of doubles four times the last-level cache (64–128 MiB each, so the data
// streams from DRAM), split over `threads` (0: every core). Bytes are counted as STREAM counts them,
// without the write-allocate reads, so a cache-resident kernel can exceed 100 % of this figure.
Bandwidth measure_bandwidth(int threads = 0, int passes = 5);

}  // namespace weft::harness
