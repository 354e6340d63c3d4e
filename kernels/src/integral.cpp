// Integral images, dispatched: validate once, refuse what would overflow, then run the chosen backend.
#include "weft/kernels/integral.hpp"

#include <cmath>
#include <limits>
#include <type_traits>

#include "../opencl/integral_opencl.hpp"
#include "../simd/integral_simd.hpp"
#include "weft/core/error.hpp"
#include "weft/kernels/registry.hpp"
#include "weft/reference/integral.hpp"

namespace weft::integral {
namespace {

template <class In, class Sum>
void validate_sizes(ConstImageView<In> src, ImageView<Sum> table) {
  require(!src.empty(), ErrorCode::invalid_argument,
          "integral image of an empty " + describe_size(src) + " input");
  require(src.row_stride >= src.width && src.plane_stride >= src.row_stride * src.height,
          ErrorCode::invalid_argument, "input view strides overlap its rows or planes");
  require(!table.empty() && table.width == src.width + 1 && table.height == src.height + 1 &&
              table.planes == src.planes,
          ErrorCode::size_mismatch,
          "integral table is " + describe_size(table) + " but a " + describe_size(src) + " input needs " +
              std::to_string(src.width + 1) + "x" + std::to_string(src.height + 1) + "x" +
              std::to_string(src.planes));
  require(table.row_stride >= table.width && table.plane_stride >= table.row_stride * table.height,
          ErrorCode::invalid_argument, "table view strides overlap its rows or planes");
}

// Float input must be finite: NaN or infinity would silently spread to every sum after it.
void validate_values(ConstImageView<float> src) {
  for (int p = 0; p < src.planes; ++p) {
    for (int y = 0; y < src.height; ++y) {
      const float* row = src.row(y, p);
      bool finite = true;
      for (int x = 0; x < src.width; ++x) finite &= std::isfinite(row[x]);
      if (finite) continue;
      for (int x = 0; x < src.width; ++x) {
        require(std::isfinite(row[x]), ErrorCode::invalid_argument,
                "integral image input has a non-finite value at x=" + std::to_string(x) + ", y=" +
                    std::to_string(y) + ", plane " + std::to_string(p) + " (mask missing data first)");
      }
    }
  }
}
template <class In>
void validate_values(ConstImageView<In>) {}

// Inputs are non-negative, so a plane's largest table entry is its total: refuse the call if a total does
// not fit the sum type. The bound width·height·max(In) settles most cases without reading any pixel.
template <class In, class Sum>
void check_overflow(ConstImageView<In> src) {
  if constexpr (std::is_integral_v<Sum>) {
    const auto limit = static_cast<std::uint64_t>(std::numeric_limits<Sum>::max());
    std::uint64_t bound = 0;
    const bool bound_fits =
        !__builtin_mul_overflow(static_cast<std::uint64_t>(src.pixel_count()),
                                static_cast<std::uint64_t>(std::numeric_limits<In>::max()), &bound);
    if (bound_fits && bound <= limit) return;
    for (int p = 0; p < src.planes; ++p) {
      std::uint64_t total = 0;
      bool wrapped = false;
      for (int y = 0; y < src.height; ++y) {
        const In* row = src.row(y, p);
        for (int x = 0; x < src.width; ++x) wrapped |= __builtin_add_overflow(total, row[x], &total);
      }
      require(!wrapped && total <= limit, ErrorCode::overflow,
              "plane " + std::to_string(p) + " of a " + describe_size(src) + " input sums to more than the " +
                  std::to_string(sizeof(Sum) * 8) + "-bit integral table can hold; ask for wider sums");
    }
  }
}

template <class In, class Sum>
void dispatch(ConstImageView<In> src, ImageView<Sum> table, const ExecutionContext& ctx) {
  validate_sizes(src, table);
  validate_values(src);
  check_overflow<In, Sum>(src);
  switch (select_backend(HotPath::integral, ctx)) {
    case Backend::reference: return reference::integral(src, table);
    case Backend::simd: return simd::integral(src, table, resolved_threads(ctx));
    case Backend::opencl: return opencl::integral(src, table);
  }
}

}  // namespace

#define WEFT_DEFINE(In, Sum)                                                              \
  void compute(ConstImageView<In> src, ImageView<Sum> table, const ExecutionContext& ctx) { \
    dispatch(src, table, ctx);                                                            \
  }
WEFT_INTEGRAL_TYPE_PAIRS(WEFT_DEFINE)
#undef WEFT_DEFINE

}  // namespace weft::integral
