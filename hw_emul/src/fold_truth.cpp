// hw_emul's truth about a folded garment (fold_truth.hpp): its corners and its top-down footprint.
#include "weft/hw_emul/fold_truth.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_set>

#include "weft/core/error.hpp"
#include "weft/hw_emul/workcell.hpp"

namespace weft::hw_emul {
namespace {

std::size_t vertices_on(const Garment& g, const Eigen::AlignedBox2d& area) {
  return static_cast<std::size_t>(
      std::count_if(g.mesh.vertices.begin(), g.mesh.vertices.end(),
                    [&](const Eigen::Vector3f& v) { return area.contains(v.head<2>().cast<double>()); }));
}

double mesh_area(const TriangleMesh& mesh) {
  double area = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  return area;
}

// Cells of a `cell_m` grid whose centre some triangle covers, seen from above.
double footprint_area(const TriangleMesh& mesh, double cell_m) {
  std::unordered_set<long long> covered;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector2d a = mesh.vertices[t[0]].head<2>().cast<double>() / cell_m;
    const Eigen::Vector2d b = mesh.vertices[t[1]].head<2>().cast<double>() / cell_m;
    const Eigen::Vector2d c = mesh.vertices[t[2]].head<2>().cast<double>() / cell_m;
    const double det = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (std::abs(det) < 1e-12) continue;
    const int x0 = static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()})));
    const int x1 = static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()})));
    const int y0 = static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()})));
    const int y1 = static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()})));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const Eigen::Vector2d p(x + 0.5, y + 0.5);
        const double u = ((p - a).x() * (c - a).y() - (p - a).y() * (c - a).x()) / det;
        const double v = ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x()) / det;
        if (u >= 0 && v >= 0 && u + v <= 1)
          covered.insert((static_cast<long long>(y) << 32) ^ static_cast<unsigned>(x));
      }
    }
  }
  return static_cast<double>(covered.size()) * cell_m * cell_m;
}

double corner_spread(const Garment& g) {
  Eigen::Vector2d corners[4];
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  const auto names = folded_corner_landmarks(g.type);
  for (int i = 0; i < 4; ++i) {
    const auto it = g.landmarks.find(names[i]);
    require(it != g.landmarks.end(), ErrorCode::invalid_argument,
            std::string("fold truth: the garment has no landmark ") + names[i]);
    corners[i] = g.mesh.vertices[static_cast<std::size_t>(it->second)].head<2>().cast<double>();
    mean += corners[i] / 4;
  }
  double spread = 0;
  for (const auto& c : corners) spread = std::max(spread, (c - mean).norm());
  return spread;
}

std::string centimetres(double m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f cm", m * 100);
  return text;
}

void judge_laying(FoldTruth& truth, const std::vector<LaidGrasp>& laid, const FoldTruthParams& params) {
  if (laid.size() < 2 || laid[0].landmark.empty() || laid[1].landmark.empty()) {
    truth.laid_reason = "truth: the garment was not laid from two grippers";
    return;
  }
  for (const auto& [a, b] : desired_point_pairs(truth.type)) {
    const bool ab = laid[0].landmark == a && laid[1].landmark == b, ba = laid[0].landmark == b && laid[1].landmark == a;
    if ((ab || ba) && std::max(laid[0].distance_m, laid[1].distance_m) <= params.desired_point_m) {
      truth.laid_at_desired_points = true;
      return;
    }
  }
  truth.laid_reason = "truth: laid between " + laid[0].landmark + " (" + centimetres(laid[0].distance_m) +
                      " away) and " + laid[1].landmark + " (" + centimetres(laid[1].distance_m) +
                      "), not a pair of desired points";
}

}  // namespace

std::array<const char*, 4> folded_corner_landmarks(GarmentType type) {
  switch (type) {
    case GarmentType::towel: return {"corner_a", "corner_b", "corner_c", "corner_d"};
    case GarmentType::shorts:
    case GarmentType::trousers: return {"left_leg_outer", "right_leg_outer", "left_waist", "right_waist"};
    case GarmentType::tshirt:
    case GarmentType::shirt:
    case GarmentType::polo:
    case GarmentType::sweater: return {"left_bottom_corner", "right_bottom_corner", "left_shoulder", "right_shoulder"};
    case GarmentType::cap: break;
  }
  throw Error(ErrorCode::invalid_argument, "fold truth: a cap is not folded");
}

FoldTruth fold_truth(Workcell& cell, const FoldTruthParams& params) {
  FoldTruth truth;
  for (const LiftTruth& lift : cell.lift_log()) truth.garments_lifted = std::max(truth.garments_lifted, lift.garments);
  const std::vector<Garment> garments = cell.world().garments();
  const Garment* laid = nullptr;
  std::size_t most = 0;
  for (const Garment& g : garments) {
    const std::size_t on = vertices_on(g, cell.folding_area());
    if (on > most) most = on, laid = &g;
  }
  if (laid == nullptr) {
    truth.reason = "no garment on the folding area";
    truth.laid_reason = "truth: " + truth.reason;
    return truth;
  }
  truth.type = laid->type;
  truth.garment_on_area =
      static_cast<double>(most) >= params.on_area_fraction * static_cast<double>(laid->mesh.vertices.size());
  const double flat_area = mesh_area(laid->mesh) / (laid->type == GarmentType::towel ? 1 : 2);  // towels are one layer
  truth.footprint_share = footprint_area(laid->mesh, params.footprint_cell_m) / flat_area;
  truth.corner_spread_m = corner_spread(*laid);
  const float table_top = cell.world().parameters().table_height_m;  // NaN: no table, the ground at 0
  const double table = std::isnan(table_top) ? 0.0 : table_top;
  for (const Eigen::Vector3f& v : laid->mesh.vertices) truth.height_m = std::max(truth.height_m, v.z() - table);
  const bool held = cell.gripper(0).holding() || (cell.arm_count() > 1 && cell.gripper(1).holding());
  if (!truth.garment_on_area) {
    truth.reason = "the " + std::string(to_string(laid->type)) + " lies partly off the folding area";
  } else if (held) {
    truth.reason = "a gripper still holds the garment";
  } else if (truth.height_m > params.max_height_m) {
    truth.reason = "it stands " + centimetres(truth.height_m) + " above the table (a folded one at most " +
                   centimetres(params.max_height_m) + ")";
  } else if (truth.corner_spread_m > params.corner_stack_m) {
    truth.reason = "its corners do not stack: one lies " + centimetres(truth.corner_spread_m) +
                   " from their mean (at most " + centimetres(params.corner_stack_m) + ")";
  } else if (truth.footprint_share > params.max_footprint_share) {
    truth.reason = "it covers " + std::to_string(static_cast<int>(std::lround(truth.footprint_share * 100))) +
                   " % of its flat area (at most " +
                   std::to_string(static_cast<int>(std::lround(params.max_footprint_share * 100))) + " %)";
  } else {
    truth.folded = true;
  }
  judge_laying(truth, cell.laid_between(), params);
  return truth;
}

std::vector<std::array<const char*, 2>> desired_point_pairs(GarmentType type) {
  switch (type) {
    case GarmentType::towel: return {{"corner_a", "corner_b"}, {"corner_c", "corner_d"}};
    case GarmentType::shorts:
    case GarmentType::trousers: return {{"left_waist", "right_waist"}};
    case GarmentType::tshirt:
    case GarmentType::shirt:
    case GarmentType::polo:
    case GarmentType::sweater: return {{"left_shoulder", "right_shoulder"}};
    case GarmentType::cap: break;
  }
  throw Error(ErrorCode::invalid_argument, "fold truth: a cap is not laid flat");
}

}  // namespace weft::hw_emul
