// One episode of the coat-check task (seed 004 §V-B): a knit cap dropped on hw_emul's table in a random
// pose; the engine's loop picks it, finds its opening and regrasps it by the boundary; each stage is judged
// by the engine's own check and by hw_emul's truth, and passes only when both say it passed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "weft/engine/tasks/coat_check.hpp"
#include "weft/hw_emul/coat_check_truth.hpp"

namespace weft::harness {

struct CoatCheckEpisodeSpec {
  std::uint64_t seed = 0;          // everything random in the episode: the cap, its drop, noise, faults
  double fault_rate = 0;           // probability of a dropped frame, grasp slip and IK failure per event
  float vertex_spacing_m = 0.02f;  // the cap's mesh resolution
};

// hw_emul's truth about the episode, for the diagnosis.
struct CoatCheckTruth {
  bool picked = false;
  hw_emul::BoundaryTruth boundary;
  hw_emul::RimHoldTruth rim;
};

struct CoatCheckEpisodeResult {
  CoatCheckEpisodeSpec spec;
  // "picked", "boundary_perceived", "boundary_regrasp", up to the first that failed by either judge.
  std::vector<engine::StageVerdict> stages;
  bool engine_rim_held = false;  // the engine's checks passed every stage
  bool held_up = false;          // the cap came up and was looked at (the engine's pick passed)
  bool boundary_found = false;   // the loop's looks at the held cap gave a 3D polygon
  bool truth_rim_held = false;   // hw_emul: picked, the boundary perceived and the rim held by the free hand
  bool success() const { return engine_rim_held && truth_rim_held; }
  CoatCheckTruth truth;
  double robot_s = 0;       // simulated robot time
  double perception_s = 0;  // wall time of the loop's perception stages
  double wall_s = 0;        // the whole episode's: the drop, physics, rendering and perception
  std::vector<engine::RobotLoopEvent> events;
  std::string summary() const;  // "rim held" or "failed at <stage>: <reason>"
};

// Combines the engine's verdicts with truth's, stage by stage (seed 004 §V-B.3 aborted a trial at the first
// failed subtask, so later stages are not counted).
std::vector<engine::StageVerdict> judge_coat_check(const engine::CoatCheckResult& loop, const CoatCheckTruth& truth);

CoatCheckEpisodeResult run_coat_check_episode(const CoatCheckEpisodeSpec& spec, const ExecutionContext& ctx);

}  // namespace weft::harness
