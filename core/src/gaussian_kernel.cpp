// The sampled, normalized Gaussian shared by every backend (see the header).
#include "weft/core/gaussian_kernel.hpp"

#include <cmath>
#include <string>

#include "weft/core/error.hpp"

namespace weft {

int gaussian_radius(double sigma_px) {
  require(std::isfinite(sigma_px) && sigma_px > 0 && sigma_px <= 64, ErrorCode::invalid_argument,
          "Gaussian sigma " + std::to_string(sigma_px) + " px is outside (0, 64]");
  return static_cast<int>(std::ceil(3.0 * sigma_px));
}

std::vector<float> gaussian_half_kernel(double sigma_px) {
  const int radius = gaussian_radius(sigma_px);
  std::vector<double> taps(static_cast<std::size_t>(radius) + 1);
  double total = 0;
  for (int k = 0; k <= radius; ++k) {
    taps[k] = std::exp(-static_cast<double>(k) * k / (2.0 * sigma_px * sigma_px));
    total += k == 0 ? taps[k] : 2.0 * taps[k];
  }
  std::vector<float> half(taps.size());
  for (std::size_t k = 0; k < taps.size(); ++k) half[k] = static_cast<float>(taps[k] / total);
  return half;
}

}  // namespace weft
