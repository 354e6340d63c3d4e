// opencl backend of Active Random Forest traversal.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "weft/core/arf_forest.hpp"
#include "weft/core/image.hpp"
#include "weft/reference/arf.hpp"

namespace weft::opencl {

// Sizes are checked by the dispatcher (the function of weft/kernels/arf.hpp).
void arf_traverse_dense(const arf::Forest& forest, ConstImageView<float> view, ImageView<std::int32_t> leaves);
void arf_traverse_views(const arf::Forest& forest, std::span<const reference::ArfView> views,
                        std::span<std::int32_t> reached);

// Whether this device can run the traversal kernels (any OpenCL 1.2 device can).
bool arf_supported(std::string& why);

}  // namespace weft::opencl
