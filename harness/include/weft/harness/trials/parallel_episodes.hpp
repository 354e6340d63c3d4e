// Running a trial's independent episodes in parallel: episode i's every random choice comes from (seed, i),
// and each episode runs on one thread, so a tally does not depend on how many run at once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>

#include "weft/kernels/backend.hpp"

namespace weft::harness {

// Episode i's seed: splitmix64 of (trial seed, i), disjoint from the seeds the trained forest comes from.
std::uint64_t episode_seed(std::uint64_t seed, int episode);

// Calls episode(i, ctx) for every i < count on `jobs` threads (0: one per core, never more than count),
// each with one kernel thread; then done(i) under a lock as each ends (`done` may be empty). The first
// exception stops the episodes not yet started and is rethrown once the running ones end.
void run_episodes(std::size_t count, int jobs, const std::function<void(std::size_t, const ExecutionContext&)>& episode,
                  const std::function<void(std::size_t)>& done);

}  // namespace weft::harness
