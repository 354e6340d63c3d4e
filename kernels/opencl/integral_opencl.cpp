// Host side of the OpenCL integral image: upload the input, run the row and column kernels, download.
#include "integral_opencl.hpp"

#include <cstdint>
#include <string>
#include <type_traits>

#include "opencl_image_transfer.hpp"
#include "opencl_runtime.hpp"
#include "weft/core/error.hpp"
#include "weft/core/integral_types.hpp"

namespace weft::opencl {
namespace {

template <class T>
constexpr const char* cl_type_name() {
  if constexpr (std::is_same_v<T, float>) return "float";
  if constexpr (std::is_same_v<T, double>) return "double";
  if constexpr (std::is_same_v<T, std::uint8_t>) return "uchar";
  if constexpr (std::is_same_v<T, std::uint32_t>) return "uint";
  if constexpr (std::is_same_v<T, std::int32_t>) return "int";
  if constexpr (std::is_same_v<T, std::int64_t>) return "long";
}

}  // namespace

bool integral_supported(std::string& why) {
  if (!Runtime::usable(why)) return false;
  if (!Runtime::instance().has_fp64()) {
    why = "the OpenCL device has no cl_khr_fp64, needed for double sums";
    return false;
  }
  return true;
}

template <class In, class Sum>
void integral(ConstImageView<In> src, ImageView<Sum> table) {
  Runtime& rt = Runtime::instance();
  constexpr bool sum_is_double = std::is_same_v<Sum, double>;
  require(!sum_is_double || rt.has_fp64(), ErrorCode::backend_unavailable,
          "the OpenCL device has no cl_khr_fp64, needed for double sums");

  std::string options = std::string("-D IN_T=") + cl_type_name<In>() + " -D SUM_T=" + cl_type_name<Sum>();
  if (sum_is_double) options += " -D SUM_IS_DOUBLE";
  const cl::Program& program = rt.program("integral", options);

  try {
    cl::Buffer src_buffer = upload(src);
    cl::Buffer table_buffer = image_buffer(table, CL_MEM_READ_WRITE);

    cl::Kernel rows(program, "integral_rows");
    set_args(rows, src_buffer, src.width, src.height, table_buffer);
    rt.queue().enqueueNDRangeKernel(rows, cl::NullRange, cl::NDRange(src.height, src.planes));

    cl::Kernel columns(program, "integral_columns");
    set_args(columns, table_buffer, src.width, src.height);
    rt.queue().enqueueNDRangeKernel(columns, cl::NullRange, cl::NDRange(src.width + 1, src.planes));

    download(table_buffer, table);
  } catch (const cl::Error& e) {
    rethrow_as_weft_error(e, "running OpenCL kernels integral_rows/integral_columns [" + options + "]");
  }
}

#define WEFT_INSTANTIATE(In, Sum) template void integral<In, Sum>(ConstImageView<In>, ImageView<Sum>);
WEFT_INTEGRAL_TYPE_PAIRS(WEFT_INSTANTIATE)
#undef WEFT_INSTANTIATE

}  // namespace weft::opencl
