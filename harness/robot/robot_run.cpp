// Building the emulated workcell and the forest, running the engine's robot loop, and reporting it
// (robot_run.hpp).
#include "weft/harness/robot/robot_run.hpp"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>

#include "weft/core/error.hpp"
#include "weft/engine/tasks/robot_loop.hpp"
#include "weft/harness/profile/profile.hpp"
#include "weft/harness/robot/garment_knowledge.hpp"
#include "weft/harness/trials/episode_verdict.hpp"
#include "weft/hw_emul/cloth_scenarios.hpp"
#include "weft/hw_emul/fold_truth.hpp"
#include "weft/hw_emul/workcell.hpp"

namespace weft::harness {
namespace {

// pile-N with the garment types of hw_emul's pile-3 scene, dropped and crumpled from the seed.
std::vector<hw_emul::Garment> pile(const std::string& scene, std::uint64_t seed, float spacing_m) {
  const bool named = scene.size() == 6 && scene.rfind("pile-", 0) == 0 && scene[5] >= '1' && scene[5] <= '5';
  require(named, ErrorCode::invalid_argument, "unknown robot scene '" + scene + "' (expected pile-1 … pile-5)");
  const hw_emul::GarmentType types[] = {hw_emul::GarmentType::tshirt, hw_emul::GarmentType::towel,
                                        hw_emul::GarmentType::shorts, hw_emul::GarmentType::sweater};
  hw_emul::GarmentOptions options;
  options.vertex_spacing_m = spacing_m;
  std::vector<hw_emul::Garment> garments;
  for (int i = 0; i < scene[5] - '0'; ++i)
    garments.push_back(hw_emul::make_garment(types[(seed + i) % 4], seed * 7 + i, options));
  return hw_emul::drop_and_crumple(garments, seed);
}

LoopRow report_row(const LatencyBudget& budget, const engine::RobotLoopResult& r, const engine::SimulatedClock& clock) {
  LoopRow row;
  row.budget = budget;
  static const std::set<std::string> elsewhere = [] {
    std::set<std::string> names;
    for (const auto& s : perception_stages()) names.insert(s.name);
    return names;
  }();
  if (budget.kind == "robot") {
    row.robot_actions = budget.stage == "robot_whole_garment" ? 1 : r.actions(budget.stage);
    if (row.robot_actions > 0) {
      row.simulated_robot_s = budget.stage == "robot_whole_garment" ? clock.now_s() : r.robot_s(budget.stage, clock);
    }
    return row;
  }
  const auto ms = r.perception_ms.find(budget.stage);
  if (ms != r.perception_ms.end()) {
    row.implemented = true;
    row.samples = static_cast<int>(ms->second.size());
    row.median_ms = percentile(ms->second, 0.5);
  } else if (elsewhere.count(budget.stage)) {
    row.absent = "not in loop";  // exists (weft loop times it) but seed 002's pipeline does not use it
  }
  return row;
}

std::string median_note(const engine::RobotLoopResult& r, const std::string& stage, const char* what) {
  const auto ms = r.perception_ms.find(stage);
  if (ms == r.perception_ms.end()) return {};
  char text[256];
  std::snprintf(text, sizeof text, "also timed (no budget): %s %.3f ms median over %zu calls", what,
                percentile(ms->second, 0.5), ms->second.size());
  return text;
}

// The emulator's ground truth, which the engine never sees: the garment on the folding area and its fold.
std::string truth_note(const hw_emul::FoldTruth& truth) {
  const std::string prefix = "hw_emul truth (not seen by the engine): ";
  if (truth.reason == "no garment on the folding area") return prefix + truth.reason;
  char line[256];
  std::snprintf(line, sizeof line,
                "the garment most on the folding area is a %s, %s (corners within %.1f cm, %.0f %% of its flat area)",
                std::string(hw_emul::to_string(truth.type)).c_str(),
                truth.folded ? "folded" : ("not folded: " + truth.reason).c_str(), truth.corner_spread_m * 100,
                truth.footprint_share * 100);
  return prefix + line;
}

std::vector<std::string> notes(const engine::RobotLoopResult& r, const EpisodeVerdict& verdict,
                               const hw_emul::FoldTruth& truth, hw_emul::Workcell& cell) {
  std::vector<std::string> out;
  out.push_back("verdict: " + verdict.summary());
  for (const auto& s : verdict.stages)
    out.push_back("  stage " + s.stage + ": " + (s.passed ? "passed" : "failed: " + s.reason));
  char line[512];
  std::snprintf(line, sizeof line,
                "robot loop: garment class %s, %d pick attempts, %d candidates rejected by IK, %d views, "
                "%d lays not unfolded (unfolded again), %d spreading steps, %d folds confirmed",
                r.garment_class.empty() ? "-" : r.garment_class.c_str(), r.pick_attempts, r.unreachable, r.views,
                r.deformed_lays, r.spreading_steps, r.folds);
  out.push_back(line);
  out.push_back(truth_note(truth));
  hw_emul::FaultInjector& f = cell.faults();
  std::snprintf(line, sizeof line,
                "faults injected: %d dropped frames, %d grasp slips, %d IK failures; handled: %d frames captured "
                "again, %d motions interrupted (candidate skipped or retried), garment lost %d times",
                f.injected(hw_emul::Fault::dropped_frame), f.injected(hw_emul::Fault::grasp_slip),
                f.injected(hw_emul::Fault::ik_failure), r.frames_dropped, r.ik_interruptions, r.lost_garment);
  out.push_back(line);
  for (const auto& n : {median_note(r, "grasp_check", "grasp check (depth difference)"),
                        median_note(r, "spreading_table_contour", "spreading: the laid garment's contour"),
                        median_note(r, "spreading_idsc", "spreading: IDSC of garment and template"),
                        median_note(r, "spreading_matching", "spreading: DP matching and similarity fit"),
                        median_note(r, "spreading_deformation", "spreading: deformation windows and stroke"),
                        median_note(r, "laid_garment", "unfolding check of a lay spreading did not go on from")}) {
    if (!n.empty()) out.push_back(n);
  }
  for (const auto& e : r.events) {
    std::snprintf(line, sizeof line, "  [robot %7.1f s] %s", e.robot_time_s, e.what.c_str());
    out.push_back(line);
  }
  return out;
}

nlohmann::json robot_json(const engine::RobotLoopResult& r, const EpisodeVerdict& verdict, hw_emul::Workcell& cell) {
  std::vector<std::string> stage_of(cell.clock().log().size());
  for (const auto& span : r.spans) std::fill(stage_of.begin() + span.first, stage_of.begin() + span.end, span.stage);
  nlohmann::json log = nlohmann::json::array();
  for (std::size_t i = 0; i < cell.clock().log().size(); ++i) {
    const auto& e = cell.clock().log()[i];
    log.push_back({{"action", e.action}, {"start_s", e.start_s}, {"duration_s", e.duration_s}, {"stage", stage_of[i]}});
  }
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : r.events) events.push_back({{"robot_time_s", e.robot_time_s}, {"what", e.what}});
  hw_emul::FaultInjector& f = cell.faults();
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& s : verdict.stages)
    stages.push_back({{"stage", s.stage}, {"passed", s.passed}, {"reason", s.reason}});
  return {{"folded", verdict.success()},
          {"verdict", verdict.summary()},
          {"failed_stage", verdict.failed_stage},
          {"engine_folded", verdict.engine_folded},
          {"truth_folded", verdict.truth_folded},
          {"stages", stages},
          {"garment_class", r.garment_class},
          {"pick_attempts", r.pick_attempts},
          {"unreachable", r.unreachable},
          {"frames_dropped", r.frames_dropped},
          {"motions_interrupted", r.ik_interruptions},
          {"garment_lost", r.lost_garment},
          {"deformed_lays", r.deformed_lays},
          {"views", r.views},
          {"spreading_steps", r.spreading_steps},
          {"folds", r.folds},
          {"robot_total_s", cell.clock().now_s()},
          {"faults_injected",
           {{"dropped_frame", f.injected(hw_emul::Fault::dropped_frame)},
            {"grasp_slip", f.injected(hw_emul::Fault::grasp_slip)},
            {"ik_failure", f.injected(hw_emul::Fault::ik_failure)}}},
          {"events", events},
          {"clock_log", log}};
}

}  // namespace

RobotRun run_robot(const RobotOptions& options) {
  require(options.fault_rate >= 0 && options.fault_rate <= 1, ErrorCode::invalid_argument,
          "--faults must be in [0, 1]");
  hw_emul::WorkcellOptions cell_options;
  cell_options.seed = options.seed;
  cell_options.faults.dropped_frame = options.fault_rate;
  cell_options.faults.grasp_slip = options.fault_rate;
  cell_options.faults.ik_failure = options.fault_rate;
  hw_emul::Workcell cell(
      hw_emul::on_pile_area(pile(options.scene, options.seed, options.vertex_spacing_m), cell_options.layout),
      cell_options);
  KnowledgeOptions knowing;
  knowing.instances_per_class = options.train_instances;
  const TrainedKnowledge knowledge = cached_knowledge(
      knowing, options.cache_dir, [](const std::string& what) { std::fprintf(stderr, "%s\n", what.c_str()); });
  const engine::RobotLoopResult result =
      engine::run_garment_loop(cell, knowledge.view(), {}, ExecutionContext::from_environment());
  cell.world().settle();  // the robot has stopped: what it let go of in the air falls before truth looks
  const hw_emul::FoldTruth truth = hw_emul::fold_truth(cell);
  const EpisodeVerdict verdict = judge_episode(result, truth, std::nullopt);

  RobotRun run;
  run.report.scene = options.scene;
  run.report.frames = {"hw_emul workcell, seed " + std::to_string(options.seed) + ", fault rate " +
                       std::to_string(options.fault_rate).substr(0, 5)};
  run.report.simulated_robot_time = "-";
  for (const LatencyBudget& budget : latency_budgets())
    run.report.rows.push_back(report_row(budget, result, cell.clock()));
  run.report.notes = notes(result, verdict, truth, cell);
  run.folded = verdict.success();
  nlohmann::json json = nlohmann::json::parse(loop_json(run.report));
  json["robot"] = robot_json(result, verdict, cell);
  run.json = json.dump(2) + "\n";
  return run;
}

}  // namespace weft::harness
