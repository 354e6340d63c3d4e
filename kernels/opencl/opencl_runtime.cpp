// OpenCL device selection, program cache and error translation.
#include "opencl_runtime.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <vector>

#include "opencl_sources.hpp"
#include "weft/core/error.hpp"

namespace weft::opencl {
namespace {

struct Candidate {
  cl::Platform platform;
  cl::Device device;
  std::string label;  // "platform: device"
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// POCL is notoriously slow on AVX-512 CPUs with its default "loopvec" work-group method; set weft's
// measured default before POCL initialises, unless the user chose one.
void configure_pocl() { setenv("POCL_WORK_GROUP_METHOD", default_pocl_work_group_method, /*overwrite=*/0); }

std::vector<Candidate> list_devices() {
  configure_pocl();
  std::vector<cl::Platform> platforms;
  try {
    cl::Platform::get(&platforms);
  } catch (const cl::Error&) {
    return {};  // the ICD loader found no platform (CL_PLATFORM_NOT_FOUND_KHR)
  }
  std::vector<Candidate> found;
  for (const cl::Platform& platform : platforms) {
    std::vector<cl::Device> devices;
    try {
      platform.getDevices(CL_DEVICE_TYPE_ALL, &devices);
    } catch (const cl::Error&) {
      continue;  // a platform with no devices reports CL_DEVICE_NOT_FOUND
    }
    for (const cl::Device& device : devices) {
      found.push_back(
          {platform, device, platform.getInfo<CL_PLATFORM_NAME>() + ": " + device.getInfo<CL_DEVICE_NAME>()});
    }
  }
  return found;
}

const Candidate& choose(const std::vector<Candidate>& candidates) {
  require(!candidates.empty(), ErrorCode::backend_unavailable, "no OpenCL platform with a device was found");
  if (const char* wanted = std::getenv("WEFT_CL_DEVICE"); wanted != nullptr && *wanted != '\0') {
    const std::string w(wanted);
    if (std::all_of(w.begin(), w.end(), [](unsigned char c) { return std::isdigit(c); })) {
      const std::size_t index = std::stoul(w);
      require(index < candidates.size(), ErrorCode::backend_unavailable,
              "WEFT_CL_DEVICE=" + w + " but only " + std::to_string(candidates.size()) + " devices exist");
      return candidates[index];
    }
    for (const Candidate& c : candidates) {
      if (lower(c.label).find(lower(w)) != std::string::npos) return c;
    }
    throw Error(ErrorCode::backend_unavailable, "WEFT_CL_DEVICE=" + w + " matches no OpenCL device");
  }
  for (const Candidate& c : candidates) {
    if (c.label.find("Portable Computing Language") != std::string::npos &&
        c.device.getInfo<CL_DEVICE_TYPE>() == CL_DEVICE_TYPE_CPU) {
      return c;
    }
  }
  return candidates.front();
}

}  // namespace

Runtime::Runtime() {
  try {
    const std::vector<Candidate> candidates = list_devices();
    const Candidate& chosen = choose(candidates);
    device_ = chosen.device;
    context_ = cl::Context(device_);
    queue_ = cl::CommandQueue(context_, device_);
    const std::string extensions = device_.getInfo<CL_DEVICE_EXTENSIONS>();
    has_fp64_ = extensions.find("cl_khr_fp64") != std::string::npos;
    description_ = chosen.label + " (" + std::to_string(device_.getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>()) +
                   " compute units" + (has_fp64_ ? ", fp64" : ", no fp64") + ")";
  } catch (const cl::Error& e) {
    rethrow_as_weft_error(e, "initialising OpenCL");
  }
}

Runtime& Runtime::instance() {
  static Runtime runtime;  // a failed construction throws, and the next call tries again
  return runtime;
}

bool Runtime::usable(std::string& detail) {
  try {
    detail = instance().description();
    return true;
  } catch (const Error& e) {
    detail = e.what();
    return false;
  }
}

const cl::Program& Runtime::program(std::string_view name, const std::string& options) {
  const std::string key = std::string(name) + "|" + options;
  std::lock_guard lock(programs_mutex_);
  if (auto it = programs_.find(key); it != programs_.end()) return it->second;

  cl::Program program(context_, std::string(embedded_source(name)));
  try {
    program.build(std::vector<cl::Device>{device_}, options.c_str());
  } catch (const cl::Error&) {
    const std::string log = program.getBuildInfo<CL_PROGRAM_BUILD_LOG>(device_);
    throw Error(ErrorCode::device_failure,
                "building OpenCL program " + std::string(name) + " [" + options + "] failed:\n" + log);
  }
  return programs_.emplace(key, std::move(program)).first->second;
}

void rethrow_as_weft_error(const cl::Error& error, const std::string& what) {
  throw Error(ErrorCode::device_failure,
              what + ": " + error.what() + " returned OpenCL error " + std::to_string(error.err()));
}

std::size_t round_up(int n, int multiple) {
  return static_cast<std::size_t>((n + multiple - 1) / multiple) * static_cast<std::size_t>(multiple);
}

}  // namespace weft::opencl
