// Distance-field ICP benchmarks: rigid ICP of a 10k-vertex source onto a 20k-triangle target, 30
// iterations with the field precomputed, in weft's three backends, against PCL's IterativeClosestPoint
// (kd-tree on the target's vertices) and against ICP with exact closest points (Embree) in the same run;
// and the 128³ fast-sweeping field of the target. Every ICP benchmark reports how far its final pose is from
// exact-closest-point ICP's (deg_from_exact, mm_from_exact) and from the known answer.
#include <benchmark/benchmark.h>

#include <numbers>
#include <string>

#include "weft/engine/registration/exact_closest_points.hpp"
#include "weft/engine/registration/fast_sweeping.hpp"
#include "weft/engine/registration/rigid_icp.hpp"
#include "weft/harness/bench/bench.hpp"
#include "weft/harness/bench/icp_registration_case.hpp"
#include "weft/kernels/registry.hpp"

namespace weft::harness {
namespace {

constexpr int iterations = 30;
constexpr int field_resolution = 128;
constexpr float field_padding_m = 0.1f;
constexpr double max_correspondence_m = 1.0;  // every pair counts, for PCL as for weft

struct Setup {
  IcpRegistrationCase workload = icp_registration_case(7, 10 * std::numbers::pi / 180, 0.03);
  DistanceField field =
      engine::fast_sweeping_field(workload.target, grid_around(workload.target, field_resolution, field_padding_m));
  engine::ExactClosestPoints exact{workload.target};
  RigidTransform exact_pose = engine::rigid_icp(exact, workload.source, RigidTransform{}, options()).transform;

  static engine::IcpOptions options() {
    engine::IcpOptions o;
    o.max_iterations = iterations;
    o.min_rotation_change_rad = 0;  // exactly `iterations` iterations
    o.min_translation_change_m = 0;
    return o;
  }
};

const Setup& setup() {
  static const Setup s;
  return s;
}

void set_counters(benchmark::State& state, const RigidTransform& pose) {
  const Setup& s = setup();
  const RigidTransform truth{s.workload.motion.rotation.transpose(),
                             -(s.workload.motion.rotation.transpose() * s.workload.motion.translation)};
  state.counters["deg_from_exact"] =
      engine::rotation_angle_between(pose.rotation, s.exact_pose.rotation) * 180 / std::numbers::pi;
  state.counters["mm_from_exact"] = (pose.translation - s.exact_pose.translation).norm() * 1e3;
  state.counters["deg_from_truth"] =
      engine::rotation_angle_between(pose.rotation, truth.rotation) * 180 / std::numbers::pi;
  state.counters["mm_from_truth"] = (pose.translation - truth.translation).norm() * 1e3;
  state.counters["vertices_per_second"] = benchmark::Counter(static_cast<double>(s.workload.source.size()) * iterations,
                                                             benchmark::Counter::kIsIterationInvariantRate);
}

void weft_backend(benchmark::State& state, Backend backend, int threads) {
  const Setup& s = setup();
  ExecutionContext ctx;
  ctx.backend = backend;
  ctx.threads = threads;
  RigidTransform pose =
      engine::rigid_icp(s.field, s.workload.source, RigidTransform{}, Setup::options(), ctx).transform;
  for (auto _ : state) {
    pose = engine::rigid_icp(s.field, s.workload.source, RigidTransform{}, Setup::options(), ctx).transform;
    benchmark::DoNotOptimize(pose);
  }
  set_counters(state, pose);
}

void exact_peer(benchmark::State& state, int threads) {
  const Setup& s = setup();
  RigidTransform pose;
  for (auto _ : state) {
    pose = engine::rigid_icp(s.exact, s.workload.source, RigidTransform{}, Setup::options(), threads).transform;
    benchmark::DoNotOptimize(pose);
  }
  set_counters(state, pose);
}

void pcl_peer(benchmark::State& state) {
  const Setup& s = setup();
  RigidTransform pose;
  for (auto _ : state) {
    pose = pcl_icp(s.workload.source, s.workload.target.vertices, iterations, max_correspondence_m);
    benchmark::DoNotOptimize(pose);
  }
  set_counters(state, pose);
}

void fast_sweeping(benchmark::State& state, int threads) {
  const Setup& s = setup();
  const GridSpec grid = grid_around(s.workload.target, field_resolution, field_padding_m);
  engine::FastSweepingOptions options;
  options.threads = threads;
  for (auto _ : state) {
    DistanceField field = engine::fast_sweeping_field(s.workload.target, grid, options);
    benchmark::DoNotOptimize(field.distance_m.data());
  }
  state.counters["grid_points_per_second"] =
      benchmark::Counter(static_cast<double>(grid.point_count()), benchmark::Counter::kIsIterationInvariantRate);
}

std::string name(const std::string& who, int threads) {
  return "icp/" + who + "/10k/iterations:" + std::to_string(iterations) + "/threads:" + std::to_string(threads);
}

}  // namespace

void register_icp_benchmarks() {
  const int all_cores = resolved_threads(ExecutionContext{});
  benchmark::RegisterBenchmark(name("reference", 1).c_str(), weft_backend, Backend::reference, 1)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  for (int threads : {1, 2}) {
    benchmark::RegisterBenchmark(name("simd", threads).c_str(), weft_backend, Backend::simd, threads)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  if (backend_status(HotPath::icp, Backend::opencl).usable) {
    benchmark::RegisterBenchmark(name("opencl", all_cores).c_str(), weft_backend, Backend::opencl, all_cores)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  benchmark::RegisterBenchmark(name("embree_exact", 2).c_str(), exact_peer, 2)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark(name("pcl", 1).c_str(), pcl_peer)->Unit(benchmark::kMillisecond)->UseRealTime();
  for (int threads : {1, 2}) {
    benchmark::RegisterBenchmark(
        ("icp/fast_sweeping/128x128x128/triangles:20k/threads:" + std::to_string(threads)).c_str(), fast_sweeping,
        threads)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
}

}  // namespace weft::harness
