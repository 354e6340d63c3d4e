// The robot loop for one garment from a pile (seed 002 §VII): capture the pile, select and try grasps with
// the depth-difference check and at most 3 retries, regrasp its lowest point with the other arm and let
// the pick arm go, hold the garment up before the view camera and show it from the viewpoints Active Random
// Forests ask for, regrasp at the estimated grasp point, lay the garment flat, spread and fold it. Perception is timed
// in wall milliseconds; every robot motion is charged to the robot's SimulatedClock, and the loop records which clock
// entries each robot stage charged.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "weft/engine/pickup/grasp_attempts.hpp"
#include "weft/engine/pickup/pile_pickup.hpp"
#include "weft/engine/recognition/arf_model.hpp"
#include "weft/engine/robot/garment_robot.hpp"
#include "weft/engine/spreading/spreading_plan.hpp"
#include "weft/engine/tasks/task_log.hpp"
#include "weft/kernels/arf.hpp"

namespace weft::engine {

struct RobotLoopParams {
  PileGraspParams pickup;  // its `reachable` is replaced by the pick arm's inverse kinematics
  GraspCheckParams grasp_check;
  int pick_arm = 0;  // picks from the pile; the other arm regrasps
  double lift_m = 0.5;
  int max_frame_retries = 5;   // captures after a dropped frame before giving up
  int max_motion_retries = 3;  // an action interrupted by an IK failure is tried again this many times
  int max_restarts = 3;        // times the unfolding starts again: the garment lost, or laid not unfolded
  // Seed 002 §VIII's fail-safe: laid with a larger deformation from its template than this (Algorithm 2's
  // first look), the garment was not unfolded and is unfolded again. Laid flat by their desired points,
  // hw_emul's towels, shorts and T-shirts deform 3–7 cm; laid by a diagonal, a leg and the crotch, or the
  // waist's sides, 10–22 cm (tests/pipeline/laid_deformation_test.cpp).
  double unfolded_max_deformation_m = 0.09;
  double lay_flat_height_m = 0.6;
  double max_stretch_width_m = 0.7;  // as wide as the robot's folding area allows beside the pile
  int contour_points = 240;          // N_c of the laid garment's contour C_g (seed 002 §VII-B)
  SpreadingParams spreading;         // Algorithm 2
  int max_spreading_steps = 3;       // seed 002 §VII-B: "the spreading process is executed at most three times"
  double min_stroke_m = 0.01;        // a shorter stroke sweeps nothing: eqs. (8)–(9) give none when v_m points at p_g
};

// A regrasp of a hanging garment's lowest point puts the fingertips this far below it, so that the tip is
// between the jaws rather than at their edge.
inline constexpr double lowest_point_reach_m = 0.02;

// What the loop knows about garments: the trained forests and their class names. The first sees the garment
// hanging from its lowest point: classes "type/lowest point", its grasp point the first desired point. The
// second sees it hanging from that point: classes the types, its grasp point the second desired point.
struct GarmentKnowledge {
  const ArfModel* model = nullptr;
  const arf::ValidForest* forest = nullptr;
  std::vector<std::string> class_names;
  const ArfModel* second_model = nullptr;
  const arf::ValidForest* second_forest = nullptr;
  std::vector<std::string> second_class_names;
  // Seed 002 §V's templates: per garment type (the class name before '/'), the contour C_t of a spread-out
  // garment of that type, closed and counter-clockwise, in metres and any pose. A type without one is not
  // spread.
  std::map<std::string, Contour2> spread_templates;
};

// Folds per garment type (seed 002 §VII-B: 2 for towels, shorts and trousers, 3 for T-shirts and shirts;
// other types are folded as shirts, an assumption).
int folds_for(const std::string& garment_type);

// The clock entries [first, end) of robot.clock().log() that one robot stage charged.
struct RobotStageSpan {
  std::string stage;  // the robot stage's name in bench_results/latency_budgets.json
  std::size_t first = 0, end = 0;
};

struct RobotLoopResult {
  // The stages, in seed 002's order: "pick_up" (§III), "unfolding" (§IV: views, regrasps, lay flat),
  // "spreading" (§V) and "folding" (§VI). In the order the stages ran. After a failed stage the loop goes on where the
  // garment allows it (a deformed garment can still be folded), so later stages are judged too; it stops when it
  // cannot.
  std::vector<StageVerdict> verdicts;
  std::map<std::string, std::vector<double>> perception_ms;  // per perception stage: wall ms of each call
  std::vector<RobotStageSpan> spans;
  std::vector<RobotLoopEvent> events;
  std::string garment_class;  // the forest's estimate
  int pick_attempts = 0, unreachable = 0, frames_dropped = 0, lost_garment = 0, ik_interruptions = 0;
  int deformed_lays = 0;  // lays judged not unfolded (unfolded_max_deformation_m), each unfolded again
  int views = 0, spreading_steps = 0, folds = 0;
  double deformation_m = -1;  // the last spreading analysis's largest deformation; -1 when none was seen

  // The engine's own verdict on the task: the garment was picked up and the folding stage confirmed every
  // fold by perception (a lay that unfolding or spreading judged short of its bound may still be folded).
  bool folded() const;
  double robot_s(const std::string& stage, const SimulatedClock& clock) const;  // summed over its spans
  int actions(const std::string& stage) const;  // spans of the stage that charged robot time
};

// Runs the loop on `robot` until the garment is folded, or until a stage cannot go on (its verdict says
// why; faults beyond the retries end the loop this way rather than by throwing). Throws
// weft::Error for bad parameters, a robot with fewer than two arms or knowledge without a forest.
RobotLoopResult run_garment_loop(GarmentRobot& robot, const GarmentKnowledge& knowledge,
                                 const RobotLoopParams& params = {}, const ExecutionContext& ctx = {});

}  // namespace weft::engine
