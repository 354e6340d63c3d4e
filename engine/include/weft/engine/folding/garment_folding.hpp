// The folding stage of the robot loop (seed 002 §VI): estimate the spread garment's pose by its polygonal
// model, plan the type's folds from the model's landmarks, and for each fold grasp the flap at the model's
// vertices, g-fold it across the line, release it low, and check the result by perception: the garment's
// new region must overlap the folded model's shape (the model folded across the line, Fig. 11), placed where
// it overlaps most near the folded model's match (fold_check.hpp), by at least `min_overlap` (intersection
// over union); that placed shape carries the next fold's grasps and line.
#pragma once

#include <functional>
#include <string>

#include "weft/engine/folding/fold_check.hpp"
#include "weft/engine/folding/garment_outline.hpp"
#include "weft/engine/folding/polygon_model.hpp"
#include "weft/engine/robot/garment_robot.hpp"

namespace weft::engine {

struct FoldingParams {
  folding::OutlineParams outline;
  int background_components = 6;  // the table and what else lies on it: the rest of the pile
  double min_overlap = 0.8;       // IoU of the garment's region with the folded model for a fold to count
  folding::FoldCheckParams check;
  double grasp_inset_m = 0.025;  // grasps this far inside the flap from the model's vertex, towards the line
  double grasp_lift_m = 0.02;    // the g-fold's triangle starts and ends this high above the grasped cloth
  double release_rise_m = 0.1;   // the open grippers rise this much after the fold, while the cloth settles
  double rise_s = 1.0;           // robot time of that rise
};

// What the loop lends the stage: its camera capture with retries, its event log, its timing of robot stages
// (the name of latency_budgets.json's stage and the motions) and of perception (stage name, wall ms).
struct FoldingHooks {
  std::function<RgbdFrame()> capture;
  std::function<void(const std::string&)> event;
  std::function<void(const std::string&, const std::function<void()>&)> robot_stage;
  std::function<void(const std::string&, double)> perception_ms;
};

struct FoldingOutcome {
  int planned = 0;    // folds the type's plan has
  int attempted = 0;  // folds the robot carried out (at least one grasp held cloth)
  int succeeded = 0;  // attempted folds whose result perception confirmed
};

// Folds the garment of `garment_type` lying on the robot's table. `table` was learned from a frame of the
// table without the garment (before it was laid; folding::learn_table_background). An unknown
// type, a garment not found on the table or a perception step that cannot go on (weft::Error other than a
// device failure) ends the stage with an event, not an error; motions the robot cannot make skip that grasp
// or fold with an event. The camera's device failures propagate.
FoldingOutcome fold_laid_garment(GarmentRobot& robot, const std::string& garment_type,
                                 const folding::TableBackground& table, const FoldingHooks& hooks,
                                 const FoldingParams& params = {});

}  // namespace weft::engine
