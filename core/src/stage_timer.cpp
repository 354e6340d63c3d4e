// A stage's wall time for the latency tables and, when tracing, for the Chrome trace.
#include "weft/core/stage_timer.hpp"

namespace weft {

StageTimer::StageTimer(std::vector<double>* into, std::string_view name, std::string_view category) noexcept
    : into_(into),
      name_(name),
      category_(category),
      start_(std::chrono::steady_clock::now()),
      trace_begin_ns_(trace::enabled() ? trace::detail::now_ns() : -1) {}

double StageTimer::stop() {
  if (ms_ >= 0) return ms_;
  ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  if (into_ != nullptr) into_->push_back(ms_);
  if (trace_begin_ns_ >= 0) trace::detail::record(name_, category_, {}, trace_begin_ns_, trace::detail::now_ns());
  return ms_;
}

}  // namespace weft
