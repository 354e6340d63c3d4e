// Running the stages over a scene's frames and reporting them against their budgets (perception_loop.hpp).
#include "weft/harness/loop/perception_loop.hpp"

#include <chrono>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "weft/core/error.hpp"
#include "weft/core/trace.hpp"
#include "weft/harness/common/depth_input.hpp"
#include "weft/harness/common/progress.hpp"
#include "weft/harness/profile/profile.hpp"
#include "weft/hw_emul/depth_renderer.hpp"
#include "weft/hw_emul/named_scenes.hpp"

namespace weft::harness {
namespace {

engine::DepthFrame frame_of(Image<std::uint16_t> depth, double depth_scale_m, double cx, double cy) {
  engine::DepthFrame frame;
  frame.depth = std::move(depth);
  frame.depth_scale_m = depth_scale_m;
  frame.camera.cx = cx;
  frame.camera.cy = cy;
  frame.camera.width = frame.depth.width();
  frame.camera.height = frame.depth.height();
  return frame;
}

void add_recorded(SceneFrames& scene, const std::string& path, double depth_scale_m, double cx, double cy) {
  const DepthInput input = load_depth_input(path, 0, 0, 0);
  scene.frames.push_back(frame_of(input.depth, depth_scale_m, cx, cy));
  scene.descriptions.push_back(input.description);
}

bool is_named_scene(const std::string& scene) {
  for (const auto& named : hw_emul::named_scenes()) {
    if (named.name == scene) return true;
  }
  return false;
}

// hw_emul's emulated camera on one of its named scenes: three noisy frames, each with its own noise seed.
void add_rendered(SceneFrames& scene, const std::string& name, std::uint64_t seed) {
  hw_emul::EmulatedRgbdCamera camera(hw_emul::make_named_scene(name, seed), seed);
  for (int i = 0; i < 3; ++i) {
    scene.frames.push_back(camera.capture().depth);
    scene.descriptions.push_back("hw_emul scene " + name + ", seed " + std::to_string(seed) + ", frame " +
                                 std::to_string(i + 1) + " (rendered)");
  }
}

std::string scene_names() {
  std::string names = "clopema, tum, synthetic";
  for (const auto& named : hw_emul::named_scenes()) names += ", " + named.name;
  return names;
}

std::vector<double> time_stage(const PerceptionStage& stage, const SceneFrames& scene, int repeats) {
  std::vector<double> ms;
  for (const auto& frame : scene.frames) {
    for (int r = 0; r < repeats; ++r) {
      const trace::Scope scope(stage.name, "stage");
      const auto start = std::chrono::steady_clock::now();
      stage.run(frame);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
  }
  return ms;
}

std::string ms_text(const std::optional<double>& ms) {
  if (!ms) return "-";
  char text[32];
  std::snprintf(text, sizeof text, *ms < 10 ? "%.3f" : "%.0f", *ms);
  return text;
}

nlohmann::json optional_json(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); }

}  // namespace

SceneFrames load_scene(const std::string& scene, std::uint64_t seed) {
  SceneFrames frames;
  // Kinect-class sensors: CloPeMa's depth is in mm; TUM's PNGs store metres × 5000, principal point 319.5, 239.5.
  if (scene == "clopema") {
    for (const char* name : {"cloD01158.png", "cloD00023.png"}) {
      add_recorded(frames, data_dir() + "/clopema/" + name, 0.001, 320.0, 240.0);
    }
  } else if (scene == "tum") {
    add_recorded(frames, data_dir() + "/tum/TUM_depth.png", 1.0 / 5000, 319.5, 239.5);
  } else if (scene == "synthetic") {
    for (std::uint64_t s = seed; s < seed + 3; ++s) {
      frames.frames.push_back(frame_of(synthetic_depth(640, 480, s), 0.001, 320.0, 240.0));
      frames.descriptions.push_back("generated 640x480 frame, seed " + std::to_string(s));
    }
  } else if (is_named_scene(scene)) {
    add_rendered(frames, scene, seed);
  } else {
    throw Error(ErrorCode::invalid_argument, "unknown scene '" + scene + "' (expected one of " + scene_names() + ")");
  }
  return frames;
}

double LoopRow::ratio() const {
  if (!budget.paper_ms) return 0;
  if (simulated_robot_s && robot_actions > 0) return *simulated_robot_s * 1000 / robot_actions / *budget.paper_ms;
  return implemented ? median_ms / *budget.paper_ms : 0;
}

namespace {

std::string robot_time_text(const LoopRow& row, const LoopReport& report) {
  if (!row.simulated_robot_s) return report.simulated_robot_time;
  char text[64];
  std::snprintf(text, sizeof text, row.robot_actions > 1 ? "%.1f s (%d×)" : "%.1f s", *row.simulated_robot_s,
                row.robot_actions);
  return text;
}

}  // namespace

LoopReport run_loop(const LoopOptions& options) {
  require(options.repeats > 0, ErrorCode::invalid_argument, "--repeats must be positive");
  const SceneFrames scene = load_scene(options.scene, options.seed);
  std::map<std::string, PerceptionStage> stages;
  for (const auto& s : perception_stages()) stages[s.name] = s;

  LoopReport report;
  report.scene = options.scene;
  report.frames = scene.descriptions;
  const std::vector<LatencyBudget> budgets = latency_budgets();
  Progress progress("weft loop", budgets.size());
  for (std::size_t i = 0; i < budgets.size(); ++i) {
    progress.update(i, budgets[i].stage);
    LoopRow row;
    row.budget = budgets[i];
    const auto stage = stages.find(row.budget.stage);
    if (stage != stages.end()) {
      const std::vector<double> ms = time_stage(stage->second, scene, options.repeats);
      row.implemented = true;
      row.samples = static_cast<int>(ms.size());
      row.median_ms = percentile(ms, 0.5);
      stages.erase(stage);
    }
    report.rows.push_back(row);
  }
  require(stages.empty(), ErrorCode::bad_file,
          "stage '" + (stages.empty() ? std::string() : stages.begin()->first) +
              "' is implemented but has no entry in bench_results/latency_budgets.json");
  return report;
}

std::string format_loop_table(const LoopReport& report) {
  std::string out = "scene " + report.scene + ":";
  for (const auto& f : report.frames) out += " " + f;
  out += "\n";
  char line[512];
  std::snprintf(line, sizeof line, "%-24s %-11s %12s %12s %12s %10s  %s\n", "stage", "kind", "wall ms", "paper ms",
                "goal ms", "ratio", "simulated robot time");
  out += line;
  for (const auto& row : report.rows) {
    const bool robot = row.budget.kind == "robot";
    const std::string wall = robot ? "robot motion" : row.implemented ? ms_text(row.median_ms) : row.absent;
    char ratio[32] = "-";
    if (row.ratio() > 0) std::snprintf(ratio, sizeof ratio, "%.2g", row.ratio());
    std::snprintf(line, sizeof line, "%-24s %-11s %12s %12s %12s %10s  %s\n", row.budget.stage.c_str(),
                  row.budget.kind.c_str(), wall.c_str(), ms_text(row.budget.paper_ms).c_str(),
                  ms_text(row.budget.goal_ms).c_str(), ratio, robot_time_text(row, report).c_str());
    out += line;
  }
  for (const auto& note : report.notes) out += note + "\n";
  out +=
      "wall ms: median over calls; ratio: wall / paper (robot: simulated time per action / paper); sources in "
      "bench_results/latency_budgets.json\n";
  return out;
}

std::string loop_json(const LoopReport& report) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : report.rows) {
    rows.push_back(
        {{"stage", row.budget.stage},
         {"kind", row.budget.kind},
         {"description", row.budget.description},
         {"implemented", row.implemented},
         {"samples", row.samples},
         {"wall_ms_median", row.implemented ? nlohmann::json(row.median_ms) : nlohmann::json()},
         {"paper_ms", optional_json(row.budget.paper_ms)},
         {"paper_text", row.budget.paper_text},
         {"source", row.budget.source},
         {"goal_ms", optional_json(row.budget.goal_ms)},
         {"ratio_to_paper", row.ratio() > 0 ? nlohmann::json(row.ratio()) : nlohmann::json()},
         {"simulated_robot_s", row.simulated_robot_s ? nlohmann::json(*row.simulated_robot_s) : nlohmann::json()},
         {"robot_actions", row.robot_actions},
         {"simulated_robot_time", robot_time_text(row, report)}});
  }
  return nlohmann::json{{"scene", report.scene}, {"frames", report.frames}, {"stages", rows}, {"notes", report.notes}}
             .dump(2) +
         "\n";
}

}  // namespace weft::harness
