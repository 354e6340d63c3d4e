// Tool poses shared by the robot loop and the robots that implement GarmentRobot (garment_robot.hpp).
#include "weft/engine/robot/garment_robot.hpp"

#include <numbers>

namespace weft::engine {

Eigen::Isometry3d pointing_down(const Eigen::Vector3d& point, double jaw_yaw_rad) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = point;
  pose.linear() = (Eigen::AngleAxisd(jaw_yaw_rad, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  return pose;
}

}  // namespace weft::engine
