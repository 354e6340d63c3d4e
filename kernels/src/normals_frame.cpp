// Window reach and plane centring for the integral-image normals backends.
#include "normals_frame.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace weft::normals {

int largest_cap_side(const OrganizedCloud& cloud, const NormalParams& params) {
  const float limit = static_cast<float>(cloud.width() + cloud.height());
  float cap = params.normal_smoothing_size;
  if (params.depth_dependent_smoothing) {
    float z_max = -std::numeric_limits<float>::infinity();
    const float* z = cloud.z.data();
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (std::isfinite(z[i])) z_max = std::max(z_max, z[i]);
    }
    cap = params.normal_smoothing_size + z_max / 10.0f;
  }
  return cap > 2.0f ? static_cast<int>(std::floor(std::min(cap, limit))) : 0;
}

PlaneFrame plane_frame(const OrganizedCloud& c, int r0, int r1) {
  PlaneFrame frame;
  double sum[3] = {0.0, 0.0, 0.0};
  double count = 0.0;
  for (int v = r0; v < r1; ++v) {
    for (int u = 0; u < c.width(); ++u) {
      if (!c.valid(u, v)) continue;
      sum[0] += c.x.at(u, v);
      sum[1] += c.y.at(u, v);
      sum[2] += c.z.at(u, v);
      count += 1.0;
    }
  }
  if (count == 0.0) return frame;
  for (int k = 0; k < 3; ++k) frame.reference[k] = sum[k] / count;
  double spread = 0.0;
  for (int v = r0; v < r1; ++v) {
    for (int u = 0; u < c.width(); ++u) {
      if (!c.valid(u, v)) continue;
      spread = std::max({spread, std::fabs(c.x.at(u, v) - frame.reference[0]),
                         std::fabs(c.y.at(u, v) - frame.reference[1]), std::fabs(c.z.at(u, v) - frame.reference[2])});
    }
  }
  int exponent = 0;
  std::frexp(spread, &exponent);
  frame.scale = std::ldexp(1.0, -exponent);
  return frame;
}

}  // namespace weft::normals
