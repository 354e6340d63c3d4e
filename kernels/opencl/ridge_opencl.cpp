// Host side of the OpenCL ridge filter: upload the height map (holes as 0), reduce it into the pyramid's
// levels, run the five passes per scale at its level, merge the levels' maps from the coarsest down, read
// level 0's back and clear the holes.
#include "ridge_opencl.hpp"

#include <algorithm>
#include <cmath>

#include "opencl_image_transfer.hpp"
#include "opencl_runtime.hpp"
#include "weft/core/error.hpp"
#include "weft/core/gaussian_kernel.hpp"
#include "weft/reference/ridge.hpp"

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

DeviceBuffers allocate(const cl::Context& context, std::size_t pixels) {
  const std::size_t plane = sizeof(float) * pixels;
  DeviceBuffers b;
  b.height = cl::Buffer(context, CL_MEM_READ_WRITE, plane);
  b.rows = cl::Buffer(context, CL_MEM_READ_WRITE, 3 * plane);
  b.smoothed = cl::Buffer(context, CL_MEM_READ_WRITE, plane);
  b.gx = cl::Buffer(context, CL_MEM_READ_WRITE, plane);
  b.gy = cl::Buffer(context, CL_MEM_READ_WRITE, plane);
  b.products = cl::Buffer(context, CL_MEM_READ_WRITE, 3 * plane);
  b.structure = cl::Buffer(context, CL_MEM_READ_WRITE, 3 * plane);
  b.maps = cl::Buffer(context, CL_MEM_READ_WRITE, 4 * plane);
  return b;
}

// The passes over one pyramid level.
class Passes {
 public:
  Passes(Runtime& rt, int width, int height) : rt_(rt), width_(width), height_(height) {}

  void smooth_rows(const cl::Buffer& in, const cl::Buffer& out, int planes, const cl::Buffer& w, int radius) {
    cl::Kernel k(ridge_program(), "ridge_smooth_rows");
    set_args(k, in, out, width_, height_ * planes, w, radius);
    run(k, height_ * planes);
  }
  void smooth(const cl::Buffer& in, const cl::Buffer& rows, const cl::Buffer& out, int planes, const cl::Buffer& w,
              int radius) {
    smooth_rows(in, rows, planes, w, radius);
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
  // Step P into this level's heights from the finer level's row-smoothed ones.
  void reduce_columns(const cl::Buffer& finer_rows, int finer_width, int finer_height, DeviceBuffers& b,
                      const cl::Buffer& w, int radius) {
    cl::Kernel k(ridge_program(), "ridge_reduce_columns");
    set_args(k, finer_rows, b.height, finer_width, finer_height, width_, height_, w, radius);
    run(k, height_);
  }
  // Step M of the coarser level's maps into this level's.
  void merge(const cl::Buffer& coarse_maps, int coarse_width, int coarse_height, DeviceBuffers& b) {
    cl::Kernel k(ridge_program(), "ridge_merge");
    set_args(k, coarse_maps, b.maps, width_, height_, coarse_width, coarse_height);
    run(k, height_);
  }

 private:
  void run(cl::Kernel& k, int rows) {
    rt_.queue().enqueueNDRangeKernel(k, cl::NullRange,
                                     cl::NDRange(round_up(width_, group_width), static_cast<std::size_t>(rows)),
                                     cl::NDRange(group_width, 1));
  }

  Runtime& rt_;
  int width_;
  int height_;
};

// One pyramid level on the device.
struct Level {
  int width;
  int height;
  DeviceBuffers buffers;
};

// Steps 1–6 of the scales at `level`, into its maps.
void run_scales(Runtime& rt, Level& l, int level, const std::vector<float>& sigmas, const std::vector<int>& level_of) {
  Passes passes(rt, l.width, l.height);
  for (std::size_t i = 0; i < sigmas.size(); ++i) {
    if (level_of[i] != level) continue;
    const std::vector<float> w = gaussian_half_kernel(reference::ridge_smoothing_sigma(sigmas[i], level));
    const cl::Buffer weights = upload(w);
    const int radius = static_cast<int>(w.size()) - 1;
    passes.smooth(l.buffers.height, l.buffers.rows, l.buffers.smoothed, 1, weights, radius);
    passes.sobel(l.buffers);
    passes.smooth(l.buffers.products, l.buffers.rows, l.buffers.structure, 3, weights, radius);
    passes.response(l.buffers, sigmas[i] / static_cast<float>(1 << level));
  }
}

// Every level's maps, coarsest first, each merged into the next finer one (step M); level 0's stay on the
// device.
void run_levels(Runtime& rt, std::vector<Level>& levels, const std::vector<float>& sigmas,
                const std::vector<int>& level_of) {
  const std::vector<float>& pyramid = reference::ridge_pyramid_weights;
  const cl::Buffer pyramid_weights = upload(pyramid);
  const int pyramid_radius = static_cast<int>(pyramid.size()) - 1;
  for (std::size_t l = 1; l < levels.size(); ++l) {
    Level& finer = levels[l - 1];
    Passes(rt, finer.width, finer.height)
        .smooth_rows(finer.buffers.height, finer.buffers.rows, 1, pyramid_weights, pyramid_radius);
    Passes(rt, levels[l].width, levels[l].height)
        .reduce_columns(finer.buffers.rows, finer.width, finer.height, levels[l].buffers, pyramid_weights,
                        pyramid_radius);
  }
  for (int level = static_cast<int>(levels.size()) - 1; level >= 0; --level) {
    Level& l = levels[static_cast<std::size_t>(level)];
    const std::size_t pixels = static_cast<std::size_t>(l.width) * l.height;
    rt.queue().enqueueFillBuffer(l.buffers.maps, 0.0f, 0, sizeof(float) * 4 * pixels);
    run_scales(rt, l, level, sigmas, level_of);
    if (level + 1 == static_cast<int>(levels.size())) continue;
    const Level& coarse = levels[static_cast<std::size_t>(level) + 1];
    Passes(rt, l.width, l.height).merge(coarse.buffers.maps, coarse.width, coarse.height, l.buffers);
  }
}

// Zeroes the maps at the holes (NaN heights).
void clear_holes(ConstImageView<float> height, ImageView<float> maps) {
  for (int p = 0; p < maps.planes; ++p) {
    for (int y = 0; y < height.height; ++y) {
      const float* in = height.row(y);
      float* out = maps.row(y, p);
      for (int x = 0; x < height.width; ++x) {
        if (std::isnan(in[x])) out[x] = 0.0f;
      }
    }
  }
}

}  // namespace

bool ridge_supported(std::string& why) { return Runtime::usable(why); }

void ridge(ConstImageView<float> height, ImageView<float> maps, const std::vector<float>& sigmas, int pyramid_levels) {
  Runtime& rt = Runtime::instance();
  const int width = height.width, rows = height.height;
  std::vector<float> heights = packed(height);
  std::replace_if(
      heights.begin(), heights.end(), [](float h) { return std::isnan(h); }, 0.0f);
  std::vector<int> level_of;
  int top = 0;
  for (float sigma : sigmas) {
    level_of.push_back(reference::ridge_level(sigma, width, rows, pyramid_levels));
    top = std::max(top, level_of.back());
  }
  try {
    std::vector<Level> levels;
    for (int level = 0; level <= top; ++level) {
      const int w = reference::ridge_level_size(width, level), h = reference::ridge_level_size(rows, level);
      levels.push_back({w, h, allocate(rt.context(), static_cast<std::size_t>(w) * h)});
    }
    rt.queue().enqueueWriteBuffer(levels[0].buffers.height, CL_FALSE, 0, sizeof(float) * heights.size(),
                                  heights.data());
    run_levels(rt, levels, sigmas, level_of);
    download(levels[0].buffers.maps, maps);
  } catch (const cl::Error& e) {
    rethrow_as_weft_error(e, "running the OpenCL ridge filter");
  }
  clear_holes(height, maps);
}

}  // namespace weft::opencl
