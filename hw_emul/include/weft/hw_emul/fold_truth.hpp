// hw_emul's truth about a folding episode, which the engine never sees: which garment lies on the folding
// area, of what type, and whether it is folded as a garment of that type should be (seed 002 Fig. 1i–k,
// Fig. 11). Judged from the cloth's mesh and the garment's own landmarks, not from anything the engine saw.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "weft/hw_emul/garment.hpp"

namespace weft::hw_emul {

class Workcell;

struct FoldTruthParams {
  double on_area_fraction = 0.9;  // this share of the garment's vertices on the folding area: it lies there
  // Folded in half twice (towels, the lower body) or sides in then in half (the upper body), its four outer
  // corners (below) stack: each this close to their mean. Seed 002 gives no tolerance; a quarter of a
  // towel's 40 cm width is what a fold 5 cm off its line leaves.
  double corner_stack_m = 0.12;
  // Two folds leave a quarter of the flat area, three about a fifth; a crumpled, unfolded garment covers far
  // more than this share of its flat area.
  double max_footprint_share = 0.4;
  // Folded flat by the loop's g-folds, hw_emul's towels, shorts and T-shirts stand up to 6.8 cm at their
  // rounded creases (a towel folded twice at its landmarks 2.8 cm), so the bound is 7 cm. Crumpled heaps
  // stand 4–8 cm too (18 of them, towels, shorts, T-shirts): the corners tell a heap from a fold (the heaps'
  // lie 25–42 cm from their mean); the height rejects a lump or a flap standing up, or a garment still in
  // the air.
  double max_height_m = 0.07;
  double footprint_cell_m = 0.01;  // raster of the top-down footprint
  // A desired point was grasped when the gripper let go this close to it (seed 002 §VII-B's 10 cm).
  double desired_point_m = 0.10;
};

struct FoldTruth {
  bool garment_on_area = false;
  GarmentType type = GarmentType::towel;  // of the garment most on the folding area
  bool folded = false;
  double corner_spread_m = 0;  // the four corners' largest distance from their mean
  double footprint_share = 0;  // top-down footprint over the flat area (half the two-layer mesh's area)
  double height_m = 0;         // its highest vertex above the table
  std::string reason;          // why it is not folded; empty when it is
  // Seed 002 Fig. 1e–f: the garment was stretched and laid between a pair of its desired points.
  bool laid_at_desired_points = false;
  std::string laid_reason;  // why not; empty when it was
  // Seed 002 §VII-B: a pick-up lifts a single item. The most garments one hold-up lifted (Workcell::lift_log).
  int garments_lifted = 0;
};

// The pairs of landmarks a garment of `type` is laid flat between (seed 002 Fig. 1d–f): a towel's short
// edge's corners, a top's shoulders, a lower body's waist corners. Throws weft::Error for a cap.
std::vector<std::array<const char*, 2>> desired_point_pairs(GarmentType type);

// The four landmarks that a correctly folded garment of `type` stacks: a towel's corners; the lower body's
// leg hems' outer corners and waist corners; the upper body's hem corners and shoulders. Throws weft::Error
// for a cap, which is not folded.
std::array<const char*, 4> folded_corner_landmarks(GarmentType type);

// Judges the garment most on `cell`'s folding area as it lies now (a caller judging an episode settles the
// cloth first: what the robot let go of in the air falls), and what the episode's hold-ups lifted. Not folded when no
// garment lies there, a gripper still holds cloth, it stands too high, its corners do not stack or its footprint is too
// large.
FoldTruth fold_truth(Workcell& cell, const FoldTruthParams& params = {});

}  // namespace weft::hw_emul
