// The workspace-box reachability stand-in (see the header).
#include "weft/engine/robot/workspace_box.hpp"

namespace weft::engine {

bool reachable(const WorkspaceBox& box, float x, float y, float z) {
  // Written as "inside" comparisons so that NaN fails every one.
  return x >= box.min_x && x <= box.max_x && y >= box.min_y && y <= box.max_y && z >= box.min_z && z <= box.max_z;
}

}  // namespace weft::engine
