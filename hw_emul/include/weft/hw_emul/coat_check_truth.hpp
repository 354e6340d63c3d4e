// hw_emul's truth for seed 004 §V-B's stages, from the cloth's particles and the grippers' grasps: what the
// trials judge the engine's own checks against, and which the engine never sees.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "weft/core/mesh.hpp"
#include "weft/hw_emul/workcell.hpp"

namespace weft::hw_emul {

// The vertices of the mesh's open boundary (the edges only one triangle uses) in walking order: a cap's
// rim. Throws weft::Error when the boundary is not one closed loop.
std::vector<int> rim_vertices(const TriangleMesh& mesh);

// Truth judges the perceived boundary against the rim within these distances (metres, 3D): a corner half
// the jaws' 8 cm opening off the rim could put them beside it, and on average a quarter of it.
struct BoundaryTolerance {
  double mean_m = 0.02;  // the polygon's corners from the rim, on average
  double max_m = 0.04;   // any corner from the rim
};

struct BoundaryTruth {
  bool perceived = false;
  double mean_m = 0, max_m = 0;  // the corners' distances to the rim; 0 for no polygon
  // The share of the rim's vertices within max_m of the polygon's edges: how much of the opening it traces
  // (reported, not judged: a polygon along part of a flattened rim is on it all the same).
  double rim_covered = 0;
  std::string reason;  // why not perceived
};

// `polygon_world`: the engine's 3D boundary polygon in the world frame; the rim is garment 1's, as it is now.
BoundaryTruth boundary_truth(const ClothWorld& world, const std::vector<Eigen::Vector3d>& polygon_world,
                             const BoundaryTolerance& tolerance = {});

// Picked: `arm`'s gripper holds the cap (garment 1) and no part of it touches the table.
bool cap_picked(Workcell& cell, int arm);

struct RimHoldTruth {
  bool held = false;
  int rim_particles = 0;  // of the rim, between the jaws
  double arc_share = 0;   // the shortest arc of the rim that covers them, as a share of the whole rim
  double arc_m = 0;       // … and its length along the rim as made
  std::string reason;     // why the rim is not held
};

// Seed 004 §V-B.4: the regrasp holds the boundary when `arm`'s jaws hold rim particles of garment 1 on one
// side only. Jaws 2 cm wide that cross the rim once hold it over their width and a mesh spacing either side;
// rim particles spread along more than `max_arc_m` of it mean the rim runs through the jaws twice: they
// also squeeze its opposite part (Fig. 9c).
RimHoldTruth rim_hold_truth(Workcell& cell, int arm, double max_arc_m = 0.06);

}  // namespace weft::hw_emul
