// Reference integral image: row prefix sums left to right, then accumulated down the columns top to bottom.
// This order of additions is the spec (kernels/include/weft/kernels/integral.hpp); the fast backends keep it.
#include "weft/reference/integral.hpp"

#include "weft/core/integral_types.hpp"

namespace weft::reference {

template <class In, class Sum>
void integral(ConstImageView<In> src, ImageView<Sum> table) {
  for (int p = 0; p < src.planes; ++p) {
    Sum* top = table.row(0, p);
    for (int x = 0; x <= src.width; ++x) top[x] = Sum{0};

    for (int y = 0; y < src.height; ++y) {
      const In* in = src.row(y, p);
      const Sum* above = table.row(y, p);
      Sum* out = table.row(y + 1, p);
      out[0] = Sum{0};
      Sum row_prefix{0};
      for (int x = 0; x < src.width; ++x) {
        row_prefix += static_cast<Sum>(in[x]);
        out[x + 1] = above[x + 1] + row_prefix;
      }
    }
  }
}

#define WEFT_INSTANTIATE(In, Sum) template void integral<In, Sum>(ConstImageView<In>, ImageView<Sum>);
WEFT_INTEGRAL_TYPE_PAIRS(WEFT_INSTANTIATE)
#undef WEFT_INSTANTIATE

}  // namespace weft::reference
