// The emulated RGB-D camera: Embree casts one ray per pixel into a Scene, and a Kinect-like sensor model
// turns the exact depth into what a structured-light sensor reports.
#pragma once

#include <cstdint>
#include <memory>

#include "weft/core/image.hpp"
#include "weft/engine/robot/rgbd_camera.hpp"
#include "weft/hw_emul/scene.hpp"

namespace weft::hw_emul {

// Kinect v1-like structured light. Defaults follow Nguyen, Izadi & Lovell (3DIMPVT 2012) for axial noise
// and Khoshelham & Elberink (Sensors 2012) for the disparity quantization.
struct SensorModel {
  bool enabled = true;               // false: exact depth, nothing missing but what no ray hits
  double baseline_m = 0.075;         // IR projector to IR camera, along the camera's +x
  double disparity_step_px = 0.125;  // the sensor reports disparity in 1/8 pixel steps; 0: unquantized
  double grazing_limit_deg = 78.0;   // surfaces seen more obliquely than this return nothing
  double min_range_m = 0.4;
  double max_range_m = 4.5;
  // Axial noise σ(z) = a + b·(z − c)² metres (Nguyen et al., eq. for the axial model).
  double axial_a = 0.0012, axial_b = 0.0019, axial_c = 0.4;
};

struct RenderedFrame {
  Image<std::uint16_t> depth_mm;  // what the sensor reports; 0 = no reading
  Image<float> true_depth_m;      // noise-free z, NaN where no surface
  Image<std::uint8_t> rgb;        // 3 planes
  Image<std::uint8_t> labels;     // plane 0: garment id (0 = none), plane 1: GarmentPart
  Image<float> uv;                // 2 planes, NaN off garments
};

// What an engine::RgbdCamera hands the engine from a rendered frame: the sensor's depth (mm) and colour.
engine::RgbdFrame to_rgbd_frame(RenderedFrame&& rendered, const CameraIntrinsics& camera);

class DepthRenderer {
 public:
  explicit DepthRenderer(const Scene& scene);
  ~DepthRenderer();
  DepthRenderer(const DepthRenderer&) = delete;
  DepthRenderer& operator=(const DepthRenderer&) = delete;

  // Deterministic: the same scene, seed and model give the same frame bit for bit, at any thread count.
  RenderedFrame render(std::uint64_t seed, const SensorModel& model = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// engine::RgbdCamera over a renderer: each capture draws the next seed.
class EmulatedRgbdCamera : public engine::RgbdCamera {
 public:
  EmulatedRgbdCamera(const Scene& scene, std::uint64_t seed, SensorModel model = {});
  CameraIntrinsics intrinsics() const override { return intrinsics_; }
  engine::RgbdFrame capture() override;

 private:
  DepthRenderer renderer_;
  CameraIntrinsics intrinsics_;
  std::uint64_t next_seed_;
  SensorModel model_;
};

}  // namespace weft::hw_emul
