// The reference PCA projection (weft/reference/descriptor_pca.hpp).
#include "weft/reference/descriptor_pca.hpp"

#include <limits>

namespace weft::reference {

void project_pca(ConstImageView<float> descriptors, ConstImageView<std::uint8_t> valid, const float* mean,
                 const float* components, int dimensions, ImageView<float> projected) {
  const int length = descriptors.planes;
  for (int y = 0; y < descriptors.height; ++y) {
    for (int x = 0; x < descriptors.width; ++x) {
      for (int k = 0; k < dimensions; ++k) {
        if (valid.at(x, y) == 0) {
          projected.at(x, y, k) = std::numeric_limits<float>::quiet_NaN();
          continue;
        }
        double sum = 0;
        for (int j = 0; j < length; ++j) {
          sum += static_cast<double>(components[k * length + j]) *
                 (static_cast<double>(descriptors.at(x, y, j)) - static_cast<double>(mean[j]));
        }
        projected.at(x, y, k) = static_cast<float>(sum);
      }
    }
  }
}

}  // namespace weft::reference
