// The distance field of a target mesh by the fast sweeping method (Zhao, "A fast sweeping method for
// Eikonal equations", Math. Comp. 2005), in its closest-point form (Tsai, "Rapid and accurate computation
// of the distance function using grids", JCP 2002): exact closest points are seeded at the grid points near
// the surface, then Gauss-Seidel sweeps in the 2³ alternating orderings let every grid point take an
// upwind neighbour's closest point when it is nearer. Seed 003 §IV-A precomputes its ICP grid this way.
#pragma once

#include "weft/core/distance_field.hpp"
#include "weft/core/mesh.hpp"

namespace weft::engine {

struct FastSweepingOptions {
  int seed_band_cells = 1;  // seeds: grid points within this many cells of a triangle's bounding box
  int sweep_rounds = 1;     // rounds of the 8 orderings; one reaches every grid point from the seeds
  int threads = 0;          // threads for seeding and sweeps (0: every core); the result does not depend on it
};

// The field on `grid` around `target` (weft::validate'd, at least one triangle). Every grid point gets
// a closest point that is a true point of the mesh, so the stored distance is never below the exact one;
// its excess is measured against exact_distance_field in tests/unit/icp_test.cpp.
DistanceField fast_sweeping_field(const TriangleMesh& target, const GridSpec& grid,
                                  const FastSweepingOptions& options = {});

}  // namespace weft::engine
