// A tiny trace recorder: scopes (name, category, thread, begin, duration) written as Chrome trace-event
// JSON, which Perfetto (ui.perfetto.dev) and chrome://tracing open. Off by default; when off a scope costs
// one relaxed atomic load and nothing else.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace weft::trace {

namespace detail {
extern std::atomic<bool> recording;
std::int64_t now_ns();
void record(std::string_view name, std::string_view category, std::string_view detail, std::int64_t begin_ns,
            std::int64_t end_ns);
}  // namespace detail

inline bool enabled() noexcept { return detail::recording.load(std::memory_order_relaxed); }

// Discards earlier events and starts recording; timestamps count from this call.
void start();
// Stops recording; the events stay until the next start().
void stop();

struct Event {
  std::string name;
  std::string category;  // "cli", "stage", "kernel", "profile", ...
  int thread = 0;        // small per-process thread number, 1 for the first thread that recorded
  double begin_us = 0;   // since start()
  double duration_us = 0;
};
std::vector<Event> events();

// Trace-event JSON: {"traceEvents": [complete events, ph "X", with ts/dur in µs, pid, tid], ...}.
std::string chrome_json();
// Writes chrome_json() to `path`; weft::Error(bad_file) if the file cannot be written.
void write_chrome_json(const std::string& path);

// Records [construction, destruction) when tracing was on at construction. The strings must outlive the
// scope (string literals, or names that live as long as the program such as to_string(Backend)); the event's
// name is "name/detail" when detail is not empty.
class Scope {
 public:
  Scope(std::string_view name, std::string_view category, std::string_view detail = {}) noexcept
      : name_(name), category_(category), detail_(detail), begin_ns_(enabled() ? detail::now_ns() : -1) {}
  ~Scope() {
    if (begin_ns_ >= 0) detail::record(name_, category_, detail_, begin_ns_, detail::now_ns());
  }
  Scope(const Scope&) = delete;
  Scope& operator=(const Scope&) = delete;

 private:
  std::string_view name_;
  std::string_view category_;
  std::string_view detail_;
  std::int64_t begin_ns_;
};

}  // namespace weft::trace
