// The check of a fold by its best-overlapping rigid pose (fold_check.hpp).
#include "weft/engine/folding/fold_check.hpp"

#include <array>
#include <cmath>

#include "weft/core/error.hpp"

namespace weft::folding {
namespace {

// Ends the search even if IoU kept creeping up by single pixels (it cannot exceed 1; this only bounds time).
constexpr int max_evaluations = 400;

struct Offset {
  Eigen::Vector2d shift{0, 0};
  double turn = 0;
};

}  // namespace

FoldCheck check_fold(ConstImageView<std::uint8_t> mask, const std::vector<Eigen::Vector2d>& predicted,
                     const Eigen::Isometry2d& start, const TableCamera& camera, const FoldCheckParams& params) {
  require(predicted.size() >= 3, ErrorCode::invalid_argument, "fold check: the predicted shape needs 3 vertices");
  require(params.max_shift_m >= 0 && params.max_turn_rad >= 0 && params.finest_shift_m > 0, ErrorCode::invalid_argument,
          "fold check: reach ≥ 0 and a positive finest step");
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& p : predicted) centre += start * p / static_cast<double>(predicted.size());
  // The offset turns the placed shape about its centre, so that turning does not also shift it.
  const auto motion = [&](const Offset& o) {
    return Eigen::Translation2d(centre + o.shift) * Eigen::Rotation2Dd(o.turn) * Eigen::Translation2d(-centre) * start;
  };
  int evaluations = 0;
  const auto iou = [&](const Offset& o) {
    ++evaluations;
    std::vector<Eigen::Vector2d> placed;
    for (const auto& p : predicted) placed.push_back(motion(o) * p);
    return overlap(mask, placed, camera);
  };
  Offset best;
  double best_iou = iou(best);
  double shift_step = std::min(0.01, params.max_shift_m), turn_step = std::min(0.035, params.max_turn_rad);
  while (shift_step >= params.finest_shift_m && evaluations < max_evaluations) {
    const std::array<Offset, 6> moves{{{{shift_step, 0}, 0},
                                       {{-shift_step, 0}, 0},
                                       {{0, shift_step}, 0},
                                       {{0, -shift_step}, 0},
                                       {{0, 0}, turn_step},
                                       {{0, 0}, -turn_step}}};
    Offset step_best = best;
    double step_iou = best_iou;
    for (const Offset& m : moves) {
      const Offset o{best.shift + m.shift, best.turn + m.turn};
      if (o.shift.norm() > params.max_shift_m || std::abs(o.turn) > params.max_turn_rad) continue;
      const double value = iou(o);
      if (value > step_iou) step_iou = value, step_best = o;
    }
    if (step_iou > best_iou) {
      best = step_best, best_iou = step_iou;
    } else {
      shift_step /= 2, turn_step /= 2;
    }
  }
  return {motion(best), best_iou};
}

}  // namespace weft::folding
