// How much robot time each emulated action takes: the durations seed 002 §VII-B reports for its dual-arm
// robot at moderate speed, and, where no paper gives one, an assumption marked as such. hw_emul's README
// carries the same table.
#pragma once

namespace weft::hw_emul {

struct ActionDurations {
  double grasp_from_pile_s = 20;  // seed 002 §VII-B: "the robot completes the grasping in 20 seconds"
  double spreading_step_s = 50;   // seed 002 §VII-B: "each spreading step is executed in approximately 50 s"
  double fold_s = 30;             // seed 002 §VII-B: "the folding action is performed in about 30 seconds"
  // Seed 002 §VII-B: finding and picking two desired grasp points takes "slightly over 2 minutes" with about
  // 5 viewpoints; with the viewpoint rotations below that leaves ≈ 40 s per regrasp: (125 − 5 · 9) / 2.
  double regrasp_s = 40;
  // Seed 003 §V: the garment is turned 360° each way while ≈ 550 depth frames are taken at 30 Hz, ≈ 18 s for
  // two turns, so ≈ 9 s per turn about the gripper axis; a rotation by θ takes |θ| / 2π of this.
  double rotation_per_turn_s = 9;
  double place_flat_s = 30;        // assumed: seed 003 §V lays the garment flat "with a simple move"
  double ir_scan_s = 4;            // assumed: seed 003 §IV-B's sweep across one fold at the regrasp height
  double gripper_actuation_s = 1;  // assumed: opening or closing the jaws
  double free_move_s = 5;          // assumed: a move of the arm with nothing to do on the way
};

}  // namespace weft::hw_emul
