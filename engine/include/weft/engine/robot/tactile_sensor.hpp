// The engine's view of the tactile pads on a gripper's jaws (seed 003 §V added them to close the grasp loop):
// whether the jaws feel something between them.
#pragma once

namespace weft::engine {

struct TactileReading {
  bool contact = false;
  int contact_points = 0;  // how many taxels (hw_emul: cloth particles) press on the pads
};

class TactileSensor {
 public:
  virtual ~TactileSensor() = default;
  virtual TactileReading read() const = 0;
};

}  // namespace weft::engine
