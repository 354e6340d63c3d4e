// IR range scans by ray casting.
#include "weft/hw_emul/ir_range_sensor.hpp"

#include <cmath>
#include <limits>
#include <random>

#include "weft/core/error.hpp"
#include "weft/hw_emul/ray_caster.hpp"

namespace weft::hw_emul {

EmulatedRangeSensor::EmulatedRangeSensor(const ClothWorld& world, engine::SimulatedClock& clock, std::uint64_t seed,
                                         const RangeSensorModel& model, const ActionDurations& durations)
    : world_(&world), clock_(&clock), seed_(seed), model_(model), durations_(durations) {
  require(model.min_range_m >= 0 && model.max_range_m > model.min_range_m && model.noise_sigma_m >= 0,
          ErrorCode::invalid_argument, "range sensor: needs 0 ≤ min range < max range and a non-negative noise");
}

engine::RangeScan EmulatedRangeSensor::scan(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                            const Eigen::Vector3d& beam_direction, int samples) {
  require(samples >= 2, ErrorCode::invalid_argument, "range scan: needs at least 2 samples");
  require(from.allFinite() && to.allFinite() && beam_direction.allFinite() && beam_direction.norm() > 1e-9,
          ErrorCode::invalid_argument, "range scan: needs finite end points and a non-zero beam direction");
  clock_->advance(durations_.ir_scan_s, "ir range scan");
  const RayCaster caster(world_->scene(CameraIntrinsics{}, Eigen::Isometry3f::Identity()));
  const Eigen::Vector3f beam = beam_direction.normalized().cast<float>();
  std::mt19937_64 random(seed_ ^ (0x9E3779B97F4A7C15ULL * ++scans_));
  std::normal_distribution<double> noise(0.0, 1.0);
  engine::RangeScan scan;
  for (int s = 0; s < samples; ++s) {
    const double t = static_cast<double>(s) / (samples - 1);
    const Eigen::Vector3d position = (1 - t) * from + t * to;
    const RayHit hit = caster.cast(position.cast<float>(), beam, static_cast<float>(model_.max_range_m));
    double range = std::numeric_limits<double>::quiet_NaN();
    const double n = noise(random);  // drawn for every sample, so a miss does not shift later samples' noise
    if (hit.found && hit.t >= model_.min_range_m) range = hit.t + model_.noise_sigma_m * n;
    scan.sensor_positions.push_back(position);
    scan.range_m.push_back(range);
  }
  return scan;
}

}  // namespace weft::hw_emul
