// Templates from flat procedural garments (spread_templates.hpp).
#include "weft/harness/robot/spread_templates.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "weft/hw_emul/garment.hpp"

namespace weft::harness {
namespace {

// The garment's triangles projected on its plane and filled into a mask, two cells of margin around them.
engine::Contour2 flat_contour(const hw_emul::Garment& garment, int points, double cell_m) {
  Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (const auto& v : garment.mesh.vertices)
    lo = lo.cwiseMin(v.head<2>().cast<double>()), hi = hi.cwiseMax(v.head<2>().cast<double>());
  const Eigen::Vector2d origin = lo - Eigen::Vector2d::Constant(2 * cell_m);
  const auto cell = [&](const Eigen::Vector3f& v) {
    const Eigen::Vector2d c = (v.head<2>().cast<double>() - origin) / cell_m;
    return cv::Point(static_cast<int>(std::lround(c.x())), static_cast<int>(std::lround(c.y())));
  };
  const Eigen::Vector2d size = (hi - origin) / cell_m;
  cv::Mat mask = cv::Mat::zeros(static_cast<int>(size.y()) + 3, static_cast<int>(size.x()) + 3, CV_8UC1);
  for (const auto& t : garment.mesh.triangles) {
    const cv::Point corners[3] = {cell(garment.mesh.vertices[static_cast<std::size_t>(t[0])]),
                                  cell(garment.mesh.vertices[static_cast<std::size_t>(t[1])]),
                                  cell(garment.mesh.vertices[static_cast<std::size_t>(t[2])])};
    cv::fillConvexPoly(mask, corners, 3, cv::Scalar(1));
  }
  Image<std::uint8_t> image(mask.cols, mask.rows, 1);
  for (int y = 0; y < mask.rows; ++y) {
    for (int x = 0; x < mask.cols; ++x) image.at(x, y) = mask.at<std::uint8_t>(y, x);
  }
  engine::Contour2 border;
  for (const Eigen::Vector2i& p : engine::outer_border(image.view()))
    border.push_back(origin + cell_m * p.cast<double>());
  return engine::counter_clockwise(engine::resample_closed(border, points));
}

}  // namespace

std::map<std::string, engine::Contour2> spread_templates(const std::vector<std::string>& class_names,
                                                         std::uint64_t seed, int points, double cell_m) {
  std::map<std::string, engine::Contour2> templates;
  for (const std::string& name : class_names) {
    const std::string type = name.substr(0, name.find('/'));
    if (templates.count(type) != 0) continue;
    templates[type] = flat_contour(hw_emul::make_garment(hw_emul::parse_garment_type(type), seed), points, cell_m);
  }
  return templates;
}

}  // namespace weft::harness
