// FINDDD benchmarks (seed 000 Table 2's setting: a dense 640×480 frame, s = 43, 4×4 sub-regions, o = 13 and
// 41), every backend in the same run, dense and inside a 160×120 box (the collar box of the lapel search),
// each also with the compact uint8 output (…/out:u8/…, 4× fewer bytes to write than the float image),
// then PCL's FPFH and SHOT on the same frame (finddd_peers_bench.cpp). The input is the Table 2 frame's
// normals (finddd_frame.hpp); normals are timed in normals_bench.cpp, not here.
#include <benchmark/benchmark.h>

#include <string>

#include "weft/harness/bench/bench.hpp"
#include "weft/harness/common/finddd_frame.hpp"
#include "weft/kernels/finddd.hpp"
#include "weft/kernels/registry.hpp"

namespace weft::harness {
namespace {

constexpr int frame_width = table2_width, frame_height = table2_height;

struct Variant {
  int bins;
  finddd::PixelBox box;  // the whole frame for dense
  bool dense;
  bool compact;  // uint8 output (finddd.hpp, "Compact output") instead of float
};

std::size_t valid_count(const Image<std::uint8_t>& valid) {
  std::size_t n = 0;
  for (int y = 0; y < valid.height(); ++y) {
    for (int x = 0; x < valid.width(); ++x) n += valid.at(x, y);
  }
  return n;
}

std::string name(const std::string& backend, const Variant& v, int threads) {
  std::string n = "finddd/" + backend + "/" + std::to_string(frame_width) + "x" + std::to_string(frame_height);
  if (!v.dense) n += "/box:" + std::to_string(v.box.width()) + "x" + std::to_string(v.box.height());
  return n + "/o:" + std::to_string(v.bins) + "/s:43" + (v.compact ? "/out:u8" : "") +
         "/threads:" + std::to_string(threads);
}

template <class T>
void run(benchmark::State& state, Backend backend, Variant v, int threads) {
  const Image<float>& normals = table2_frame().normals;
  finddd::Params params;
  params.orientation_bins = v.bins;
  Image<T> descriptors(v.box.width(), v.box.height(), params.descriptor_length());
  Image<std::uint8_t> valid(v.box.width(), v.box.height());
  ExecutionContext ctx;
  ctx.backend = backend;
  ctx.threads = threads;
  // Warm-up: OpenCL builds its programs on first use, and the first touch of the output pages is not timed.
  finddd::compute_in_box(normals.view(), v.box, params, descriptors.view(), valid.view(), ctx);
  for (auto _ : state) {
    finddd::compute_in_box(normals.view(), v.box, params, descriptors.view(), valid.view(), ctx);
    benchmark::DoNotOptimize(descriptors.data());
    benchmark::ClobberMemory();
  }
  const double pixels = static_cast<double>(v.box.width()) * v.box.height();
  state.counters["descriptors_per_second"] = benchmark::Counter(pixels, benchmark::Counter::kIsIterationInvariantRate);
  // Table 2's per-descriptor time counts the descriptors a frame yields (valid pixels), as the peers' rows do.
  const double described = static_cast<double>(valid_count(valid));
  using C = benchmark::Counter;
  state.counters["descriptors"] = C(described);
  state.counters["timed_descriptors"] = C(described);
  state.counters["s_per_descriptor"] = C(described, C::kIsIterationInvariantRate | C::kInvert);
  state.counters["frame_s"] = C(1.0, C::kIsIterationInvariantRate | C::kInvert);
  // The floor: the descriptor image written once.
  state.counters["bytes_per_second"] =
      benchmark::Counter(pixels * params.descriptor_length() * sizeof(T), benchmark::Counter::kIsIterationInvariantRate,
                         benchmark::Counter::OneK::kIs1024);
}

void add(const std::string& backend_name, Backend backend, const Variant& v, int threads) {
  benchmark::RegisterBenchmark(name(backend_name, v, threads).c_str(), v.compact ? run<std::uint8_t> : run<float>,
                               backend, v, threads)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
}

}  // namespace

void register_finddd_benchmarks() {
  const bool opencl_usable = backend_status(HotPath::finddd, Backend::opencl).usable;
  const int all_cores = resolved_threads(ExecutionContext{});
  const finddd::PixelBox frame{0, 0, frame_width, frame_height};
  const finddd::PixelBox collar{240, 180, 400, 300};  // 160×120 in the middle of the frame
  for (int bins : {13, 41}) {
    for (const Variant v : {Variant{bins, frame, true, false}, Variant{bins, frame, true, true},
                            Variant{bins, collar, false, false}, Variant{bins, collar, false, true}}) {
      add("reference", Backend::reference, v, 1);
      for (int threads : {1, 2}) add("simd", Backend::simd, v, threads);
      // POCL's CPU device runs on every core; its thread count is fixed when the device starts.
      if (opencl_usable) add("opencl", Backend::opencl, v, all_cores);
    }
  }
  register_finddd_pca_benchmarks();
  register_finddd_peer_benchmarks();
}

}  // namespace weft::harness
