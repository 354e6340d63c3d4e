// OpenCL C sources embedded in the binary at build time (cmake/EmbedOpenCL.cmake writes the definition).
#pragma once

#include <string_view>

namespace weft::opencl {

// The text of kernels/opencl/<name>.cl; throws weft::Error for an unknown name.
std::string_view embedded_source(std::string_view name);

}  // namespace weft::opencl
