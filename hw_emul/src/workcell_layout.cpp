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

WorkcellLayout coat_check_layout() {
  WorkcellLayout layout;
  layout.pile_centre = {0.0, 0.05};  // the middle of the table, under the base camera
  // The camera 0.75 m from where the held cap's rim hangs, 30° below it: the 18 cm opening spans about
  // 120 × 60 px, as in the `cap-hanging` scene the boundary detector is tested on.
  const Eigen::Vector3f rim(0.1f, -0.2f, 0.98f);
  layout.view_camera_target = rim;
  layout.view_camera_eye = rim + 0.75f * Eigen::Vector3f(0, -std::cos(0.7854f), -std::sin(0.7854f));
  layout.view_camera = CameraIntrinsics{525, 525, 319.5, 239.5, 640, 480};
  return layout;
}

}  // namespace weft::hw_emul
