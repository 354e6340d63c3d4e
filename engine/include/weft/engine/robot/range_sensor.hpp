// The engine's view of a 1-D IR range sensor beside the gripper (seed 003 §IV-B): the arm sweeps it along a
// line and it reports the distance to the first surface along its beam at each sample.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace weft::engine {

struct RangeScan {
  std::vector<Eigen::Vector3d> sensor_positions;  // world frame, from the start of the line to its end
  std::vector<double> range_m;                    // NaN where the beam met nothing within range
};

class RangeSensor {
 public:
  virtual ~RangeSensor() = default;
  virtual double max_range_m() const = 0;
  // Sweeps from `from` to `to` with the beam along `beam_direction`, taking `samples` (≥ 2) readings.
  // Throws weft::Error for fewer samples, a zero beam direction or non-finite points.
  virtual RangeScan scan(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const Eigen::Vector3d& beam_direction,
                         int samples) = 0;
};

}  // namespace weft::engine
