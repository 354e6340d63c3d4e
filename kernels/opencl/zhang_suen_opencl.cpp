// Host side of the OpenCL Zhang-Suen thinning: upload, pack into bits on the device, run the sub-iterations
// in batches, unpack on the device, download.
//
// Sub-iterations are enqueued in batches and the host reads their changed-flags once per batch: a pair
// of sub-iterations after the one that deleted nothing is a no-op (the image is already thin), so running
// a few too many changes no bit and saves a round trip per sub-iteration.
#include "zhang_suen_opencl.hpp"

#include <array>

#include "opencl_image_transfer.hpp"
#include "opencl_runtime.hpp"
#include "weft/core/error.hpp"

namespace weft::opencl {
namespace {

// Iterations (pairs of sub-iterations) enqueued before the host looks at the changed-flags.
constexpr int iterations_per_batch = 4;
constexpr int subiterations_per_batch = 2 * iterations_per_batch;

// Fixed work-group sizes, the global sizes rounded up to them (the kernels skip the excess). POCL compiles a
// kernel once per work-group size; left to the runtime, every new image size meant a new compilation.
constexpr int rows_per_group = 8;
constexpr int pixels_per_group = 64;

struct DeviceImages {
  int words;
  int stride;
  std::array<cl::Buffer, 2> bits;         // the state and the next state, alternating
  std::array<cl::Buffer, 3> row_changed;  // per row: deleted anything in sub-iteration k-2, k-1, k (rotating)
  cl::Buffer any_deleted;                 // per sub-iteration of a batch
};

DeviceImages allocate(Runtime& rt, int width, int height) {
  DeviceImages d;
  d.words = (width + 63) / 64;
  d.stride = d.words + 2;
  const std::size_t bit_bytes = sizeof(cl_ulong) * static_cast<std::size_t>(d.stride) * (height + 2);
  for (cl::Buffer& b : d.bits) {
    b = cl::Buffer(rt.context(), CL_MEM_READ_WRITE, bit_bytes);
    rt.queue().enqueueFillBuffer(b, cl_ulong{0}, 0, bit_bytes);  // guard words and rows stay 0
  }
  // Before the first two sub-iterations every row counts as changed, so both evaluate the whole image.
  for (cl::Buffer& b : d.row_changed) {
    b = cl::Buffer(rt.context(), CL_MEM_READ_WRITE, static_cast<std::size_t>(height));
    rt.queue().enqueueFillBuffer(b, cl_uchar{1}, 0, static_cast<std::size_t>(height));
  }
  d.any_deleted = cl::Buffer(rt.context(), CL_MEM_READ_WRITE, sizeof(cl_int) * subiterations_per_batch);
  return d;
}

// Enqueues one batch of sub-iterations starting at `step` and returns its changed-flags.
std::array<cl_int, subiterations_per_batch> run_batch(Runtime& rt, cl::Kernel& kernel, DeviceImages& d, int rows,
                                                      int& step) {
  rt.queue().enqueueFillBuffer(d.any_deleted, cl_int{0}, 0, sizeof(cl_int) * subiterations_per_batch);
  for (int s = 0; s < subiterations_per_batch; ++s, ++step) {
    // The last argument, s: each sub-iteration of the batch has its own flag.
    set_args(kernel, d.bits[step % 2], d.bits[(step + 1) % 2], d.words, rows, d.stride, d.row_changed[(step + 2) % 3],
             d.row_changed[(step + 1) % 3], d.row_changed[step % 3], step % 2, d.any_deleted, s);
    rt.queue().enqueueNDRangeKernel(kernel, cl::NullRange, cl::NDRange(round_up(rows, rows_per_group)),
                                    cl::NDRange(rows_per_group));
  }
  std::array<cl_int, subiterations_per_batch> flags{};
  rt.queue().enqueueReadBuffer(d.any_deleted, CL_TRUE, 0, sizeof(flags), flags.data());
  return flags;
}

}  // namespace

bool zhang_suen_supported(std::string& why) { return Runtime::usable(why); }

int zhang_suen(ConstImageView<std::uint8_t> binary, ImageView<std::uint8_t> skeleton) {
  Runtime& rt = Runtime::instance();
  const cl::Program& program = rt.program("zhang_suen", "");
  const int width = binary.width;
  const int rows = binary.height;
  int iterations = 0;
  try {
    DeviceImages d = allocate(rt, width, rows);
    cl::Buffer pixel_buffer = upload(binary, CL_MEM_READ_WRITE);  // zs_unpack writes the skeleton back into it

    cl::Kernel pack(program, "zs_pack");
    set_args(pack, pixel_buffer, width, rows, d.stride, d.bits[0]);
    rt.queue().enqueueNDRangeKernel(pack, cl::NullRange, cl::NDRange(d.words, round_up(rows, rows_per_group)),
                                    cl::NDRange(1, rows_per_group));
    rt.queue().enqueueCopyBuffer(d.bits[0], d.bits[1], 0, 0,
                                 sizeof(cl_ulong) * static_cast<std::size_t>(d.stride) * (rows + 2));

    cl::Kernel subiteration(program, "zs_subiteration");
    int step = 0;
    for (bool done = false; !done;) {
      const auto flags = run_batch(rt, subiteration, d, rows, step);
      for (int pair = 0; pair < iterations_per_batch && !done; ++pair) {
        if (flags[2 * pair] == 0 && flags[2 * pair + 1] == 0)
          done = true;
        else
          ++iterations;
      }
    }

    cl::Kernel unpack(program, "zs_unpack");
    set_args(unpack, d.bits[step % 2], width, rows, d.stride, pixel_buffer);
    rt.queue().enqueueNDRangeKernel(unpack, cl::NullRange, cl::NDRange(round_up(width, pixels_per_group), rows),
                                    cl::NDRange(pixels_per_group, 1));
    download(pixel_buffer, skeleton);
  } catch (const cl::Error& e) {
    rethrow_as_weft_error(e, "running OpenCL Zhang-Suen thinning");
  }
  return iterations;
}

}  // namespace weft::opencl
