// Host side of the OpenCL correspondence step. The field planes are handed to the device in place
// (CL_MEM_USE_HOST_PTR): on POCL's CPU device that is the host memory itself, so a 128³ field (25 MB of
// closest points) is not copied on every ICP iteration.
#include "icp_opencl.hpp"

#include "opencl_image_transfer.hpp"
#include "opencl_runtime.hpp"
#include "weft/core/error.hpp"

namespace weft::opencl {
namespace {

// Correctly rounded √ makes the distances those of the reference (OpenCL 1.2 otherwise allows 3 ulp).
const cl::Program& icp_program() {
  return Runtime::instance().program("icp", "-cl-fp32-correctly-rounded-divide-sqrt");
}

constexpr int group_size = 64;

cl::Buffer read_only(const float* data, std::size_t count) {
  // The kernel never writes the source or the field, so sharing their memory is safe.
  return host_memory_bytes(const_cast<float*>(data), count * sizeof(float), CL_MEM_READ_ONLY);
}

}  // namespace

bool icp_supported(std::string& why) { return Runtime::usable(why); }

void icp_correspond(const DistanceField& field, const std::vector<Eigen::Vector3f>& source,
                    const RigidTransform& transform, std::int32_t* grid_point, Eigen::Vector3f* closest,
                    float* distance_m) {
  Runtime& rt = Runtime::instance();
  const GridSpec& g = field.grid;
  const std::size_t n = source.size();
  cl_float rt_values[12];
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) rt_values[3 * row + col] = transform.rotation(row, col);
    rt_values[9 + row] = transform.translation[row];
  }
  try {
    cl::Kernel kernel(icp_program(), "icp_correspond");
    cl::Buffer source_buffer = read_only(source.front().data(), 3 * n);
    cl::Buffer x = read_only(field.closest_x.data(), g.point_count());
    cl::Buffer y = read_only(field.closest_y.data(), g.point_count());
    cl::Buffer z = read_only(field.closest_z.data(), g.point_count());
    cl::Buffer transform_buffer = upload_bytes(rt_values, sizeof(rt_values), CL_MEM_READ_ONLY);
    cl::Buffer grid_buffer(rt.context(), CL_MEM_WRITE_ONLY, n * sizeof(cl_int));
    cl::Buffer closest_buffer(rt.context(), CL_MEM_WRITE_ONLY, 3 * n * sizeof(cl_float));
    cl::Buffer distance_buffer(rt.context(), CL_MEM_WRITE_ONLY, n * sizeof(cl_float));
    set_args(kernel, source_buffer, static_cast<cl_int>(n), x, y, z, g.origin[0], g.origin[1], g.origin[2], g.spacing_m,
             g.inverse_spacing, g.min_normal_squared(), g.nx, g.ny, g.nz, transform_buffer, grid_buffer, closest_buffer,
             distance_buffer);
    const std::size_t global = (n + group_size - 1) / group_size * group_size;
    rt.queue().enqueueNDRangeKernel(kernel, cl::NullRange, cl::NDRange(global), cl::NDRange(group_size));
    rt.queue().enqueueReadBuffer(grid_buffer, CL_FALSE, 0, n * sizeof(cl_int), grid_point);
    rt.queue().enqueueReadBuffer(closest_buffer, CL_FALSE, 0, 3 * n * sizeof(cl_float), closest->data());
    rt.queue().enqueueReadBuffer(distance_buffer, CL_TRUE, 0, n * sizeof(cl_float), distance_m);
  } catch (const cl::Error& e) {
    rethrow_as_weft_error(e, "running OpenCL ICP correspondences");
  }
}

}  // namespace weft::opencl
