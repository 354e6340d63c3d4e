// The polygonal garment models (polygon_model.hpp). The mean shapes are an adult medium of each type laid
// flat, front up, its bottom towards −y; proportions follow the garments of Fig. 16 of seed 002.
#include "weft/engine/folding/polygon_model.hpp"

#include <cmath>
#include <numbers>

#include "weft/core/error.hpp"

namespace weft::folding {
namespace {
// Stated deviations: 15° for every inner angle, 25 % of each relative edge length. Wide enough for the
// garments' ±8 % proportions and a laid garment's imperfect spread, narrow enough to tell a sleeve from
// the body (seed 002 learns these; it gives no values).
constexpr double angle_sd = 15 * std::numbers::pi / 180, length_share = 0.25;

PolygonModel towel() {
  return model_from_shape("towel", {"corner_bottom_left", "corner_bottom_right", "corner_top_right", "corner_top_left"},
                          {{-0.25, -0.35}, {0.25, -0.35}, {0.25, 0.35}, {-0.25, 0.35}}, angle_sd, length_share);
}

PolygonModel upper_body(const std::string& garment, bool long_sleeves) {
  // Sleeve ends: short sleeves stick out sideways from the shoulder, long ones slant down beside the body.
  const Eigen::Vector2d outer = long_sleeves ? Eigen::Vector2d(0.50, -0.20) : Eigen::Vector2d(0.42, 0.18);
  const Eigen::Vector2d inner = long_sleeves ? Eigen::Vector2d(0.40, -0.26) : Eigen::Vector2d(0.34, 0.06);
  std::vector<Eigen::Vector2d> shape = {{-0.24, -0.36},          {0.24, -0.36}, {0.24, 0.12},  {inner.x(), inner.y()},
                                        {outer.x(), outer.y()},  {0.16, 0.36},  {-0.16, 0.36}, {-outer.x(), outer.y()},
                                        {-inner.x(), inner.y()}, {-0.24, 0.12}};
  return model_from_shape(garment,
                          {"bottom_left", "bottom_right", "armpit_right", "sleeve_right_inner", "sleeve_right_outer",
                           "shoulder_right", "shoulder_left", "sleeve_left_outer", "sleeve_left_inner", "armpit_left"},
                          shape, angle_sd, length_share);
}

PolygonModel lower_body(const std::string& garment, double leg_m) {
  const double crotch = leg_m - 0.3;  // the rise is 0.3 m at every length
  return model_from_shape(
      garment,
      {"leg_left_outer", "leg_left_inner", "crotch", "leg_right_inner", "leg_right_outer", "waist_right", "waist_left"},
      {{-0.30, 0}, {-0.05, 0}, {0, crotch}, {0.05, 0}, {0.30, 0}, {0.25, leg_m}, {-0.25, leg_m}}, angle_sd,
      length_share);
}

}  // namespace

double inner_angle(const Eigen::Vector2d& previous, const Eigen::Vector2d& at, const Eigen::Vector2d& next) {
  const Eigen::Vector2d u = next - at, v = previous - at;
  const double a = std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));  // from u to v, counter-clockwise
  return a < 0 ? a + 2 * std::numbers::pi : a;
}

double signed_area(const std::vector<Eigen::Vector2d>& polygon) {
  double twice = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return twice / 2;
}

PolygonModel model_from_shape(const std::string& garment, const std::vector<std::string>& vertex_names,
                              const std::vector<Eigen::Vector2d>& shape, double angle_sd_rad, double length_sd_share) {
  const std::size_t m = shape.size();
  require(m >= 3 && vertex_names.size() == m, ErrorCode::invalid_argument,
          "polygon model: needs at least 3 vertices, each with a name");
  require(angle_sd_rad > 0 && length_sd_share > 0, ErrorCode::invalid_argument,
          "polygon model: deviations must be positive");
  require(signed_area(shape) > 0, ErrorCode::invalid_argument,
          "polygon model '" + garment + "': the shape is not counter-clockwise");
  double perimeter = 0;
  for (std::size_t i = 0; i < m; ++i) perimeter += (shape[(i + 1) % m] - shape[i]).norm();
  PolygonModel model{garment, vertex_names, shape, {}, {}, {}, {}};
  for (std::size_t i = 0; i < m; ++i) {
    const double length = (shape[(i + 1) % m] - shape[i]).norm() / perimeter;
    require(length > 1e-9, ErrorCode::invalid_argument, "polygon model '" + garment + "': two vertices coincide");
    model.angle_mean_rad.push_back(inner_angle(shape[(i + m - 1) % m], shape[i], shape[(i + 1) % m]));
    model.angle_sd_rad.push_back(angle_sd_rad);
    model.length_mean.push_back(length);
    model.length_sd.push_back(length_sd_share * length);
  }
  return model;
}

PolygonModel polygon_model(const std::string& garment_type) {
  if (garment_type == "towel") return towel();
  if (garment_type == "tshirt") return upper_body("tshirt", false);
  if (garment_type == "shirt") return upper_body("shirt", true);
  if (garment_type == "shorts") return lower_body("shorts", 0.55);
  if (garment_type == "trousers") return lower_body("trousers", 1.0);
  throw Error(ErrorCode::invalid_argument, "polygon model: no model of garment type '" + garment_type + "'");
}

}  // namespace weft::folding
