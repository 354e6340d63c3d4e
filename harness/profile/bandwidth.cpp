// STREAM-like copy and triad over arrays larger than the caches (bandwidth.hpp).
#include "weft/harness/profile/bandwidth.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

#include "weft/core/trace.hpp"

namespace weft::harness {
namespace {

std::size_t array_elements() {
  const long l3 = sysconf(_SC_LEVEL3_CACHE_SIZE);
  const std::size_t mib = 1 << 20;
  const std::size_t bytes = std::clamp<std::size_t>(l3 > 0 ? 4 * static_cast<std::size_t>(l3) : 0, 64 * mib, 128 * mib);
  return bytes / sizeof(double);
}

// Runs body(begin, end) over [0, n) split evenly into `threads` contiguous chunks; returns seconds.
double timed_parallel(std::size_t n, int threads, const std::function<void(std::size_t, std::size_t)>& body) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> workers;
  const std::size_t chunk = (n + threads - 1) / threads;
  for (int t = 0; t < threads; ++t) {
    const std::size_t begin = std::min(n, t * chunk);
    workers.emplace_back(body, begin, std::min(n, begin + chunk));
  }
  for (auto& w : workers) w.join();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Bandwidth measure_bandwidth(int threads, int passes) {
  const trace::Scope scope("bandwidth", "profile");
  Bandwidth result;
  result.threads = threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  const std::size_t n = array_elements();
  result.array_bytes = n * sizeof(double);
  const std::unique_ptr<double[]> a(new double[n]), b(new double[n]), c(new double[n]);
  // First touch in the same split as the kernels, so each thread's pages are local to it.
  timed_parallel(n, result.threads, [&](std::size_t i0, std::size_t i1) {
    std::fill(a.get() + i0, a.get() + i1, 1.0);
    std::fill(b.get() + i0, b.get() + i1, 2.0);
    std::fill(c.get() + i0, c.get() + i1, 0.0);
  });
  const double scalar = 3.0;
  double best_copy = 1e30, best_triad = 1e30;
  for (int pass = 0; pass < passes; ++pass) {
    best_copy = std::min(best_copy, timed_parallel(n, result.threads, [&](std::size_t i0, std::size_t i1) {
                           for (std::size_t i = i0; i < i1; ++i) c[i] = a[i];
                         }));
    best_triad = std::min(best_triad, timed_parallel(n, result.threads, [&](std::size_t i0, std::size_t i1) {
                            for (std::size_t i = i0; i < i1; ++i) a[i] = b[i] + scalar * c[i];
                          }));
  }
  result.copy_gb_s = 2.0 * sizeof(double) * static_cast<double>(n) / best_copy * 1e-9;
  result.triad_gb_s = 3.0 * sizeof(double) * static_cast<double>(n) / best_triad * 1e-9;
  return result;
}

}  // namespace weft::harness
