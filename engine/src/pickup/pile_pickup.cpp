// The pick-up grasp selection of seed 002 §III, stage after stage (see the header).
#include "weft/engine/pickup/pile_pickup.hpp"

#include <cmath>

#include "weft/core/error.hpp"

namespace weft::engine {
namespace {

// The reachable grasps, in order; the 3D point of each comes from the organized cloud.
std::vector<RankedGrasp> reachable_only(const std::vector<RankedGrasp>& ranked, const OrganizedCloud& cloud,
                                        const PileGraspParams& params, int& unreachable) {
  std::vector<RankedGrasp> kept;
  for (const RankedGrasp& g : ranked) {
    const int u = g.candidate.point.x, v = g.candidate.point.y;
    const Eigen::Vector3f p(cloud.x.at(u, v), cloud.y.at(u, v), cloud.z.at(u, v));
    const bool ok =
        params.reachable ? p.allFinite() && params.reachable(p) : reachable(params.workspace, p.x(), p.y(), p.z());
    if (ok)
      kept.push_back(g);
    else
      ++unreachable;
  }
  return kept;
}

}  // namespace

ridge::CrestRefineParams crest_params(const PileGraspParams& params, float metres_per_pixel) {
  ridge::CrestRefineParams crest = params.crest;
  crest.fold_half_length_px = 0.5f * params.graspability.gripper.jaw_width_m / metres_per_pixel;
  crest.straight_within_px = params.crest_straight_m / metres_per_pixel;
  return crest;
}

PileGraspSelection select_pile_grasps(const DepthFrame& frame, ConstImageView<float> texture,
                                      const PileGraspParams& params, const ExecutionContext& ctx) {
  const OrganizedCloud cloud = to_cloud(frame);
  PileGraspSelection s;
  s.table = fit_table_plane(cloud, params.table);
  s.height = height_map(cloud, s.table);
  s.ridge_maps = ridge::filter(s.height.view(), params.ridge, ctx);
  s.ridges = ridge::suppress_non_maxima(s.ridge_maps.view(), params.min_ridge_response_m);
  // A pixel on the table spans (distance to the table) / fx metres: d is that distance (|n| = 1).
  const float metres_per_pixel = static_cast<float>(s.table.d / frame.camera.fx);
  // The gripper closes on the fold's top (§III), where eq. (1) peaks off it on asymmetric folds (§VII-B),
  // aligned with the fold over its jaws' width (§III-B).
  s.points = ridge::refine_to_crest(s.height.view(), ridge::prune(s.ridge_maps.view(), s.ridges.view(), params.prune),
                                    crest_params(params, metres_per_pixel), ctx);

  GraspabilityParams graspability = params.graspability;
  graspability.metres_per_pixel = metres_per_pixel;
  const std::vector<GraspCandidate> candidates = rank_by_graspability(s.height.view(), s.points, graspability);

  if (texture.empty()) {
    s.segments = segment_texture(s.height.view(), params.texture, ctx);
  } else {
    require(texture.width == s.height.width() && texture.height == s.height.height(), ErrorCode::size_mismatch,
            "texture image " + describe_size(texture) + " does not match the depth frame");
    s.segments = segment_texture(texture, params.texture, ctx);
  }
  const std::vector<RankedGrasp> ranked = order_by_region(
      candidates, s.segments.labels.view(), texture.empty() ? params.height_region_border_px : params.region_border_px);
  s.grasps = reachable_only(ranked, cloud, params, s.unreachable);
  return s;
}

}  // namespace weft::engine
