// Whether this machine's OpenCL device can run each hot path, one query per hot path of hot_paths.def, so the
// registry reaches them all through the list. Each is documented in, and defined by, <name>_opencl.{hpp,cpp}.
#pragma once

#include <string>

namespace weft::opencl {

#define WEFT_HOT_PATH(name, strict_fp) bool name##_supported(std::string& why);
#include "weft/kernels/hot_paths.def"
#undef WEFT_HOT_PATH

}  // namespace weft::opencl
