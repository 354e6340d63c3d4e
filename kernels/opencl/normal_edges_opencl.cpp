// Host side of the OpenCL normal-based edge detection: upload the k frames, run the four per-pixel kernels
// back to back on device buffers, read the edge image.
#include "normal_edges_opencl.hpp"

#include <algorithm>
#include <vector>

#include "opencl_runtime.hpp"
#include "weft/core/error.hpp"

namespace weft::opencl {
namespace {

// A fixed work-group shape, the global size rounded up to it (the kernels skip the excess): POCL compiles a
// kernel once per work-group size, so a size left to the runtime would mean a compilation per image size.
constexpr int group_width = 32;
constexpr int group_height = 4;

std::size_t round_up(int n, int multiple) {
  return static_cast<std::size_t>((n + multiple - 1) / multiple) * static_cast<std::size_t>(multiple);
}

std::vector<float> packed_frames(ConstImageView<float> frames) {
  std::vector<float> packed(frames.pixel_count() * static_cast<std::size_t>(frames.planes));
  float* out = packed.data();
  for (int i = 0; i < frames.planes; ++i)
    for (int y = 0; y < frames.height; ++y, out += frames.width) std::copy_n(frames.row(y, i), frames.width, out);
  return packed;
}

void run(cl::Kernel& kernel, int width, int height) {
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
  std::vector<float> input = packed_frames(frames);
  std::vector<std::uint8_t> output(frames.pixel_count());
  try {
    const cl::Context& c = rt.context();
    cl::Buffer frame_buffer(c, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, sizeof(float) * input.size(), input.data());
    cl::Buffer t(c, CL_MEM_READ_WRITE, plane_bytes), s(c, CL_MEM_READ_WRITE, plane_bytes);
    cl::Buffer nx(c, CL_MEM_READ_WRITE, plane_bytes), ny(c, CL_MEM_READ_WRITE, plane_bytes),
        nz(c, CL_MEM_READ_WRITE, plane_bytes);
    cl::Buffer edge_buffer(c, CL_MEM_WRITE_ONLY, output.size());

    cl::Kernel temporal(program, "ne_temporal");
    temporal.setArg(0, frame_buffer);
    temporal.setArg(1, width);
    temporal.setArg(2, height);
    temporal.setArg(3, frames.planes);
    temporal.setArg(4, t);
    run(temporal, width, height);

    cl::Kernel spatial(program, "ne_spatial");
    spatial.setArg(0, t);
    spatial.setArg(1, width);
    spatial.setArg(2, height);
    spatial.setArg(3, spatial_radius);
    spatial.setArg(4, s);
    run(spatial, width, height);

    cl::Kernel normals(program, "ne_normals");
    normals.setArg(0, s);
    normals.setArg(1, width);
    normals.setArg(2, height);
    normals.setArg(3, cl_float4{{camera[0], camera[1], camera[2], camera[3]}});
    normals.setArg(4, nx);
    normals.setArg(5, ny);
    normals.setArg(6, nz);
    run(normals, width, height);

    cl::Kernel edge_kernel(program, "ne_edges");
    edge_kernel.setArg(0, nx);
    edge_kernel.setArg(1, ny);
    edge_kernel.setArg(2, nz);
    edge_kernel.setArg(3, width);
    edge_kernel.setArg(4, height);
    edge_kernel.setArg(5, threshold);
    edge_kernel.setArg(6, edge_buffer);
    run(edge_kernel, width, height);
    rt.queue().enqueueReadBuffer(edge_buffer, CL_TRUE, 0, output.size(), output.data());
  } catch (const cl::Error& e) {
    rethrow_as_weft_error(e, "running OpenCL normal-based edge detection");
  }
  for (int y = 0; y < height; ++y)
    std::copy_n(output.data() + static_cast<std::size_t>(y) * width, width, edges.row(y));
}

}  // namespace weft::opencl
