// Fold lines from a fitted model's landmarks (fold_plan.hpp).
#include "weft/engine/folding/fold_plan.hpp"

#include <algorithm>

#include "weft/core/error.hpp"

namespace weft::folding {
namespace {

Eigen::Vector2d landmark(const PolygonModel& model, const ModelFit& fit, const std::string& name) {
  const auto it = std::find(model.vertex_names.begin(), model.vertex_names.end(), name);
  require(it != model.vertex_names.end(), ErrorCode::invalid_argument, "fold plan: the model has no vertex " + name);
  return fit.vertices[static_cast<std::size_t>(it - model.vertex_names.begin())];
}

Eigen::Vector2d perpendicular(const Eigen::Vector2d& d) { return {-d.y(), d.x()}; }

// Towel: the far half (the top edge in the model) over the near one across its long side, then the
// result in half along it.
std::vector<FoldLine> towel(const PolygonModel& m, const ModelFit& f) {
  const Eigen::Vector2d bl = landmark(m, f, "corner_bottom_left"), br = landmark(m, f, "corner_bottom_right");
  const Eigen::Vector2d tr = landmark(m, f, "corner_top_right"), tl = landmark(m, f, "corner_top_left");
  const Eigen::Vector2d centre = (bl + br + tr + tl) / 4;
  // Edge pairs: (bl→br, tl→tr) and (br→tr, bl→tl); fold across the longer pair's direction.
  const Eigen::Vector2d across = (br - bl + tr - tl) / 2, up = (tl - bl + tr - br) / 2;
  const bool long_up = up.norm() >= across.norm();
  const Eigen::Vector2d first_dir = long_up ? across : up, flap1 = long_up ? (tl + tr) / 2 : (br + tr) / 2;
  const Eigen::Vector2d stays = long_up ? (bl + br) / 2 : (bl + tl) / 2;
  const Eigen::Vector2d half_centre = (centre + stays) / 2;
  const Eigen::Vector2d second_dir = perpendicular(first_dir);
  const Eigen::Vector2d flap2 = half_centre + 0.5 * first_dir;  // one end of the folded half
  return {{centre, first_dir, flap1}, {half_centre, second_dir, flap2}};
}

// T-shirt and shirt: each side a quarter of the body width in, with its sleeve, then bottom over top.
std::vector<FoldLine> upper_body(const PolygonModel& m, const ModelFit& f) {
  const Eigen::Vector2d bl = landmark(m, f, "bottom_left"), br = landmark(m, f, "bottom_right");
  const Eigen::Vector2d sl = landmark(m, f, "shoulder_left"), sr = landmark(m, f, "shoulder_right");
  const Eigen::Vector2d bottom = (bl + br) / 2, top = (sl + sr) / 2, up = top - bottom;
  const Eigen::Vector2d left = (bl - br) / 4;
  const Eigen::Vector2d middle = (bottom + top) / 2;
  return {{bottom + left, up, landmark(m, f, "sleeve_left_outer")},
          {bottom - left, up, landmark(m, f, "sleeve_right_outer")},
          {middle, perpendicular(up), bottom}};
}

// Shorts and trousers: the left leg over the right one along the middle, then the legs' ends up to the waist.
std::vector<FoldLine> lower_body(const PolygonModel& m, const ModelFit& f) {
  const Eigen::Vector2d wl = landmark(m, f, "waist_left"), wr = landmark(m, f, "waist_right");
  const Eigen::Vector2d ll = landmark(m, f, "leg_left_outer"), lr = landmark(m, f, "leg_right_outer");
  const Eigen::Vector2d waist = (wl + wr) / 2, hem = (ll + lr) / 2, up = waist - hem;
  return {{waist, up, ll}, {(waist + hem) / 2, perpendicular(up), hem}};
}

}  // namespace

std::vector<FoldLine> fold_lines(const PolygonModel& model, const ModelFit& fit) {
  require(fit.vertices.size() == model.shape.size(), ErrorCode::invalid_argument,
          "fold plan: the fit is not of this model");
  if (model.garment == "towel") return towel(model, fit);
  if (model.garment == "tshirt" || model.garment == "shirt") return upper_body(model, fit);
  if (model.garment == "shorts" || model.garment == "trousers") return lower_body(model, fit);
  throw Error(ErrorCode::invalid_argument, "fold plan: no folds for garment '" + model.garment + "'");
}

}  // namespace weft::folding
