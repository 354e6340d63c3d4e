// Placing a pile on the workcell's table (workcell_layout.hpp).
#include "weft/hw_emul/workcell_layout.hpp"

#include <cmath>

#include "weft/core/error.hpp"

namespace weft::hw_emul {

std::vector<Garment> on_pile_area(std::vector<Garment> garments, const WorkcellLayout& layout) {
  Eigen::AlignedBox2f box;
  for (const Garment& g : garments) {
    for (const auto& v : g.mesh.vertices) box.extend(v.head<2>());
  }
  require(!box.isEmpty() && box.min().allFinite() && box.max().allFinite(), ErrorCode::invalid_argument,
          "pile area: needs garments with finite vertices");
  const Eigen::Vector2f shift = layout.pile_centre.cast<float>() - box.center();
  for (Garment& g : garments) {
    for (auto& v : g.mesh.vertices) v.head<2>() += shift;
  }
  return garments;
}

}  // namespace weft::hw_emul
