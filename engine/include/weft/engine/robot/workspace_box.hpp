// Reachability for the pick-up stage (seed 002 §III-B's inverse-kinematics test), until the engine has an
// arm interface that can answer it: a documented box of camera-frame positions the arm is known to reach.
// It is a stand-in, not kinematics, and it does answer "no" outside the box.
#pragma once

namespace weft::engine {

// Axis-aligned in the camera frame (metres; x right, y down, z forward). The default is the table in front
// of a Kinect 0.7–1.5 m above and ahead of it, ±0.45 m to either side.
struct WorkspaceBox {
  float min_x = -0.45f, max_x = 0.45f;
  float min_y = -0.40f, max_y = 0.40f;
  float min_z = 0.50f, max_z = 1.50f;
};

// Whether (x, y, z) lies inside the box (a NaN coordinate never does).
bool reachable(const WorkspaceBox& box, float x, float y, float z);

}  // namespace weft::engine
