// The 1-D IR range sensor of seed 003 §IV-B by Embree ray casting: one beam per sample along the swept line,
// into the ClothWorld as it is at the time of the scan, with seeded Gaussian range noise.
#pragma once

#include <cstdint>

#include "weft/engine/robot/range_sensor.hpp"
#include "weft/engine/robot/robot_clock.hpp"
#include "weft/hw_emul/action_durations.hpp"
#include "weft/hw_emul/cloth_world.hpp"

namespace weft::hw_emul {

struct RangeSensorModel {
  double min_range_m = 0.04;  // a short-range IR triangulation sensor (Sharp GP2Y0A-like): 4–30 cm
  double max_range_m = 0.30;
  double noise_sigma_m = 0.001;  // 0: exact ranges
};

class EmulatedRangeSensor final : public engine::RangeSensor {
 public:
  // World and clock must outlive the sensor. Scan k draws its noise from (seed, k, sample).
  EmulatedRangeSensor(const ClothWorld& world, engine::SimulatedClock& clock, std::uint64_t seed,
                      const RangeSensorModel& model = {}, const ActionDurations& durations = {});
  double max_range_m() const override { return model_.max_range_m; }
  engine::RangeScan scan(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const Eigen::Vector3d& beam_direction,
                         int samples) override;

 private:
  const ClothWorld* world_;
  engine::SimulatedClock* clock_;
  std::uint64_t seed_;
  std::uint64_t scans_ = 0;
  RangeSensorModel model_;
  ActionDurations durations_;
};

}  // namespace weft::hw_emul
