// Combining the engine's verdicts with hw_emul's truth (episode_verdict.hpp).
#include "weft/harness/trials/episode_verdict.hpp"

#include <algorithm>

namespace weft::harness {
namespace {

std::optional<engine::StageVerdict> recognition(const engine::RobotLoopResult& loop,
                                                std::optional<hw_emul::GarmentType> true_type) {
  if (loop.garment_class.empty()) return std::nullopt;  // the forest never looked
  const std::string recognised = loop.garment_class.substr(0, loop.garment_class.find('/'));
  if (!true_type) return engine::StageVerdict{"recognition", false, "hw_emul cannot tell which garment was picked"};
  const std::string truth(hw_emul::to_string(*true_type));
  if (recognised == truth) return engine::StageVerdict{"recognition", true, {}};
  return engine::StageVerdict{"recognition", false, "the forest says " + loop.garment_class + ", it is a " + truth};
}

}  // namespace

std::string EpisodeVerdict::summary() const {
  if (!success()) return "failed at " + failed_stage + ": " + reason;
  return failed_stage.empty() ? "folded" : "folded (" + failed_stage + " fell short: " + reason + ")";
}

EpisodeVerdict judge_episode(const engine::RobotLoopResult& loop, const hw_emul::FoldTruth& truth,
                             std::optional<hw_emul::GarmentType> picked_type) {
  if (!picked_type && truth.garment_on_area) picked_type = truth.type;
  EpisodeVerdict v;
  v.stages = loop.verdicts;
  const std::optional<engine::StageVerdict> recognised = recognition(loop, picked_type);
  if (recognised) {
    const auto after_pick = std::find_if(v.stages.begin(), v.stages.end(),
                                         [](const engine::StageVerdict& s) { return s.stage == "pick_up"; });
    v.stages.insert(after_pick == v.stages.end() ? v.stages.begin() : after_pick + 1, *recognised);
  }
  v.engine_folded = loop.folded();
  v.truth_folded = truth.folded && recognised && recognised->passed && truth.garments_lifted <= 1;
  // Pick-up passes only when truth saw a single garment lifted, unfolding only when truth saw it laid between
  // desired points, folding only when truth sees the garment folded too.
  for (engine::StageVerdict& s : v.stages) {
    if (s.stage == "pick_up" && s.passed && truth.garments_lifted > 1)
      s = {"pick_up", false,
           "hw_emul truth: " + std::to_string(truth.garments_lifted) + " garments came up together, not one"};
    if (s.stage == "unfolding" && s.passed && !truth.laid_at_desired_points)
      s = {"unfolding", false, truth.laid_reason};
    if (s.stage == "folding" && s.passed && !truth.folded) s = {"folding", false, "hw_emul truth: " + truth.reason};
  }
  const auto failed =
      std::find_if(v.stages.begin(), v.stages.end(), [](const engine::StageVerdict& s) { return !s.passed; });
  if (failed != v.stages.end()) {
    v.failed_stage = failed->stage, v.reason = failed->reason;
  } else if (v.stages.empty()) {
    v.failed_stage = "pick_up", v.reason = "the loop judged no stage";
  } else if (!v.truth_folded) {
    v.failed_stage = "recognition", v.reason = "the forest never classified the garment";
  }
  return v;
}

}  // namespace weft::harness
