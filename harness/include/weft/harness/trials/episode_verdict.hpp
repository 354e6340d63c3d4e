// An episode's verdict: the engine's own stage checks and hw_emul's truth, combined. The episode succeeds
// only when both say the garment was folded, and truth judges it against the garment's true type (a towel
// folded as a T-shirt fails at recognition). Seed 002 §VII-B counts folded garments: its T-shirts not well
// spread after unfolding went on to be folded, and counted as failed foldings when they did not fold. So
// unfolding and spreading are judged and tallied as stages, yet one that fell short does not fail a garment
// that ends folded.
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
  bool engine_folded = false;  // the engine's pick-up passed and its folding stage confirmed every fold
  // hw_emul: one garment came up from the pile, was recognised as its true type and lies folded as that type is.
  bool truth_folded = false;
  bool success() const { return engine_folded && truth_folded; }
  std::string failed_stage;  // the first failing stage, empty when none; "folding" when only truth disagrees
  std::string reason;
  // "folded", "folded (<stage> fell short: <reason>)", or "failed at <stage>: <reason>"
  std::string summary() const;
};

// `picked_type`: the true type of the garment the robot picked, when hw_emul knows it (every garment of a
// trial's pile has the episode's type); otherwise the type of the garment truth finds on the folding area.
EpisodeVerdict judge_episode(const engine::RobotLoopResult& loop, const hw_emul::FoldTruth& truth,
                             std::optional<hw_emul::GarmentType> picked_type);

}  // namespace weft::harness
