// The process-wide OpenCL runtime: one device, one context and queue, and programs built once and cached.
//
// Device choice: WEFT_CL_DEVICE (an index into the list `weft backends` prints, or a case-insensitive part
// of "platform: device"), else POCL's CPU device, else the first device found. No platform or no device
// makes the opencl backend unusable (reported, never a crash).
#pragma once

#define CL_HPP_MINIMUM_OPENCL_VERSION 120
#define CL_HPP_TARGET_OPENCL_VERSION 120  // weft uses the OpenCL 1.2 API only
#define CL_HPP_ENABLE_EXCEPTIONS
#include <CL/opencl.hpp>

#include <cstddef>
#include <map>
#include <mutex>
#include <string>
#include <string_view>

namespace weft::opencl {

// POCL's work-group method weft sets when POCL_WORK_GROUP_METHOD is unset; chosen by measurement
// (bench_results/history.md).
inline constexpr const char* default_pocl_work_group_method = "workitemloops";

class Runtime {
 public:
  // The runtime, created on first use. Throws weft::Error(backend_unavailable) when OpenCL cannot run here.
  static Runtime& instance();
  // Whether OpenCL can run here; `detail` receives the device description or the reason it cannot.
  static bool usable(std::string& detail);

  const cl::Context& context() const { return context_; }
  const cl::CommandQueue& queue() const { return queue_; }
  const std::string& description() const { return description_; }
  bool has_fp64() const { return has_fp64_; }

  // The program built from embedded source `name` (see opencl_sources.hpp) with `options`, built on first
  // request and cached for the life of the process. A build failure throws weft::Error with the build log.
  const cl::Program& program(std::string_view name, const std::string& options);

 private:
  Runtime();

  cl::Device device_;
  cl::Context context_;
  cl::CommandQueue queue_;
  std::string description_;
  bool has_fp64_ = false;
  std::mutex programs_mutex_;
  std::map<std::string, cl::Program> programs_;
};

// Turns a cl::Error raised while doing `what` (e.g. "running kernel integral_rows") into weft::Error.
[[noreturn]] void rethrow_as_weft_error(const cl::Error& error, const std::string& what);

// Sets `kernel`'s arguments 0, 1, 2, ... to `args` in order, each with its own type (a cl::Buffer, an int,
// a float, a cl_float4): the argument list reads like the kernel's signature.
template <class... Args>
void set_args(cl::Kernel& kernel, const Args&... args) {
  cl_uint index = 0;
  (kernel.setArg(index++, args), ...);
}

// `n` rounded up to a multiple of `multiple`: a global size for a fixed work-group size (POCL compiles a
// kernel once per work-group size); the kernels skip the excess work-items.
std::size_t round_up(int n, int multiple);

}  // namespace weft::opencl
