// A coat-check episode (coat_check_episode.hpp).
#include "weft/harness/trials/coat_check_episode.hpp"

#include <chrono>

#include "weft/harness/trials/episode_random.hpp"
#include "weft/hw_emul/cap_drop.hpp"
#include "weft/hw_emul/workcell.hpp"

namespace weft::harness {
namespace {

const engine::StageVerdict* engine_stage(const engine::CoatCheckResult& loop, const std::string& stage) {
  for (const engine::StageVerdict& v : loop.verdicts)
    if (v.stage == stage) return &v;
  return nullptr;
}

}  // namespace

std::vector<engine::StageVerdict> judge_coat_check(const engine::CoatCheckResult& loop, const CoatCheckTruth& truth) {
  const std::pair<const char*, std::pair<bool, std::string>> truths[] = {
      {"picked", {truth.picked, "the cap is not held clear of the table"}},
      {"boundary_perceived", {truth.boundary.perceived, truth.boundary.reason}},
      {"boundary_regrasp", {truth.rim.held, truth.rim.reason}}};
  std::vector<engine::StageVerdict> stages;
  for (const auto& [stage, judged] : truths) {
    const engine::StageVerdict* engine = engine_stage(loop, stage);
    if (engine == nullptr) break;
    const auto& [truth_passed, truth_reason] = judged;
    if (!engine->passed) {
      stages.push_back({stage, false, engine->reason});
    } else if (!truth_passed) {
      stages.push_back({stage, false, "truth: " + truth_reason});
    } else {
      stages.push_back({stage, true, {}});
    }
    if (!stages.back().passed) break;
  }
  return stages;
}

std::string CoatCheckEpisodeResult::summary() const {
  for (const engine::StageVerdict& v : stages)
    if (!v.passed) return "failed at " + v.stage + ": " + v.reason;
  return success() ? "rim held" : "not judged";
}

CoatCheckEpisodeResult run_coat_check_episode(const CoatCheckEpisodeSpec& spec, const ExecutionContext& ctx) {
  const auto start = std::chrono::steady_clock::now();
  std::uint64_t state = spec.seed;
  CoatCheckEpisodeResult result;
  result.spec = spec;
  hw_emul::GarmentOptions options;
  options.vertex_spacing_m = spec.vertex_spacing_m;
  options.size_scale = static_cast<float>(0.9 + 0.2 * uniform_random(state));  // make_garment adds its ±8 % proportions
  const hw_emul::Garment cap = hw_emul::make_garment(hw_emul::GarmentType::cap, next_random(state), options);
  hw_emul::WorkcellOptions cell_options;
  cell_options.seed = next_random(state);
  cell_options.faults.dropped_frame = cell_options.faults.grasp_slip = cell_options.faults.ik_failure = spec.fault_rate;
  cell_options.layout = hw_emul::coat_check_layout();
  const hw_emul::Garment lying = hw_emul::dropped_cap(cap, cell_options.layout.pile_centre.cast<float>(),
                                                      next_random(state), 0.5f, cell_options.cloth);
  engine::CoatCheckParams params;
  params.pickup.opening_heading = hw_emul::opening_heading(lying);  // the user's decision (§V-B.2)
  hw_emul::Workcell cell({lying}, cell_options);
  const engine::CoatCheckResult loop = engine::run_coat_check(cell, params, ctx);
  if (loop.pick_arm >= 0) result.truth.picked = hw_emul::cap_picked(cell, loop.pick_arm);
  result.truth.boundary = hw_emul::boundary_truth(cell.world(), loop.boundary_world);
  if (loop.regrasp_arm >= 0) result.truth.rim = hw_emul::rim_hold_truth(cell, loop.regrasp_arm);
  result.stages = judge_coat_check(loop, result.truth);
  result.engine_rim_held = loop.rim_held();
  result.held_up = !loop.verdicts.empty() && loop.verdicts.front().passed;
  result.boundary_found = !loop.boundary_world.empty();
  result.truth_rim_held = result.truth.picked && result.truth.boundary.perceived && result.truth.rim.held;
  result.robot_s = cell.clock().now_s();
  result.events = loop.events;
  for (const auto& [stage, calls] : loop.perception_ms)
    for (double ms : calls) result.perception_s += ms / 1000;
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace weft::harness
