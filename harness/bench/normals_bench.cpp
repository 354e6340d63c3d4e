// Surface-normal benchmarks on a real Kinect frame (PCL's grabber test frame): weft's three backends against
// pcl::IntegralImageNormalEstimation in the same run, both methods, PCL's default parameters.
#include <benchmark/benchmark.h>

#include <pcl/features/integral_image_normal.h>
#include <pcl/point_types.h>

#include <filesystem>
#include <string>

#include "weft/harness/bench/bench.hpp"
#include "weft/harness/common/depth_input.hpp"
#include "weft/io/pcd_io.hpp"
#include "weft/io/pcl_convert.hpp"
#include "weft/kernels/normals.hpp"
#include "weft/kernels/registry.hpp"

namespace weft::harness {
namespace {

std::string frame_path() { return data_dir() + "/pcl/grabber_sequences/frame_20121214T142255.814212.pcd"; }

const char* method_name(normals::Method m) {
  return m == normals::Method::covariance ? "covariance" : "average_3d_gradient";
}

std::string name(const std::string& who, const OrganizedCloud& c, normals::Method m, int threads) {
  return "normals/" + who + "/" + std::to_string(c.width()) + "x" + std::to_string(c.height()) + "/" + method_name(m) +
         "/threads:" + std::to_string(threads);
}

const OrganizedCloud& frame() {
  static const OrganizedCloud cloud = io::read_pcd(frame_path());
  return cloud;
}

void set_counters(benchmark::State& state, const OrganizedCloud& c) {
  state.counters["pixels_per_second"] =
      benchmark::Counter(static_cast<double>(c.size()), benchmark::Counter::kIsIterationInvariantRate);
}

void weft_backend(benchmark::State& state, Backend backend, normals::Method method, int threads) {
  const OrganizedCloud& cloud = frame();
  normals::NormalParams params;
  params.method = method;
  Image<float> out(cloud.width(), cloud.height(), normals::normal_planes);
  ExecutionContext ctx;
  ctx.backend = backend;
  ctx.threads = threads;
  normals::compute(cloud, params, out.view(), ctx);  // warm-up: OpenCL builds its program on first use
  for (auto _ : state) {
    normals::compute(cloud, params, out.view(), ctx);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  set_counters(state, cloud);
}

// The peer, with the same parameters (PCL's defaults: smoothing 10, depth change factor 0.02); compute()
// includes its integral images, as weft's call does.
void pcl_peer(benchmark::State& state, normals::Method method) {
  const pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>(io::to_pcl(frame())));
  pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setNormalEstimationMethod(method == normals::Method::covariance ? estimation.COVARIANCE_MATRIX
                                                                             : estimation.AVERAGE_3D_GRADIENT);
  estimation.setMaxDepthChangeFactor(0.02f);
  estimation.setNormalSmoothingSize(10.0f);
  estimation.setInputCloud(cloud);
  pcl::PointCloud<pcl::Normal> out;
  for (auto _ : state) {
    estimation.compute(out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  set_counters(state, frame());
}

}  // namespace

// Without the recorded frame (WEFT_DATA_DIR elsewhere) there is nothing to time; the suite registers nothing.
void register_normals_benchmarks() {
  if (!std::filesystem::exists(frame_path())) return;
  const bool opencl_usable = backend_status(HotPath::normals, Backend::opencl).usable;
  const int all_cores = resolved_threads(ExecutionContext{});
  const OrganizedCloud& c = frame();
  for (const normals::Method m : {normals::Method::covariance, normals::Method::average_3d_gradient}) {
    benchmark::RegisterBenchmark(name("reference", c, m, 1).c_str(), weft_backend, Backend::reference, m, 1)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    for (int threads : {1, 2}) {
      benchmark::RegisterBenchmark(name("simd", c, m, threads).c_str(), weft_backend, Backend::simd, m, threads)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
    // POCL's CPU device runs on every core; its thread count is fixed when the device starts.
    if (opencl_usable) {
      benchmark::RegisterBenchmark(name("opencl", c, m, all_cores).c_str(), weft_backend, Backend::opencl, m, all_cores)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
    // PCL's IntegralImageNormalEstimation is single-threaded.
    benchmark::RegisterBenchmark(name("pcl", c, m, 1).c_str(), pcl_peer, m)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
}

}  // namespace weft::harness
