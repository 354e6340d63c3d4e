// hw_emul benchmarks: rendering an RGB-D frame with Embree, and XPBD cloth steps, against issue 5's targets
// (a 50k-triangle frame ≤ 10 ms; one step of a 5k-node garment ≤ 5 ms; settling a dropped 3k-node garment
// ≤ 2 s wall), pile-3 rendered with its garments faceted and smooth (Embree's subdivision surface: the
// scene's build and a Kinect frame), and the emulated arms' inverse kinematics (KDL), which every robot
// action runs. No reference or peer computes these, so the figures stand alone.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "weft/harness/bench/bench.hpp"
#include "weft/hw_emul/cloth_scenarios.hpp"
#include "weft/hw_emul/depth_renderer.hpp"
#include "weft/hw_emul/kinematic_arm.hpp"
#include "weft/hw_emul/named_scenes.hpp"
#include "weft/kernels/backend.hpp"

namespace weft::harness {
namespace {

hw_emul::Garment garment_with_nodes(hw_emul::GarmentType type, float spacing_m) {
  hw_emul::GarmentOptions options;
  options.vertex_spacing_m = spacing_m;
  return hw_emul::make_garment(type, 1, options);
}

hw_emul::Scene dense_table_scene(float spacing_m) {
  hw_emul::Scene scene = hw_emul::make_named_scene("tshirt-table", 1);
  scene.objects.resize(1);  // keep the table, replace the garment by a finer one
  scene.garment_types.clear();
  hw_emul::add_garment(scene, garment_with_nodes(hw_emul::GarmentType::tshirt, spacing_m),
                       Eigen::Isometry3f(Eigen::Translation3f(0, -0.35f, 0.004f)));
  return scene;
}

std::string thousands(std::size_t n) { return std::to_string((n + 500) / 1000) + "k"; }

void render(benchmark::State& state, float spacing_m) {
  const hw_emul::Scene scene = dense_table_scene(spacing_m);
  const hw_emul::DepthRenderer renderer(scene);
  std::uint64_t seed = 0;
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(++seed).depth_mm.data());
  state.counters["pixels_per_second"] =
      benchmark::Counter(640.0 * 480.0, benchmark::Counter::kIsIterationInvariantRate);
}

// pile-3 seed 2, settled once per process (a few seconds of cloth simulation), its garments smooth or not.
hw_emul::Scene pile_scene(bool smooth) {
  static const hw_emul::Scene pile = hw_emul::make_named_scene("pile-3", 2);
  hw_emul::Scene scene = pile;
  if (smooth) hw_emul::smooth_garments(scene);
  return scene;
}

void render_pile(benchmark::State& state, bool smooth) {
  const hw_emul::DepthRenderer renderer(pile_scene(smooth));
  std::uint64_t seed = 0;
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(++seed).depth_mm.data());
  state.counters["pixels_per_second"] =
      benchmark::Counter(640.0 * 480.0, benchmark::Counter::kIsIterationInvariantRate);
}

void build_pile(benchmark::State& state, bool smooth) {
  const hw_emul::Scene scene = pile_scene(smooth);
  for (auto _ : state) {
    const hw_emul::DepthRenderer renderer(scene);  // Embree's BVH, and for smooth cloth its tessellation
    benchmark::ClobberMemory();
  }
}

void cloth_step(benchmark::State& state, float spacing_m) {
  const hw_emul::Garment g = garment_with_nodes(hw_emul::GarmentType::sweater, spacing_m);
  hw_emul::ClothSimulation sim(g.mesh, hw_emul::ClothParameters{});
  sim.attach(g.landmarks.at("right_sleeve_end"),
             g.mesh.vertices[g.landmarks.at("right_sleeve_end")] + Eigen::Vector3f(0, 0, 1));
  for (auto _ : state) sim.step();
}

void cloth_settle(benchmark::State& state, float spacing_m) {
  const std::vector<hw_emul::Garment> g{garment_with_nodes(hw_emul::GarmentType::tshirt, spacing_m)};
  std::uint64_t seed = 0;
  for (auto _ : state) benchmark::DoNotOptimize(hw_emul::drop_and_crumple(g, ++seed).front().mesh.vertices.data());
}

// IK of reachable poses: FK of seeded joints within the limits, solved from the arm's current joints.
void inverse_kinematics(benchmark::State& state, bool dual_arm) {
  engine::SimulatedClock clock;
  hw_emul::DualArmRobot robot = hw_emul::make_dual_arm_robot(clock);
  std::unique_ptr<hw_emul::KinematicArm> wam = hw_emul::make_single_arm(clock);
  const hw_emul::KinematicArm& arm = dual_arm ? *robot.left : *wam;
  std::vector<Eigen::Isometry3d> poses;
  Eigen::VectorXd q = arm.joints();
  for (int k = 0; k < 16; ++k) {
    q[k % q.size()] += 0.15;  // a walk near home, inside the limits
    poses.push_back(arm.forward_kinematics(q));
  }
  std::size_t next = 0;
  for (auto _ : state) benchmark::DoNotOptimize(arm.inverse_kinematics(poses[next++ % poses.size()]));
}

}  // namespace

void register_hw_emul_benchmarks() {
  const float render_spacing = 0.0052f, step_spacing = 0.0135f, settle_spacing = 0.0155f;
  const std::size_t triangles = dense_table_scene(render_spacing).objects.back().mesh.triangles.size();
  const std::size_t step_nodes = garment_with_nodes(hw_emul::GarmentType::sweater, step_spacing).mesh.vertices.size();
  const std::size_t settle_nodes =
      garment_with_nodes(hw_emul::GarmentType::tshirt, settle_spacing).mesh.vertices.size();
  const int cores = resolved_threads(ExecutionContext{});
  benchmark::RegisterBenchmark(
      ("render/embree/640x480/triangles:" + thousands(triangles) + "/threads:" + std::to_string(cores)).c_str(), render,
      render_spacing)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  for (const bool smooth : {false, true}) {
    const std::string surface = smooth ? "pile-3:smooth" : "pile-3:faceted";
    benchmark::RegisterBenchmark(("render/embree/640x480/" + surface + "/threads:" + std::to_string(cores)).c_str(),
                                 render_pile, smooth)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("render-build/embree/" + surface + "/threads:1").c_str(), build_pile, smooth)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  benchmark::RegisterBenchmark(("cloth/xpbd/step/nodes:" + thousands(step_nodes) + "/threads:1").c_str(), cloth_step,
                               step_spacing)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark(("cloth/xpbd/drop-settle/nodes:" + thousands(settle_nodes) + "/threads:1").c_str(),
                               cloth_settle, settle_spacing)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->Iterations(2);
  benchmark::RegisterBenchmark("arm/kdl-lma/ik/motoman:6dof/threads:1", inverse_kinematics, true)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("arm/kdl-lma/ik/wam:7dof/threads:1", inverse_kinematics, false)
      ->Unit(benchmark::kMicrosecond);
}

}  // namespace weft::harness
