// Workcell cameras: a fresh Embree scene of the world per capture, since the cloth moves between frames.
#include "weft/hw_emul/workcell_camera.hpp"

#include "weft/core/error.hpp"

namespace weft::hw_emul {

WorkcellCamera::WorkcellCamera(const ClothWorld& world, const CameraIntrinsics& intrinsics,
                               const Eigen::Isometry3f& camera_to_world, std::uint64_t seed, FaultInjector* faults,
                               SensorModel model)
    : world_(&world),
      intrinsics_(intrinsics),
      pose_([camera_to_world] { return camera_to_world; }),
      next_seed_(seed),
      faults_(faults),
      model_(model) {
  validate(intrinsics);
}

WorkcellCamera::WorkcellCamera(const ClothWorld& world, const CameraIntrinsics& intrinsics, const engine::Arm& arm,
                               const Eigen::Isometry3f& tool_to_camera, std::uint64_t seed, FaultInjector* faults,
                               SensorModel model)
    : world_(&world),
      intrinsics_(intrinsics),
      pose_([&arm, tool_to_camera] { return Eigen::Isometry3f(arm.tool_pose().cast<float>() * tool_to_camera); }),
      next_seed_(seed),
      faults_(faults),
      model_(model) {
  validate(intrinsics);
}

RenderedFrame WorkcellCamera::capture_with_truth() {
  const std::uint64_t seed = next_seed_++;
  if (faults_ != nullptr && faults_->occurs(Fault::dropped_frame)) {
    throw Error(ErrorCode::device_failure, "camera: the frame was dropped (injected fault)");
  }
  SensorModel model = model_;
  if (faults_ != nullptr && faults_->occurs(Fault::noisy_frame)) {
    model.axial_a *= noisy_frames.axial_noise_factor;
    model.axial_b *= noisy_frames.axial_noise_factor;
  }
  return DepthRenderer(world_->scene(intrinsics_, pose_())).render(seed, model);
}

engine::RgbdFrame WorkcellCamera::capture() { return to_rgbd_frame(capture_with_truth(), intrinsics_); }

}  // namespace weft::hw_emul
