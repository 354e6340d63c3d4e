// Parallel episodes (parallel_episodes.hpp).
#include "weft/harness/trials/parallel_episodes.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace weft::harness {

std::uint64_t episode_seed(std::uint64_t seed, int episode) {
  std::uint64_t z = seed * 0x100000001b3ull + 0x9e3779b97f4a7c15ull * static_cast<std::uint64_t>(episode + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

void run_episodes(std::size_t count, int jobs, const std::function<void(std::size_t, const ExecutionContext&)>& episode,
                  const std::function<void(std::size_t)>& done) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int threads_wanted = std::min<std::size_t>(jobs > 0 ? jobs : cores, count);
  std::atomic<std::size_t> next{0};
  std::mutex lock;
  std::exception_ptr failure;
  const auto worker = [&] {
    omp_set_num_threads(1);  // hw_emul's renderer: one core per episode, the episodes fill the machine
    ExecutionContext ctx = ExecutionContext::from_environment();
    ctx.threads = 1;
    for (std::size_t i; (i = next++) < count;) {
      try {
        episode(i, ctx);
        const std::lock_guard<std::mutex> held(lock);
        if (done) done(i);
      } catch (...) {
        const std::lock_guard<std::mutex> held(lock);
        if (!failure) failure = std::current_exception();
        next = count;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < threads_wanted; ++j) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace weft::harness
