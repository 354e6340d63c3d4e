// One episode of the fold-from-pile task (seed 002 §VII): a fresh pile of 1–3 garments of one type on
// hw_emul's workcell; the robot loop picks one and must fold it; the engine's verdicts and hw_emul's truth
// judge it.
#pragma once

#include <cstdint>
#include <vector>

#include "weft/engine/tasks/robot_loop.hpp"
#include "weft/harness/robot/garment_knowledge.hpp"
#include "weft/harness/trials/episode_verdict.hpp"
#include "weft/hw_emul/garment.hpp"
#include "weft/hw_emul/workcell.hpp"

namespace weft::harness {

struct FoldEpisodeSpec {
  hw_emul::GarmentType type = hw_emul::GarmentType::towel;
  std::uint64_t seed = 0;          // everything random in the episode: garments, pile, noise, faults
  double fault_rate = 0;           // probability of a dropped frame, grasp slip and IK failure per event
  float vertex_spacing_m = 0.02f;  // the garments' mesh resolution
};

struct FoldEpisodeResult {
  FoldEpisodeSpec spec;
  int garments = 0;  // in the pile
  EpisodeVerdict verdict;
  hw_emul::FoldTruth truth;                    // hw_emul's, after the episode
  double robot_s = 0;                          // simulated robot time
  double perception_s = 0;                     // wall time of the loop's perception stages
  double wall_s = 0;                           // the whole episode's wall time: pile, physics, rendering and perception
  std::vector<engine::RobotLoopEvent> events;  // the loop's log, to read why an episode failed
  std::vector<hw_emul::GraspTruth> grasps;     // hw_emul's truth of what each closed grasp held, beside it
};

// Runs the episode with `knowledge` (trained on other seeds). `ctx` is the engine's kernels' context; the
// result does not depend on its thread count.
FoldEpisodeResult run_fold_episode(const FoldEpisodeSpec& spec, const TrainedKnowledge& knowledge,
                                   const ExecutionContext& ctx);

}  // namespace weft::harness
