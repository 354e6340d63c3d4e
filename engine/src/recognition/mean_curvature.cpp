// Mean curvature of a depth surface by central differences (see mean_curvature.hpp).
#include "weft/engine/recognition/mean_curvature.hpp"

#include <cmath>

#include "weft/core/error.hpp"

namespace weft::engine {
namespace {

float curvature_at(ConstImageView<float> z, int x, int y, float focal_px) {
  float n[3][3];
  for (int j = -1; j <= 1; ++j) {
    for (int i = -1; i <= 1; ++i) {
      n[j + 1][i + 1] = z.at(x + i, y + j);
      if (!std::isfinite(n[j + 1][i + 1])) return 0.0f;
    }
  }
  const double h = n[1][1] / focal_px;  // metres between pixel centres at this range
  if (!(h > 0)) return 0.0f;
  const double zx = (n[1][2] - n[1][0]) / (2 * h), zy = (n[2][1] - n[0][1]) / (2 * h);
  const double zxx = (n[1][2] - 2.0 * n[1][1] + n[1][0]) / (h * h);
  const double zyy = (n[2][1] - 2.0 * n[1][1] + n[0][1]) / (h * h);
  const double zxy = (n[2][2] - n[2][0] - n[0][2] + n[0][0]) / (4 * h * h);
  const double g = 1 + zx * zx + zy * zy;
  return static_cast<float>(((1 + zx * zx) * zyy - 2 * zx * zy * zxy + (1 + zy * zy) * zxx) / (2 * std::pow(g, 1.5)));
}

}  // namespace

Image<float> arf_view_channels(ConstImageView<float> depth_m, float focal_px) {
  require(!depth_m.empty() && depth_m.planes == 1, ErrorCode::invalid_argument,
          "ARF channels need one depth plane, not " + describe_size(depth_m));
  require(focal_px > 0, ErrorCode::invalid_argument, "focal length must be positive");
  Image<float> view(depth_m.width, depth_m.height, 2, 0.0f);
  for (int y = 0; y < depth_m.height; ++y) {
    for (int x = 0; x < depth_m.width; ++x) {
      view.at(x, y, 0) = depth_m.at(x, y);
      const bool inner = x > 0 && y > 0 && x + 1 < depth_m.width && y + 1 < depth_m.height;
      view.at(x, y, 1) = inner ? curvature_at(depth_m, x, y, focal_px) : 0.0f;
    }
  }
  return view;
}

}  // namespace weft::engine
