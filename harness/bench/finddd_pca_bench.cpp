// FINDDD 33: projecting the Table 2 frame's dense o = 13 descriptors onto 33 PCA axes, the reference loop
// against the Eigen GEMM path (1 and 2 threads), named finddd/pca-<path>/640x480/o:13/d:33/threads:N.
#include <benchmark/benchmark.h>

#include <string>

#include "weft/harness/bench/bench.hpp"
#include "weft/harness/common/finddd_frame.hpp"
#include "weft/kernels/descriptor_pca.hpp"

namespace weft::harness {
namespace {

struct PcaInput {
  finddd::DescriptorImage descriptors;
  finddd::Pca pca;
};

const PcaInput& pca_input() {
  static const PcaInput input = [] {
    PcaInput in;
    const finddd::Params params;  // o = 13, s = 43, 4×4
    in.descriptors = finddd::compute_dense(table2_frame().normals.view(), params);
    in.pca = finddd::fit_pca(in.descriptors, params);
    return in;
  }();
  return input;
}

void project(benchmark::State& state, Backend backend, int threads) {
  const PcaInput& in = pca_input();
  Image<float> out(in.descriptors.valid.width(), in.descriptors.valid.height(), in.pca.dimensions);
  ExecutionContext ctx;
  ctx.backend = backend;
  ctx.threads = threads;
  for (auto _ : state) {
    finddd::project(in.descriptors.descriptors.view(), in.descriptors.valid.view(), in.pca, out.view(), ctx);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  const double pixels = static_cast<double>(out.width()) * out.height();
  // Read the descriptor image once, write the projection once.
  state.counters["bytes_per_second"] =
      benchmark::Counter(pixels * (in.pca.input_length() + in.pca.dimensions) * sizeof(float),
                         benchmark::Counter::kIsIterationInvariantRate, benchmark::Counter::OneK::kIs1024);
}

void add(const std::string& path, Backend backend, int threads) {
  const std::string name = "finddd/pca-" + path + "/" + std::to_string(table2_width) + "x" +
                           std::to_string(table2_height) + "/o:13/d:33/threads:" + std::to_string(threads);
  benchmark::RegisterBenchmark(name.c_str(), project, backend, threads)->Unit(benchmark::kMillisecond)->UseRealTime();
}

}  // namespace

void register_finddd_pca_benchmarks() {
  add("reference", Backend::reference, 1);
  for (int threads : {1, 2}) add("gemm", Backend::simd, threads);
}

}  // namespace weft::harness
