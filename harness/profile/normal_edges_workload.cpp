// `weft profile normal_edges`: normal-based edges (seed 004 §IV-A.1) of the frame seen three times with its
// own sensor-like noise each, spatial radius 1, as the opening detector smooths a short burst of frames.
#include <memory>

#include "weft/harness/common/depth_input.hpp"
#include "weft/harness/profile/profile.hpp"
#include "weft/kernels/normal_edges.hpp"

namespace weft::harness {
namespace {

constexpr int frame_count = 3;

// A Kinect-like camera (525 px focal length) centred on the frame.
CameraIntrinsics frame_camera(ConstImageView<std::uint16_t> depth) {
  CameraIntrinsics camera;
  camera.width = depth.width;
  camera.height = depth.height;
  camera.cx = 0.5 * depth.width;
  camera.cy = 0.5 * depth.height;
  return camera;
}

}  // namespace

Workload normal_edges_workload(ConstImageView<std::uint16_t> depth, const ExecutionContext& ctx) {
  auto frames = std::make_shared<Image<float>>(noisy_depth_sequence(depth, frame_count, 4));
  auto edges = std::make_shared<Image<std::uint8_t>>(depth.width, depth.height);
  const CameraIntrinsics camera = frame_camera(depth);
  const normal_edges::Params params;
  Workload workload;
  workload.iteration = [frames, edges, camera, params, ctx] {
    normal_edges::detect(ConstImageView<float>(frames->view()), camera, params, edges->view(), ctx);
  };
  workload.pixels = static_cast<double>(depth.pixel_count()) * frame_count;
  workload.bytes = workload.pixels * sizeof(float) + static_cast<double>(depth.pixel_count());  // one byte out
  return workload;
}

}  // namespace weft::harness
