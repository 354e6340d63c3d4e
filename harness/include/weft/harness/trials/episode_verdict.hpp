// An episode's verdict: the engine's own stage checks and hw_emul's truth, combined. The episode succeeds
// only when both say the garment was folded, and truth judges it against the garment's true type (a towel
// folded as a T-shirt fails at recognition).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "weft/engine/tasks/robot_loop.hpp"
#include "weft/hw_emul/fold_truth.hpp"

namespace weft::harness {

struct EpisodeVerdict {
  // pick_up (failed by truth when it lifted more than one garment), recognition (judged by truth: the forest's type
  // against the picked garment's), unfolding (passed only when truth saw it laid between a pair of desired points),
  // spreading, folding: those the episode reached, in that order.
  std::vector<engine::StageVerdict> stages;
  bool engine_folded = false;  // every engine stage passed up to folding
  bool truth_folded = false;   // hw_emul: folded as its true type is, and recognised as that type
  // Both say folded, and no stage failed (truth fails an unfolding laid between the wrong points).
  bool success() const { return engine_folded && truth_folded && failed_stage.empty(); }
  std::string failed_stage;  // the first failing stage; "folding" when only truth disagrees
  std::string reason;
  std::string summary() const;  // "folded", or "failed at <stage>: <reason>"
};

// `picked_type`: the true type of the garment the robot picked, when hw_emul knows it (every garment of a
// trial's pile has the episode's type); otherwise the type of the garment truth finds on the folding area.
EpisodeVerdict judge_episode(const engine::RobotLoopResult& loop, const hw_emul::FoldTruth& truth,
                             std::optional<hw_emul::GarmentType> picked_type);

}  // namespace weft::harness
