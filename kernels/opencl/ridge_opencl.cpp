// Host side of the OpenCL ridge filter: upload the height map (holes as 0), run the five passes per scale,
// read the maps back and clear the holes.
#include "ridge_opencl.hpp"

#include <algorithm>
#include <cmath>

#include "opencl_runtime.hpp"
#include "weft/core/error.hpp"
#include "weft/core/gaussian_kernel.hpp"

namespace weft::opencl {
namespace {

// Work-groups of one row segment (POCL compiles once per group size; a fixed one avoids recompiling per
// image size). Global sizes are rounded up; kernels skip the excess.
constexpr int group_width = 64;

// Correctly rounded √ and ÷ make the device's floats those of the reference.
const cl::Program& ridge_program() {
  return Runtime::instance().program("ridge", "-cl-fp32-correctly-rounded-divide-sqrt");
}

struct DeviceBuffers {
  cl::Buffer height, rows, smoothed, gx, gy, products, structure, maps;
};

DeviceBuffers allocate(const cl::Context& context, std::size_t pixels, const std::vector<float>& height) {
  const std::size_t plane = sizeof(float) * pixels;
  DeviceBuffers b;
  b.height = cl::Buffer(context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, plane, const_cast<float*>(height.data()));
  b.rows = cl::Buffer(context, CL_MEM_READ_WRITE, 3 * plane);
  b.smoothed = cl::Buffer(context, CL_MEM_READ_WRITE, plane);
  b.gx = cl::Buffer(context, CL_MEM_READ_WRITE, plane);
  b.gy = cl::Buffer(context, CL_MEM_READ_WRITE, plane);
  b.products = cl::Buffer(context, CL_MEM_READ_WRITE, 3 * plane);
  b.structure = cl::Buffer(context, CL_MEM_READ_WRITE, 3 * plane);
  b.maps = cl::Buffer(context, CL_MEM_READ_WRITE, 4 * plane);
  return b;
}

class Passes {
 public:
  Passes(Runtime& rt, int width, int height) : rt_(rt), width_(width), height_(height) {}

  void smooth(const cl::Buffer& in, const cl::Buffer& rows, const cl::Buffer& out, int planes, const cl::Buffer& w,
              int radius) {
    cl::Kernel by_rows(ridge_program(), "ridge_smooth_rows");
    set_args(by_rows, in, rows, width_, height_ * planes, w, radius);
    run(by_rows, height_ * planes);
    cl::Kernel by_columns(ridge_program(), "ridge_smooth_columns");
    set_args(by_columns, rows, out, width_, height_, planes, w, radius);
    run(by_columns, height_ * planes);
  }
  void sobel(DeviceBuffers& b) {
    cl::Kernel k(ridge_program(), "ridge_sobel");
    set_args(k, b.smoothed, b.gx, b.gy, b.products, width_, height_);
    run(k, height_);
  }
  void response(DeviceBuffers& b, float sigma) {
    cl::Kernel k(ridge_program(), "ridge_response");
    set_args(k, b.gx, b.gy, b.structure, b.maps, width_, height_, sigma);
    run(k, height_);
  }

 private:
  void run(cl::Kernel& k, int rows) {
    rt_.queue().enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(round_up(width_, group_width), static_cast<std::size_t>(rows)),
                                     cl::NDRange(group_width, 1));
  }

  Runtime& rt_;
  int width_;
  int height_;
};

}  // namespace

bool ridge_supported(std::string& why) { return Runtime::usable(why); }

void ridge(ConstImageView<float> height, ImageView<float> maps, const std::vector<float>& sigmas) {
  Runtime& rt = Runtime::instance();
  const int width = height.width, rows = height.height;
  const std::size_t pixels = height.pixel_count();
  std::vector<float> packed(pixels);
  for (int y = 0; y < rows; ++y) {
    const float* in = height.row(y);
    for (int x = 0; x < width; ++x) packed[static_cast<std::size_t>(y) * width + x] = std::isnan(in[x]) ? 0.0f : in[x];
  }
  std::vector<float> result(4 * pixels);
  try {
    DeviceBuffers b = allocate(rt.context(), pixels, packed);
    rt.queue().enqueueFillBuffer(b.maps, 0.0f, 0, sizeof(float) * 4 * pixels);
    Passes passes(rt, width, rows);
    for (float sigma : sigmas) {
      std::vector<float> w = gaussian_half_kernel(sigma);
      cl::Buffer weights(rt.context(), CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, sizeof(float) * w.size(), w.data());
      const int radius = static_cast<int>(w.size()) - 1;
      passes.smooth(b.height, b.rows, b.smoothed, 1, weights, radius);
      passes.sobel(b);
      passes.smooth(b.products, b.rows, b.structure, 3, weights, radius);
      passes.response(b, sigma);
    }
    rt.queue().enqueueReadBuffer(b.maps, CL_TRUE, 0, sizeof(float) * result.size(), result.data());
  } catch (const cl::Error& e) {
    rethrow_as_weft_error(e, "running the OpenCL ridge filter");
  }
  for (int p = 0; p < 4; ++p) {
    for (int y = 0; y < rows; ++y) {
      const float* in = height.row(y);
      float* out = maps.row(y, p);
      const float* from = result.data() + p * pixels + static_cast<std::size_t>(y) * width;
      for (int x = 0; x < width; ++x) out[x] = std::isnan(in[x]) ? 0.0f : from[x];
    }
  }
}

}  // namespace weft::opencl
