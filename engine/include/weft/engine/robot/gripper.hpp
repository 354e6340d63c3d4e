// The engine's view of a jaw gripper: open, close, and what it holds.
#pragma once

#include <vector>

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
  // The ids of the objects held (garment ids in hw_emul; a real gripper may only know "something").
  virtual std::vector<int> held_objects() const = 0;
};

}  // namespace weft::engine
