// The regrasp sequence of seed 004 §V-B for a knit cap lying on the table: the PCA pick-up grasp (eq. 6) by
// the hand its orientation vector chooses, the cap held up before the view camera, its opening's boundary
// detected over consecutive looks (the stability term E_dist, eq. 3), the boundary grasp (eqs. 1–5) by the
// free hand, and a check by the sensors that the rim is held. Perception is timed in wall milliseconds;
// every motion, and the camera's frames, are charged to the robot's clock.
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "weft/engine/boundary/boundary_component.hpp"
#include "weft/engine/boundary/boundary_grasp.hpp"
#include "weft/engine/boundary/pickup_grasp.hpp"
#include "weft/engine/robot/garment_robot.hpp"
#include "weft/engine/tasks/task_log.hpp"
#include "weft/kernels/backend.hpp"

namespace weft::engine {

struct CoatCheckParams {
  boundary::PickupParams pickup;  // its opening_heading is the user's decision, as in §V-B.2
  boundary::Params detection;
  boundary::GraspParams grasp;  // its left_hand is set to the free hand's; max_elevation_deg as below
  double lift_m = 0.3;
  int frames_per_look = 3;  // depth frames averaged per detection: §IV-A's temporal smoothing
  // §V-B.2 brings the held cap "into a desirable position for visual observation": the holding arm turns it
  // about the gripper axis to these angles (degrees from the pick, in turn) until a look finds the opening.
  std::vector<double> viewpoints_deg{0, 60, -60, 120, -120, 180};
  int looks = 4;           // consecutive detections the segment is chosen over (eq. 3), once it is found
  int min_detections = 2;  // the boundary is perceived when at least this many looks find it, the last one among them
  double camera_hz = 30;   // the depth camera's frame rate: each look takes frames_per_look / camera_hz of robot time
  double roi_radius_m = 0.3;  // §IV-C: the region of interest is a sphere this wide around the holding gripper
  // The jaws' fingertips go this far past the rim along the approach, so that the rim lies between the 4 cm
  // long jaws (the paper's 7 cm is its Shadow hand's reach, thumb inside the opening).
  double rim_reach_m = 0.02;
  // "The thumb reaches into the opening while the other fingers grasp it from outside": the inner jaw goes
  // this far inside the rim, the jaws' middle outside it, so that they close on the near side alone.
  double thumb_inside_m = 0.01;
  // Approach elevations above the table plane tried in turn until the free arm reaches the pose. The paper
  // limits its PA-10's approach to 20° for a relaxed elbow with the opening facing sideways; hw_emul's cap
  // hangs opening down, so the jaws reach up into it first.
  std::vector<double> approach_elevations_deg{90, 60, 40, 20};
  double held_rim_m = 0.03;  // the check: the opening, seen again, passes this near the jaws' rim point
  int max_frame_retries = 5;
  int max_motion_retries = 3;  // a pick-up interrupted by an IK failure is tried again this many times
};

struct CoatCheckResult {
  // "picked", "boundary_perceived", "boundary_regrasp": those reached, in order (the loop stops at a failure,
  // as §V-B.3 aborted a trial whose subtask failed).
  std::vector<StageVerdict> verdicts;
  std::vector<RobotLoopEvent> events;
  std::map<std::string, std::vector<double>> perception_ms;  // per perception stage: wall ms of each call
  int pick_arm = -1, regrasp_arm = -1;
  int detections = 0;                            // of the `looks` at the chosen viewpoint, those that found it
  double viewpoint_deg = 0;                      // the turn at which the opening was found
  std::vector<Eigen::Vector3d> boundary_world;   // the last look's 3D polygon, world frame
  std::optional<boundary::BoundaryGrasp> grasp;  // the boundary grasp made, world frame
  bool rim_held() const;                         // every stage of §V-B passed
};

// §V-B.2: "the grasping hand is chosen depending on the orientation vector": the arm on whose side (world x,
// arm 0 the left) −v_1 points, so that the wrist stays on its own side and the two hands cover every angle.
int pickup_hand(const boundary::PickupGrasp& grasp);

// Throws weft::Error for a robot with fewer than two arms or bad parameters; faults beyond the retries
// end the loop with a failed stage rather than by throwing.
CoatCheckResult run_coat_check(GarmentRobot& robot, const CoatCheckParams& params = {},
                               const ExecutionContext& ctx = {});

}  // namespace weft::engine
