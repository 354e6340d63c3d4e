// Jaw gripper on cloth. The cloth follows the tool in small steps, one simulation frame each, so it swings
// and drapes on the way instead of being teleported; robot time is the arm's, not the frames'.
#include "weft/hw_emul/jaw_gripper.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "weft/core/error.hpp"

namespace weft::hw_emul {
namespace {

constexpr int frames_after_motion = 30;  // let the cloth catch up once the tool stops (0.5 s of physics)
constexpr float dropped_above_m = 0.1f;  // cloth let go this high above the table with nothing else holding it falls

}  // namespace

JawGripper::JawGripper(ClothWorld& world, KinematicArm& arm, engine::SimulatedClock& clock, FaultInjector* faults,
                       const JawGeometry& geometry, const ActionDurations& durations)
    : world_(&world),
      arm_(&arm),
      clock_(&clock),
      faults_(faults),
      geometry_(geometry),
      durations_(durations),
      opening_m_(geometry.max_opening_m) {
  require(geometry.max_opening_m > 0 && geometry.finger_length_m > 0 && geometry.finger_width_m > 0 &&
              geometry.max_step_m > 0 && geometry.max_step_rad > 0,
          ErrorCode::invalid_argument, "jaw gripper: sizes and step limits must be positive");
  arm.set_follower([this](const Eigen::Isometry3d& from, const Eigen::Isometry3d& to, bool motion_ends) {
    follow(from, to, motion_ends);
  });
}

std::vector<int> JawGripper::between_jaws(const Eigen::Isometry3f& tool) const {
  const Eigen::Isometry3f to_tool = tool.inverse();
  const auto& x = world_->simulation().positions();
  std::vector<int> inside;
  for (int i = 0; i < static_cast<int>(x.size()); ++i) {
    const Eigen::Vector3f p = to_tool * x[static_cast<std::size_t>(i)];
    if (std::abs(p.x()) <= 0.5f * static_cast<float>(opening_m_) &&
        std::abs(p.y()) <= 0.5f * geometry_.finger_width_m && p.z() <= 0 && p.z() >= -geometry_.finger_length_m) {
      inside.push_back(i);
    }
  }
  return inside;
}

// A double pick: the nearest particles of another garment, within reach of the fingertips, come along too.
std::vector<int> JawGripper::second_garment_near(const Eigen::Isometry3f& tool, const std::vector<int>& taken) const {
  std::set<int> held_garments;
  for (int p : taken) held_garments.insert(world_->garment_of(p));
  const auto& x = world_->simulation().positions();
  int other = 0;
  float nearest = geometry_.double_pick_reach_m;
  for (int i = 0; i < static_cast<int>(x.size()); ++i) {
    const float d = (x[static_cast<std::size_t>(i)] - tool.translation()).norm();
    if (d < nearest && held_garments.count(world_->garment_of(i)) == 0) nearest = d, other = world_->garment_of(i);
  }
  std::vector<int> extra;
  if (other == 0) return extra;
  for (int i = 0; i < static_cast<int>(x.size()); ++i) {
    if (world_->garment_of(i) == other &&
        (x[static_cast<std::size_t>(i)] - tool.translation()).norm() < nearest + geometry_.finger_width_m) {
      extra.push_back(i);
    }
  }
  return extra;
}

void JawGripper::hold(const std::vector<int>& particles, const Eigen::Isometry3f& tool) {
  const Eigen::Isometry3f to_tool = tool.inverse();
  for (int p : particles) {
    // Held where it lies between the jaws: pinching a coarse mesh onto the jaws' mid-plane would jerk
    // particles by up to half the opening and drag the whole cloth.
    const Eigen::Vector3f offset = to_tool * world_->simulation().positions()[static_cast<std::size_t>(p)];
    grip_.push_back({p, offset});
    held_.push_back(p);
    world_->simulation().attach(p, tool * offset);
  }
}

bool JawGripper::close() {
  clock_->advance(durations_.gripper_actuation_s, arm_->name() + ": close gripper");
  const Eigen::Isometry3f tool = arm_->tool_pose().cast<float>();
  std::vector<int> grasped = between_jaws(tool);
  opening_m_ = 0;
  if (grasped.empty()) return false;
  if (faults_ != nullptr && faults_->occurs(Fault::double_pick)) {
    const std::vector<int> extra = second_garment_near(tool, grasped);
    grasped.insert(grasped.end(), extra.begin(), extra.end());
  }
  hold(grasped, tool);
  opening_m_ = 2 * world_->parameters().thickness_m;  // the jaws stop on the pinched cloth
  slip_pending_ = faults_ != nullptr && faults_->occurs(Fault::grasp_slip);
  return true;
}

void JawGripper::open() {
  clock_->advance(durations_.gripper_actuation_s, arm_->name() + ": open gripper");
  for (int p : held_) world_->simulation().release(p);
  const bool dropped = falls_free(held_);
  held_.clear();
  grip_.clear();
  slip_pending_ = false;
  opening_m_ = geometry_.max_opening_m;
  if (dropped) world_->settle();  // it lands before anyone looks again, as it would while the robot waits
}

// Whether the released particles were high in the air and no other grip holds their garment.
bool JawGripper::falls_free(const std::vector<int>& released) const {
  const ClothSimulation& cloth = world_->simulation();
  const float table = std::isnan(world_->parameters().table_height_m) ? 0.0f : world_->parameters().table_height_m;
  const bool high = std::any_of(released.begin(), released.end(), [&](int p) {
    return cloth.positions()[static_cast<std::size_t>(p)].z() > table + dropped_above_m;
  });
  if (!high) return false;
  std::set<int> garments;
  for (int p : released) garments.insert(world_->garment_of(p));
  for (int i = 0; i < static_cast<int>(cloth.positions().size()); ++i) {
    if (cloth.attached(i) && garments.count(world_->garment_of(i)) != 0) return false;
  }
  return true;
}

// A motion takes one frame per step whether or not the jaws hold cloth, so the world's cloth goes on
// moving (falling, settling) for as long; the catch-up frames come once, when the whole motion ends.
void JawGripper::follow(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to, bool motion_ends) {
  const Eigen::Quaterniond q0(from.linear()), q1(to.linear());
  const double distance = (to.translation() - from.translation()).norm();
  const double angle = q0.angularDistance(q1);
  const int steps = std::max(
      1, static_cast<int>(std::ceil(std::max(distance / geometry_.max_step_m, angle / geometry_.max_step_rad))));
  const int catch_up = motion_ends ? frames_after_motion : 0;
  if (grip_.empty()) {  // nothing held: the cloth only goes on settling while the arm moves
    world_->step(steps + catch_up);
    return;
  }
  for (int s = 1; s <= steps; ++s) {
    const double t = static_cast<double>(s) / steps;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = q0.slerp(t, q1).toRotationMatrix();
    pose.translation() = (1 - t) * from.translation() + t * to.translation();
    if (slip_pending_ && 2 * s >= steps) {  // the injected slip: the cloth slides out half way
      for (int p : held_) world_->simulation().release(p);
      held_.clear();
      grip_.clear();
      slip_pending_ = false;
    }
    const Eigen::Isometry3f tool = pose.cast<float>();
    for (const Held& h : grip_) world_->simulation().attach(h.particle, tool * h.offset);
    world_->step(1);
  }
  world_->step(catch_up);
}

std::vector<int> JawGripper::held_objects() const {
  std::set<int> ids;
  for (int p : held_) ids.insert(world_->garment_of(p));
  return {ids.begin(), ids.end()};
}

engine::TactileReading JawGripper::read() const { return {!held_.empty(), static_cast<int>(held_.size())}; }

}  // namespace weft::hw_emul
