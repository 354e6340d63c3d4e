// Device buffers from and to host memory: the byte-level steps of opencl_image_transfer.hpp.
#include "opencl_image_transfer.hpp"

namespace weft::opencl {

cl::Buffer upload_bytes(const void* data, std::size_t bytes, cl_mem_flags access) {
  const cl::Context& context = Runtime::instance().context();
  if (bytes == 0) return cl::Buffer(context, access, 1);
  // The device only reads the host copy: CL_MEM_COPY_HOST_PTR never writes through the pointer.
  return cl::Buffer(context, access | CL_MEM_COPY_HOST_PTR, bytes, const_cast<void*>(data));
}

cl::Buffer device_bytes(std::size_t bytes, cl_mem_flags access) {
  return cl::Buffer(Runtime::instance().context(), access, bytes);
}

cl::Buffer host_memory_bytes(void* data, std::size_t bytes, cl_mem_flags access) {
  return cl::Buffer(Runtime::instance().context(), access | CL_MEM_USE_HOST_PTR, bytes, data);
}

void download_bytes(const cl::Buffer& buffer, void* data, std::size_t bytes) {
  const cl::CommandQueue& queue = Runtime::instance().queue();
  const bool in_place =
      (buffer.getInfo<CL_MEM_FLAGS>() & CL_MEM_USE_HOST_PTR) != 0 && buffer.getInfo<CL_MEM_HOST_PTR>() == data;
  if (!in_place) {
    queue.enqueueReadBuffer(buffer, CL_TRUE, 0, bytes, data);
    return;
  }
  // Mapping a CL_MEM_USE_HOST_PTR buffer makes the device's writes visible in the host memory itself.
  void* mapped = queue.enqueueMapBuffer(buffer, CL_TRUE, CL_MAP_READ, 0, bytes);
  queue.enqueueUnmapMemObject(buffer, mapped);
  queue.finish();
}

}  // namespace weft::opencl
