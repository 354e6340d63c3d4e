// An RGB-D camera in the workcell: it renders the ClothWorld as it is at each capture, from a fixed base
// mount or from a wrist mount that moves with an arm, and drops or spoils frames when faults say so.
#pragma once

#include <cstdint>
#include <functional>

#include "weft/engine/robot/arm.hpp"
#include "weft/engine/robot/rgbd_camera.hpp"
#include "weft/hw_emul/cloth_world.hpp"
#include "weft/hw_emul/depth_renderer.hpp"
#include "weft/hw_emul/fault_injector.hpp"

namespace weft::hw_emul {

struct NoisyFrameModel {
  double axial_noise_factor = 5;  // a noisy frame's axial σ is this many times the sensor model's
};

class WorkcellCamera final : public engine::RgbdCamera {
 public:
  // A camera fixed at `camera_to_world` (camera frame: x right, y down, z forward).
  WorkcellCamera(const ClothWorld& world, const CameraIntrinsics& intrinsics, const Eigen::Isometry3f& camera_to_world,
                 std::uint64_t seed, FaultInjector* faults = nullptr, SensorModel model = {});
  // A camera on `arm`'s wrist, at `tool_to_camera` from its tool frame.
  WorkcellCamera(const ClothWorld& world, const CameraIntrinsics& intrinsics, const engine::Arm& arm,
                 const Eigen::Isometry3f& tool_to_camera, std::uint64_t seed, FaultInjector* faults = nullptr,
                 SensorModel model = {});

  CameraIntrinsics intrinsics() const override { return intrinsics_; }
  // Throws weft::Error(device_failure) for a dropped frame. Each capture, dropped or not, uses the next seed.
  engine::RgbdFrame capture() override;
  // The same, keeping the ground truth (labels, UV, noise-free depth) the engine never sees.
  RenderedFrame capture_with_truth();
  Eigen::Isometry3f pose() const { return pose_(); }

  NoisyFrameModel noisy_frames;

 private:
  const ClothWorld* world_;
  CameraIntrinsics intrinsics_;
  std::function<Eigen::Isometry3f()> pose_;
  std::uint64_t next_seed_;
  FaultInjector* faults_;
  SensorModel model_;
};

}  // namespace weft::hw_emul
