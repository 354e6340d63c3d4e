// Host side of the OpenCL normals: window sides and planes on the device, the planes' integral tables by the
// OpenCL integral image, then one work-item per pixel for the normal.
#include "normals_opencl.hpp"

#include "../src/normals_frame.hpp"
#include "integral_opencl.hpp"
#include "opencl_image_transfer.hpp"
#include "opencl_runtime.hpp"
#include "weft/core/error.hpp"

namespace weft::opencl {
namespace {

constexpr const char* fp64_missing = "the OpenCL device has no cl_khr_fp64, needed for the normals' double sums";

// Steps 1–3 on the device: the window side of every pixel.
cl::Buffer window_sides(const Runtime& rt, const cl::Program& program, const OrganizedCloud& cloud,
                        const normals::NormalParams& params, const cl::Buffer& z) {
  const int w = cloud.width();
  const int h = cloud.height();
  cl::Buffer row_distance(rt.context(), CL_MEM_READ_WRITE, cloud.size() * sizeof(int));
  cl::Buffer sides(rt.context(), CL_MEM_READ_WRITE, cloud.size() * sizeof(int));
  cl::Kernel edges(program, "normal_row_edges");
  set_args(edges, z, w, h, params.max_depth_change_factor, row_distance);
  rt.queue().enqueueNDRangeKernel(edges, cl::NullRange, cl::NDRange(h));
  cl::Kernel side(program, "normal_sides");
  set_args(side, z, row_distance, w, h, normals::largest_cap_side(cloud, params) + 1, params.normal_smoothing_size,
           params.depth_dependent_smoothing ? 1 : 0, params.method == normals::Method::average_3d_gradient ? 1 : 0,
           sides);
  rt.queue().enqueueNDRangeKernel(side, cl::NullRange, cl::NDRange(w, h));
  return sides;
}

// The float planes of the method (15 for covariance, 6 for the gradient), read back for the integral.
Image<float> planes(const Runtime& rt, const cl::Program& program, const OrganizedCloud& cloud, bool covariance,
                    const cl::Buffer& x, const cl::Buffer& y, const cl::Buffer& z) {
  const int w = cloud.width();
  const int h = cloud.height();
  Image<float> result(w, h, covariance ? normals::covariance_planes : 6);
  cl::Buffer buffer = image_buffer(result.view(), CL_MEM_WRITE_ONLY);
  cl::Kernel kernel(program, covariance ? "normal_covariance_planes" : "normal_gradient_planes");
  if (covariance) {
    const normals::PlaneFrame frame = normals::plane_frame(cloud, 0, h);
    set_args(kernel, x, y, z, w, h, frame.reference[0], frame.reference[1], frame.reference[2], frame.scale, buffer);
  } else {
    set_args(kernel, x, y, z, w, h, buffer);
  }
  rt.queue().enqueueNDRangeKernel(kernel, cl::NullRange, cl::NDRange(w, h));
  download(buffer, result.view());
  return result;
}

}  // namespace

bool normals_supported(std::string& why) {
  if (!Runtime::usable(why)) return false;
  if (!Runtime::instance().has_fp64()) {
    why = fp64_missing;
    return false;
  }
  return true;
}

void normals(const OrganizedCloud& cloud, const normals::NormalParams& params, ImageView<float> out) {
  Runtime& rt = Runtime::instance();
  require(rt.has_fp64(), ErrorCode::backend_unavailable, fp64_missing);
  const cl::Program& program = rt.program("normals", "");
  const bool covariance = params.method == normals::Method::covariance;
  const int w = cloud.width();
  const int h = cloud.height();
  try {
    const cl::Buffer x = upload(cloud.x.view());
    const cl::Buffer y = upload(cloud.y.view());
    const cl::Buffer z = upload(cloud.z.view());
    const cl::Buffer sides = window_sides(rt, program, cloud, params, z);
    const Image<float> plane_images = planes(rt, program, cloud, covariance, x, y, z);
    Image<double> tables(w + 1, h + 1, plane_images.planes());
    integral(plane_images.view(), tables.view());
    cl::Buffer table_buffer = upload(tables.view());
    cl::Buffer out_buffer = image_buffer(out, CL_MEM_WRITE_ONLY);
    cl::Kernel estimate(program, "normal_estimate");
    set_args(estimate, table_buffer, sides, x, y, z, w, h, covariance ? 1 : 0, out_buffer);
    rt.queue().enqueueNDRangeKernel(estimate, cl::NullRange, cl::NDRange(w, h));
    download(out_buffer, out);
  } catch (const cl::Error& e) {
    rethrow_as_weft_error(e, "running the OpenCL normals kernels");
  }
}

}  // namespace weft::opencl
