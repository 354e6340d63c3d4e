// Integral images (summed-area tables): the first hot path, and the building block of normals and FINDDD.
//
// For an input of W×H pixels and P planes the table is (W+1)×(H+1)×P, with row 0 and column 0 zero and
//   table(x+1, y+1) = Σ_{i ≤ x, j ≤ y} src(i, j)
// — the layout of cv::integral, so a region sum needs no border test. The sum is defined by its order of
// operations, which every backend follows exactly: first the prefix sum of each row from left to right,
// then those row prefixes accumulated down each column from top to bottom. Because every backend performs
// the same additions in the same order, results are bit-identical across backends and thread counts, for
// floating-point sums as well as integer ones.
#pragma once

#include <cstdint>
#include <type_traits>

#include "weft/core/image.hpp"
#include "weft/core/integral_types.hpp"
#include "weft/kernels/backend.hpp"

namespace weft::integral {

// Input and sum types: WEFT_INTEGRAL_TYPE_PAIRS. Integer sums never wrap: a table whose largest entry would
// not fit its type is refused with weft::Error(overflow) before anything is written. Float input must be
// finite (weft::Error names the first NaN or infinity): a NaN hole would silently poison every sum below
// and to the right of it.
#define WEFT_DECLARE_INTEGRAL(In, Sum) \
  void compute(ConstImageView<In> src, ImageView<Sum> table, const ExecutionContext& ctx = {});
WEFT_INTEGRAL_TYPE_PAIRS(WEFT_DECLARE_INTEGRAL)
#undef WEFT_DECLARE_INTEGRAL

// Allocates the table and computes it (src may be a view of const or mutable pixels).
template <class Sum, class In>
Image<Sum> compute(ImageView<In> src, const ExecutionContext& ctx = {}) {
  Image<Sum> table(src.width + 1, src.height + 1, src.planes);
  compute(ConstImageView<std::remove_const_t<In>>(src), table.view(), ctx);
  return table;
}

// Sum of the pixels x0 ≤ x < x1, y0 ≤ y < y1 of one plane, from four table entries (the corners).
template <class Sum>
Sum box_sum(ConstImageView<Sum> table, int x0, int y0, int x1, int y1, int plane = 0) {
  require(0 <= x0 && x0 <= x1 && x1 < table.width && 0 <= y0 && y0 <= y1 && y1 < table.height && 0 <= plane &&
              plane < table.planes,
          ErrorCode::invalid_argument,
          "box [" + std::to_string(x0) + "," + std::to_string(x1) + ")x[" + std::to_string(y0) + "," +
              std::to_string(y1) + ") lies outside the " + describe_size(table) + " integral table");
  return table.at(x1, y1, plane) - table.at(x0, y1, plane) - table.at(x1, y0, plane) + table.at(x0, y0, plane);
}

}  // namespace weft::integral
