// Pinning a benchmark run to chosen cores (`weft bench --cpus 0,1`), so reruns see the same caches and cores.
#pragma once

#include <string>
#include <vector>

namespace weft::harness {

// "0,1", "2-5" or "0,2-3" → the CPU numbers in ascending order. weft::Error(invalid_argument) for bad syntax,
// an empty list, or a CPU that does not exist or that this process may not run on.
std::vector<int> parse_cpu_list(const std::string& text);

// Pins the calling process (and the threads it starts afterwards: OpenMP's and POCL's) to `cpus` with
// sched_setaffinity; weft::Error(invalid_argument) if the kernel refuses.
void pin_to_cpus(const std::vector<int>& cpus);

// The CPUs this process may run on now, e.g. "0,1".
std::string current_cpus();

}  // namespace weft::harness
