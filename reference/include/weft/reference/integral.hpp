// Scalar reference of integral images: the specification the fast backends are checked against.
#pragma once

#include "weft/core/image.hpp"

namespace weft::reference {

// table must be (W+1)×(H+1)×P for a W×H×P src; sizes and overflow are checked by the dispatcher.
template <class In, class Sum>
void integral(ConstImageView<In> src, ImageView<Sum> table);

}  // namespace weft::reference
