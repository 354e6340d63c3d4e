// Seed 000's Table 2 peers: PCL's FPFHEstimationOMP and SHOTEstimationOMP (radius 5 cm as in the paper's
// footnote 4, 2 threads, organized-neighbour search) on the Table 2 frame, with weft's normals as their input
// normals. FPFH runs dense: on a subset of points it still computes the point histograms of the whole union
// of their neighbourhoods, so a subset time does not extrapolate. SHOT's cost is linear in the points it
// describes, so it runs on a fixed 1-in-64 subset and its frame time is extrapolated (the row's label says so).
#include <benchmark/benchmark.h>

#include <pcl/features/fpfh_omp.h>
#include <pcl/features/shot_omp.h>
#include <pcl/point_types.h>
#include <pcl/search/organized.h>

#include <limits>
#include <string>

#include "weft/harness/bench/bench.hpp"
#include "weft/harness/common/finddd_frame.hpp"
#include "weft/kernels/normals.hpp"

namespace weft::harness {
namespace {

constexpr float support_radius_m = 0.05f;
constexpr int peer_threads = 2;
constexpr int shot_subset_step = 64;

struct PclFrame {
  pcl::PointCloud<pcl::PointXYZ>::Ptr points{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::Normal>::Ptr normals{new pcl::PointCloud<pcl::Normal>};
  pcl::IndicesPtr described{new pcl::Indices};  // every point with a normal, row by row
};

// The paper filtered NaN points out "as advised in the documentation"; in an organized cloud that means a
// point without a normal becomes NaN, so it is neither described nor anybody's neighbour.
PclFrame pcl_frame() {
  const NormalFrame& f = table2_frame();
  const int w = f.cloud.width(), h = f.cloud.height();
  PclFrame out;
  out.points->resize(static_cast<std::size_t>(w) * h);
  out.points->width = static_cast<std::uint32_t>(w);
  out.points->height = static_cast<std::uint32_t>(h);
  out.points->is_dense = false;
  out.normals->resize(out.points->size());
  out.normals->width = out.points->width;
  out.normals->height = out.points->height;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const bool described = normals::has_normal(f.normals.view(), u, v);
      (*out.points)[i] = described ? pcl::PointXYZ(f.cloud.x.at(u, v), f.cloud.y.at(u, v), f.cloud.z.at(u, v))
                                   : pcl::PointXYZ(nan, nan, nan);
      (*out.normals)[i] =
          pcl::Normal(f.normals.at(u, v, 0), f.normals.at(u, v, 1), f.normals.at(u, v, 2), f.normals.at(u, v, 3));
      if (described) out.described->push_back(static_cast<pcl::index_t>(i));
    }
  }
  return out;
}

std::string name(const std::string& peer, const std::string& variant) {
  return "finddd/" + peer + "/" + std::to_string(table2_width) + "x" + std::to_string(table2_height) + "/r:5cm" +
         variant + "/threads:" + std::to_string(peer_threads);
}

// descriptors: the frame's; timed: those computed per iteration. frame_s extrapolates to the whole frame.
void set_descriptor_counters(benchmark::State& state, double descriptors, double timed) {
  using C = benchmark::Counter;
  state.counters["descriptors"] = C(descriptors);
  state.counters["timed_descriptors"] = C(timed);
  state.counters["s_per_descriptor"] = C(timed, C::kIsIterationInvariantRate | C::kInvert);
  state.counters["frame_s"] = C(timed / descriptors, C::kIsIterationInvariantRate | C::kInvert);
}

template <typename Estimation>
void configure(Estimation& estimation, const PclFrame& frame) {
  estimation.setInputCloud(frame.points);
  estimation.setInputNormals(frame.normals);
  estimation.setSearchMethod(
      pcl::search::OrganizedNeighbor<pcl::PointXYZ>::Ptr(new pcl::search::OrganizedNeighbor<pcl::PointXYZ>));
  estimation.setRadiusSearch(support_radius_m);
  estimation.setNumberOfThreads(peer_threads);
}

void fpfh_dense(benchmark::State& state) {
  const PclFrame frame = pcl_frame();
  pcl::FPFHEstimationOMP<pcl::PointXYZ, pcl::Normal, pcl::FPFHSignature33> estimation;
  configure(estimation, frame);
  estimation.setIndices(frame.described);
  pcl::PointCloud<pcl::FPFHSignature33> out;
  for (auto _ : state) {
    estimation.compute(out);
    benchmark::DoNotOptimize(out.data());
  }
  const auto n = static_cast<double>(frame.described->size());
  set_descriptor_counters(state, n, n);
}

void shot_subset(benchmark::State& state) {
  const PclFrame frame = pcl_frame();
  pcl::IndicesPtr subset(new pcl::Indices);
  for (std::size_t i = 0; i < frame.described->size(); i += shot_subset_step) subset->push_back((*frame.described)[i]);
  pcl::SHOTEstimationOMP<pcl::PointXYZ, pcl::Normal, pcl::SHOT352> estimation;
  configure(estimation, frame);
  estimation.setIndices(subset);
  pcl::PointCloud<pcl::SHOT352> out;
  for (auto _ : state) {
    estimation.compute(out);
    benchmark::DoNotOptimize(out.data());
  }
  set_descriptor_counters(state, static_cast<double>(frame.described->size()), static_cast<double>(subset->size()));
  state.SetLabel("1 in " + std::to_string(shot_subset_step) +
                 " points timed; frame_s extrapolates linearly to every point with a normal");
}

}  // namespace

// A dense FPFH frame takes about a minute: past --min-time after one iteration, so one per repetition.
void register_finddd_peer_benchmarks() {
  benchmark::RegisterBenchmark(name("pcl-fpfh", "").c_str(), fpfh_dense)->Unit(benchmark::kSecond)->UseRealTime();
  benchmark::RegisterBenchmark(name("pcl-shot", "/subset:1of" + std::to_string(shot_subset_step)).c_str(), shot_subset)
      ->Unit(benchmark::kSecond)
      ->UseRealTime();
}

}  // namespace weft::harness
