// `weft loop`: every perception stage that exists, run on the frames of a scene and set against its latency
// budget. The full robot loop (a later issue) replaces this; until then the simulated robot time column has
// no source and says so.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "weft/engine/perception/depth_frame.hpp"
#include "weft/harness/loop/latency_budgets.hpp"

namespace weft::harness {

// A perception stage weft implements; adding one is one entry in perception_stages.cpp, named as its
// entry in the budget file.
struct PerceptionStage {
  const char* name;
  void (*run)(const engine::DepthFrame& frame);
};
std::vector<PerceptionStage> perception_stages();

// The frames of a scene: "clopema" (two recorded CloPeMa frames, garments on a table), "tum" (a TUM RGB-D
// office frame), "synthetic" (three generated frames from `seed`) or any of hw_emul's named scenes (three
// frames of its emulated camera, `seed` choosing the scene and the noise). weft::Error for an unknown scene.
struct SceneFrames {
  std::vector<engine::DepthFrame> frames;
  std::vector<std::string> descriptions;
};
SceneFrames load_scene(const std::string& scene, std::uint64_t seed);

struct LoopOptions {
  std::string scene = "clopema";
  std::uint64_t seed = 1;
  int repeats = 5;  // runs of each stage on each frame; the median is over frames × repeats
};

struct LoopRow {
  LatencyBudget budget;
  bool implemented = false;
  int samples = 0;
  double median_ms = 0;                     // wall time
  std::string absent = "not implemented";   // what the wall column says when the stage did not run
  std::optional<double> simulated_robot_s;  // robot time its motions charged (weft robot), all actions
  int robot_actions = 0;                    // times the robot stage ran
  // Perception: median / paper figure; robot: simulated time per action / paper figure (0 when missing).
  double ratio() const;
};

struct LoopReport {
  std::string scene;
  std::vector<std::string> frames;
  std::vector<LoopRow> rows;                                             // every stage of the budget file, in its order
  std::string simulated_robot_time = "no simulated robot (weft robot)";  // for rows without robot time
  std::vector<std::string> notes;                                        // printed after the table and kept in the JSON
};

LoopReport run_loop(const LoopOptions& options);

std::string format_loop_table(const LoopReport& report);
std::string loop_json(const LoopReport& report);
// A log-scale chart of paper figure, weft goal and measured wall time per perception stage, drawn by
// gnuplot into a PNG; weft::Error(backend_unavailable) when gnuplot cannot run.
void write_loop_chart(const LoopReport& report, const std::string& png_path);

}  // namespace weft::harness
