// Algorithm 2 of seed 002, step by step (spreading_plan.hpp).
#include "weft/engine/spreading/spreading_plan.hpp"

#include "weft/core/stage_timer.hpp"

namespace weft::engine {
namespace {

Eigen::Vector2d centroid(const Contour2& contour) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const auto& p : contour) sum += p;
  return sum / static_cast<double>(contour.size());
}

}  // namespace

SpreadingPlan plan_spreading(const Contour2& garment, const Contour2& templ, const SpreadingParams& params) {
  SpreadingPlan plan;
  StageTimer idsc_timer(nullptr, "spreading_idsc", "perception");
  const IdscDescriptors g = idsc(garment, params.idsc);
  const IdscDescriptors t = idsc(templ, params.idsc);
  plan.stage_ms["idsc"] = idsc_timer.stop();
  StageTimer matching_timer(nullptr, "spreading_matching", "perception");
  plan.match = match_contours(g, t, params.matching);
  plan.transform = similarity_from_matches(garment, templ, plan.match.partner, params.similarity);
  plan.stage_ms["matching"] = matching_timer.stop();
  StageTimer deformation_timer(nullptr, "spreading_deformation", "perception");
  for (int p : plan.match.partner) plan.aligned.push_back(plan.transform * templ[static_cast<std::size_t>(p)]);
  // p_g: Algorithm 2's centroid of the contour points (evenly spaced, so the mean of them).
  plan.garment_centroid = centroid(garment);
  plan.deformation = largest_deformation(garment, plan.aligned, params.deformation);
  if (plan.deformation.found)
    plan.stroke = spreading_stroke(plan.deformation, plan.garment_centroid, params.hold_distance_m);
  plan.stage_ms["deformation"] = deformation_timer.stop();
  return plan;
}

}  // namespace weft::engine
