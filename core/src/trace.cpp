// The trace recorder's storage and its Chrome trace-event JSON writer (trace.hpp).
#include "weft/core/trace.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <mutex>

#include "weft/core/error.hpp"

namespace weft::trace {
namespace detail {
std::atomic<bool> recording{false};
}  // namespace detail

namespace {

struct Recorder {
  std::mutex mutex;
  std::vector<Event> events;
  std::int64_t origin_ns = 0;
  int threads = 0;
};

Recorder& recorder() {
  static Recorder instance;
  return instance;
}

// Numbered in the order threads first record, so a trace reads "thread 1, 2, ..." whatever the OS ids are.
int thread_number(Recorder& r) {
  thread_local int number = 0;
  if (number == 0) number = ++r.threads;
  return number;
}

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char code[8];
      std::snprintf(code, sizeof code, "\\u%04x", c);
      out += code;
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

namespace detail {

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void record(std::string_view name, std::string_view category, std::string_view detail, std::int64_t begin_ns,
            std::int64_t end_ns) {
  Recorder& r = recorder();
  std::string full_name(name);
  if (!detail.empty()) full_name.append("/").append(detail);
  const std::lock_guard lock(r.mutex);
  r.events.push_back({std::move(full_name), std::string(category), thread_number(r),
                      static_cast<double>(begin_ns - r.origin_ns) * 1e-3,
                      static_cast<double>(end_ns - begin_ns) * 1e-3});
}

}  // namespace detail

void start() {
  Recorder& r = recorder();
  {
    const std::lock_guard lock(r.mutex);
    r.events.clear();
    r.origin_ns = detail::now_ns();
  }
  detail::recording.store(true, std::memory_order_relaxed);
}

void stop() { detail::recording.store(false, std::memory_order_relaxed); }

std::vector<Event> events() {
  Recorder& r = recorder();
  const std::lock_guard lock(r.mutex);
  return r.events;
}

std::string chrome_json() {
  const std::vector<Event> all = events();
  const long pid = static_cast<long>(getpid());
  std::string out = "{\"displayTimeUnit\":\"ms\",\"traceEvents\":[\n";
  char numbers[160];
  std::snprintf(numbers, sizeof numbers,
                "{\"name\":\"process_name\",\"ph\":\"M\",\"pid\":%ld,\"tid\":1,\"ts\":0,\"args\":{\"name\":\"weft\"}}",
                pid);
  out += numbers;
  for (const Event& e : all) {
    std::snprintf(numbers, sizeof numbers, "\"ph\":\"X\",\"ts\":%.3f,\"dur\":%.3f,\"pid\":%ld,\"tid\":%d}", e.begin_us,
                  e.duration_us, pid, e.thread);
    out += ",\n{\"name\":\"" + escaped(e.name) + "\",\"cat\":\"" + escaped(e.category) + "\"," + numbers;
  }
  out += "\n]}\n";
  return out;
}

void write_chrome_json(const std::string& path) {
  std::ofstream file(path);
  require(file.good(), ErrorCode::bad_file, path + ": cannot write the trace");
  file << chrome_json();
  file.close();
  require(!file.fail(), ErrorCode::bad_file, path + ": writing the trace failed");
}

}  // namespace weft::trace
