// Integral images, dispatched: validate once, refuse what would overflow, then run the chosen backend.
#include "weft/kernels/integral.hpp"

#include <cmath>
#include <limits>
#include <type_traits>

#include "../opencl/integral_opencl.hpp"
#include "../simd/integral_simd.hpp"
#include "weft/core/error.hpp"
#include "weft/core/trace.hpp"
#include "weft/kernels/registry.hpp"
#include "weft/reference/integral.hpp"

namespace weft::integral {
namespace {

template <class In, class Sum>
void validate_sizes(ConstImageView<In> src, ImageView<Sum> table) {
  require(!src.empty(), ErrorCode::invalid_argument, "integral image of an empty " + describe_size(src) + " input");
  require(src.row_stride >= src.width && src.plane_stride >= src.row_stride * src.height, ErrorCode::invalid_argument,
          "input view strides overlap its rows or planes");
  require(
      !table.empty() && table.width == src.width + 1 && table.height == src.height + 1 && table.planes == src.planes,
      ErrorCode::size_mismatch,
      "integral table is " + describe_size(table) + " but a " + describe_size(src) + " input needs " +
          std::to_string(src.width + 1) + "x" + std::to_string(src.height + 1) + "x" + std::to_string(src.planes));
  require(table.row_stride >= table.width && table.plane_stride >= table.row_stride * table.height,
          ErrorCode::invalid_argument, "table view strides overlap its rows or planes");
}

// Float input must be finite: NaN or infinity would silently spread to every sum after it. Checked after
// the sums, from each plane's total: finite floats summed in double cannot overflow (2^62 · FLT_MAX is far
// below DBL_MAX), so the total is finite exactly when every input is, and only a failing plane is scanned
// to name the offending pixel. (A refused table's contents are unspecified.)
void require_finite_input(ConstImageView<float> src, ConstImageView<double> table) {
  for (int p = 0; p < src.planes; ++p) {
    if (std::isfinite(table.at(src.width, src.height, p))) continue;
    for (int y = 0; y < src.height; ++y) {
      for (int x = 0; x < src.width; ++x) {
        require(std::isfinite(src.at(x, y, p)), ErrorCode::invalid_argument,
                "integral image input has a non-finite value at x=" + std::to_string(x) + ", y=" + std::to_string(y) +
                    ", plane " + std::to_string(p) + " (mask missing data first)");
      }
    }
  }
}
template <class In, class Sum>
void require_finite_input(ConstImageView<In>, ConstImageView<Sum>) {}

// Inputs are non-negative, so a plane's largest table entry is its total: refuse the call if a total does
// not fit the sum type. The bound width·height·max(In) settles most cases without reading any pixel.
template <class In, class Sum>
void check_overflow(ConstImageView<In> src) {
  if constexpr (std::is_integral_v<Sum>) {
    const auto limit = static_cast<std::uint64_t>(std::numeric_limits<Sum>::max());
    std::uint64_t bound = 0;
    const bool bound_fits = !__builtin_mul_overflow(static_cast<std::uint64_t>(src.pixel_count()),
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
  check_overflow<In, Sum>(src);
  const Backend backend = select_backend(HotPath::integral, ctx);
  const trace::Scope scope("integral", "kernel", to_string(backend));
  switch (backend) {
    case Backend::reference: reference::integral(src, table); break;
    case Backend::simd: simd::integral(src, table, resolved_threads(ctx)); break;
    case Backend::opencl: opencl::integral(src, table); break;
  }
  require_finite_input(src, ConstImageView<Sum>(table));
}

}  // namespace

#define WEFT_DEFINE(In, Sum) \
  void compute(ConstImageView<In> src, ImageView<Sum> table, const ExecutionContext& ctx) { dispatch(src, table, ctx); }
WEFT_INTEGRAL_TYPE_PAIRS(WEFT_DEFINE)
#undef WEFT_DEFINE

}  // namespace weft::integral
