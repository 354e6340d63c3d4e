// Host side of the OpenCL normal-based edge detection: upload the k frames, run the four per-pixel kernels
// back to back on device buffers, read the edge image.
#include "normal_edges_opencl.hpp"

#include "opencl_image_transfer.hpp"
#include "opencl_runtime.hpp"
#include "weft/core/error.hpp"

namespace weft::opencl {
namespace {

// A fixed work-group shape, the global size rounded up to it (the kernels skip the excess): POCL compiles a
// kernel once per work-group size, so a size left to the runtime would mean a compilation per image size.
constexpr int group_width = 32;
constexpr int group_height = 4;

// Runs kernel `name` of `program` over the width × height pixels with `args`, in order.
template <class... Args>
void run(const cl::Program& program, const char* name, int width, int height, const Args&... args) {
  cl::Kernel kernel(program, name);
  set_args(kernel, args...);
  Runtime::instance().queue().enqueueNDRangeKernel(
      kernel, cl::NullRange, cl::NDRange(round_up(width, group_width), round_up(height, group_height)),
      cl::NDRange(group_width, group_height));
}

}  // namespace

bool normal_edges_supported(std::string& why) { return Runtime::usable(why); }

void normal_edges(ConstImageView<float> frames, const float (&camera)[4], int spatial_radius, float threshold,
                  ImageView<std::uint8_t> edges) {
  Runtime& rt = Runtime::instance();
  const cl::Program& program = rt.program("normal_edges", "-cl-fp32-correctly-rounded-divide-sqrt");
  const int width = frames.width, height = frames.height;
  const std::size_t plane_bytes = sizeof(float) * frames.pixel_count();
  try {
    const cl::Context& c = rt.context();
    cl::Buffer frame_buffer = upload(frames);
    cl::Buffer t(c, CL_MEM_READ_WRITE, plane_bytes), s(c, CL_MEM_READ_WRITE, plane_bytes);
    cl::Buffer nx(c, CL_MEM_READ_WRITE, plane_bytes), ny(c, CL_MEM_READ_WRITE, plane_bytes),
        nz(c, CL_MEM_READ_WRITE, plane_bytes);
    cl::Buffer edge_buffer = image_buffer(edges, CL_MEM_WRITE_ONLY);

    run(program, "ne_temporal", width, height, frame_buffer, width, height, frames.planes, t);
    run(program, "ne_spatial", width, height, t, width, height, spatial_radius, s);
    const cl_float4 intrinsics{{camera[0], camera[1], camera[2], camera[3]}};
    run(program, "ne_normals", width, height, s, width, height, intrinsics, nx, ny, nz);
    run(program, "ne_edges", width, height, nx, ny, nz, width, height, threshold, edge_buffer);
    download(edge_buffer, edges);
  } catch (const cl::Error& e) {
    rethrow_as_weft_error(e, "running OpenCL normal-based edge detection");
  }
}

}  // namespace weft::opencl
