// `weft robot`: the engine's robot loop (engine/tasks/robot_loop.hpp) on hw_emul's emulated dual-arm workcell over
// a pile, reported as `weft loop`'s latency table with the simulated robot time of every robot stage.
#pragma once

#include <cstdint>
#include <string>

#include "weft/harness/loop/perception_loop.hpp"
#include "weft/harness/robot/garment_knowledge.hpp"

namespace weft::harness {

struct RobotOptions {
  std::string scene = "pile-3";    // pile-N: N garments (1–5) dropped into a pile
  std::uint64_t seed = 1;          // the pile, sensor noise and faults (the forest has its own fixed seed)
  double fault_rate = 0;           // probability of a dropped frame, a grasp slip and an IK failure per event
  float vertex_spacing_m = 0.02f;  // the garments' mesh resolution (coarser runs faster)
  int train_instances = KnowledgeOptions{}.instances_per_class;  // the forest's garments per class
  std::string cache_dir = default_knowledge_cache();             // where the trained forest is kept
};

struct RobotRun {
  LoopReport report;
  bool folded = false;  // the engine's checks and hw_emul's truth both say the garment was folded
  std::string json;     // loop_json's fields and a "robot" object: verdict, stages, counts, faults, events, clock log
};

// Throws weft::Error for an unknown scene or a rate outside [0, 1].
RobotRun run_robot(const RobotOptions& options);

}  // namespace weft::harness
