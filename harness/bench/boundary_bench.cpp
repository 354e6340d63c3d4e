// The whole boundary detection of one frame (seed 004 §IV; the target: ≤ 10 ms at 640×480): k = 3
// frames of hw_emul's cap-hanging scene, the ROI around the gripper, against the same run with the
// reference backends underneath. Rendering is outside the timed loop.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "weft/engine/boundary/boundary_component.hpp"
#include "weft/harness/bench/bench.hpp"
#include "weft/hw_emul/depth_renderer.hpp"
#include "weft/hw_emul/named_scenes.hpp"

namespace weft::harness {
namespace {

constexpr int cap_frames = 3;

struct CapInput {
  Image<float> frames;
  CameraIntrinsics camera;
  boundary::Roi roi;
};

CapInput cap_input() {
  const hw_emul::Scene scene = hw_emul::make_named_scene("cap-hanging", 1);
  const hw_emul::DepthRenderer renderer(scene);
  CapInput in{Image<float>(scene.camera.width, scene.camera.height, cap_frames), scene.camera, {}};
  for (int i = 0; i < cap_frames; ++i) {
    const hw_emul::RenderedFrame f = renderer.render(100 + static_cast<std::uint64_t>(i));
    for (int y = 0; y < f.depth_mm.height(); ++y)
      for (int x = 0; x < f.depth_mm.width(); ++x)
        in.frames.at(x, y, i) = f.depth_mm.at(x, y) == 0 ? NAN : 0.001f * f.depth_mm.at(x, y);
  }
  // The gripper is the scene's one prop; the ROI is a 0.3 m sphere around it, as the pipeline test uses.
  for (const hw_emul::SceneObject& o : scene.objects) {
    if (o.garment_id != 0) continue;
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (const Eigen::Vector3f& v : o.mesh.vertices) mean += v;
    const Eigen::Vector3f camera_m =
        scene.camera_to_world.inverse() * (mean / static_cast<float>(o.mesh.vertices.size()));
    in.roi = boundary::roi_around(camera_m.cast<double>(), 0.3, scene.camera);
  }
  return in;
}

// Rendered on first use, so registering the suites (every `weft bench`) stays cheap.
const CapInput& input() {
  static const CapInput in = cap_input();
  return in;
}

void detect(benchmark::State& state, Backend backend, int threads) {
  const CapInput* in = &input();
  ExecutionContext ctx;
  ctx.backend = backend;
  ctx.threads = threads;
  boundary::Detection d = boundary::detect(in->frames.view(), in->camera, in->roi, {}, ctx);  // warm-up
  for (auto _ : state) {
    d = boundary::detect(in->frames.view(), in->camera, in->roi, {}, ctx);
    benchmark::DoNotOptimize(d.contour.data());
  }
  state.counters["cycles"] = static_cast<double>(d.search.cycles.size());
  state.counters["found"] = d.chosen ? 1 : 0;
}

std::string name(const std::string& backend, int threads) {
  return "boundary_components/" + backend + "/640x480/cap-hanging_k3/threads:" + std::to_string(threads);
}

}  // namespace

void register_boundary_benchmarks() {
  benchmark::RegisterBenchmark(name("reference", 1).c_str(), detect, Backend::reference, 1)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  for (int threads : {1, 2})
    benchmark::RegisterBenchmark(name("simd", threads).c_str(), detect, Backend::simd, threads)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
}

}  // namespace weft::harness
