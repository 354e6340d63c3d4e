// `weft bench --instructions`: instruction counts per benchmark from callgrind, a noise-free stand-in for
// wall time on machines too busy to time.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace weft::harness {

struct InstructionCount {
  std::string name;
  double per_iteration = 0;  // instructions executed by one iteration of the benchmark's timed loop
  std::int64_t iterations = 0;
  std::string skipped;  // why it was not counted (empty when counted)
};

// Runs each benchmark that matches `filter` alone in `benchmarks_binary` (weft_benchmarks) under
//   valgrind --tool=callgrind --dump-after=*StartKeepRunning* --dump-before=*FinishKeepRunning*
// with --benchmark_min_time=1e-9 (Google Benchmark 1.7 then runs exactly one iteration). A dump resets the
// counters, so the dump taken as the timed loop ends holds exactly the loop: the input set-up and the
// warm-up call before it went into the dump taken as it started, which is discarded. The count divides by
// the iterations the benchmark reports. OpenMP
// waits passively (OMP_WAIT_POLICY=PASSIVE) so spinning threads add no instructions. OpenCL benchmarks are
// skipped: POCL compiles its kernels with LLVM at run time, which callgrind makes take minutes, and the
// child sees no OpenCL platform. Valgrind's CPU hides AVX-512, so the simd backend runs its AVX2 code here.
// weft::Error(backend_unavailable) when valgrind or the binary cannot run.
std::vector<InstructionCount> count_instructions(const std::string& filter, const std::string& benchmarks_binary);

// A table: benchmark, instructions per iteration, and the reference's count over this one (same shape).
std::string format_instruction_counts(const std::vector<InstructionCount>& counts);
// {"unit": "instructions", "benchmarks": [{"name", "instructions_per_iteration", "iterations", "skipped"}]}.
std::string instruction_counts_json(const std::vector<InstructionCount>& counts);

}  // namespace weft::harness
