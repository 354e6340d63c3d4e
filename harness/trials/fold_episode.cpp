// A fold-from-pile episode (fold_episode.hpp).
#include "weft/harness/trials/fold_episode.hpp"

#include <chrono>

#include "weft/harness/trials/episode_random.hpp"
#include "weft/hw_emul/cloth_scenarios.hpp"
#include "weft/hw_emul/workcell.hpp"

namespace weft::harness {

FoldEpisodeResult run_fold_episode(const FoldEpisodeSpec& spec, const TrainedKnowledge& knowledge,
                                   const ExecutionContext& ctx) {
  const auto start = std::chrono::steady_clock::now();
  std::uint64_t state = spec.seed;
  FoldEpisodeResult result;
  result.spec = spec;
  result.garments = 1 + static_cast<int>(next_random(state) % 3);
  std::vector<hw_emul::Garment> garments;
  for (int i = 0; i < result.garments; ++i) {
    hw_emul::GarmentOptions options;
    options.vertex_spacing_m = spec.vertex_spacing_m;
    options.size_scale =
        static_cast<float>(0.9 + 0.2 * uniform_random(state));  // make_garment adds its ±8 % proportions
    garments.push_back(hw_emul::make_garment(spec.type, next_random(state), options));
  }
  hw_emul::WorkcellOptions cell_options;
  cell_options.seed = next_random(state);
  cell_options.faults.dropped_frame = cell_options.faults.grasp_slip = cell_options.faults.ik_failure = spec.fault_rate;
  hw_emul::Workcell cell(
      hw_emul::on_pile_area(hw_emul::drop_and_crumple(garments, next_random(state)), cell_options.layout),
      cell_options);
  const engine::RobotLoopResult loop = engine::run_garment_loop(cell, knowledge.view(), {}, ctx);
  cell.world().settle();  // the robot has stopped: what it let go of in the air falls before truth looks
  result.truth = hw_emul::fold_truth(cell);
  result.verdict = judge_episode(loop, result.truth, spec.type);
  result.robot_s = cell.clock().now_s();
  result.events = loop.events;
  result.grasps = cell.grasp_log();
  for (const auto& [stage, calls] : loop.perception_ms) {
    if (stage.rfind("spreading_", 0) == 0 && stage != "spreading_contour") continue;  // parts of spreading_contour
    for (double ms : calls) result.perception_s += ms / 1000;
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace weft::harness
