// Names of backends and hot paths, and the execution context read from the environment.
#include "weft/kernels/backend.hpp"

#include <charconv>
#include <cstdlib>
#include <string>
#include <thread>

#include "weft/core/error.hpp"

namespace weft {

std::string_view to_string(Backend backend) {
  switch (backend) {
    case Backend::reference: return "reference";
    case Backend::simd: return "simd";
    case Backend::opencl: return "opencl";
  }
  return "?";
}

std::string_view to_string(HotPath hot_path) {
  switch (hot_path) {
#define WEFT_HOT_PATH(name, strict_fp) \
  case HotPath::name:                  \
    return #name;
#include "weft/kernels/hot_paths.def"
#undef WEFT_HOT_PATH
  }
  return "?";
}

std::optional<Backend> parse_backend(std::string_view name) {
  if (name.empty() || name == "best") return std::nullopt;
  for (Backend b : all_backends) {
    if (name == to_string(b)) return b;
  }
  throw Error(ErrorCode::invalid_argument,
              "unknown backend '" + std::string(name) + "' (expected reference, simd, opencl or best)");
}

HotPath parse_hot_path(std::string_view name) {
  std::string known;
  for (HotPath h : all_hot_paths) {
    if (name == to_string(h)) return h;
    known += (known.empty() ? "" : ", ") + std::string(to_string(h));
  }
  throw Error(ErrorCode::invalid_argument, "unknown hot path '" + std::string(name) + "' (expected " + known + ")");
}

ExecutionContext ExecutionContext::from_environment() {
  ExecutionContext ctx;
  if (const char* backend = std::getenv("WEFT_BACKEND")) ctx.backend = parse_backend(backend);
  if (const char* threads = std::getenv("WEFT_THREADS"); threads != nullptr && *threads != '\0') {
    const std::string_view text(threads);
    int value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    require(ec == std::errc() && end == text.data() + text.size() && value > 0, ErrorCode::invalid_argument,
            "WEFT_THREADS=" + std::string(text) + " is not a positive thread count");
    ctx.threads = value;
  }
  return ctx;
}

int resolved_threads(const ExecutionContext& ctx) {
  if (ctx.threads > 0) return ctx.threads;
  const unsigned cores = std::thread::hardware_concurrency();
  return cores == 0 ? 1 : static_cast<int>(cores);
}

}  // namespace weft
