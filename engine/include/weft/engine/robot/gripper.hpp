// The engine's view of a jaw gripper: open, close, and whether it holds something (a real gripper knows
// no more: which object it holds is hw_emul's truth, never the loop's).
#pragma once

namespace weft::engine {

class Gripper {
 public:
  virtual ~Gripper() = default;
  virtual double max_opening_m() const = 0;
  virtual double opening_m() const = 0;
  virtual void open() = 0;  // lets go of whatever it holds
  // Closes the jaws; returns whether something is now held between them.
  virtual bool close() = 0;
  virtual bool holding() const = 0;
};

}  // namespace weft::engine
