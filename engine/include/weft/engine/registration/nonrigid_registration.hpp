// Non-rigid registration (seed 003 §IV-A, eqs. 8–13): the vertices of the rigidly registered source S̄ move
// to minimise E_fit (squared field distance of the triangle barycentres, area-weighted) + κE_area + βE_angle
// + αE_hinge (changes of area, corner angles and hinge angles relative to S̄), by Levenberg–Marquardt.
#pragma once

#include "weft/core/distance_field.hpp"
#include "weft/core/mesh.hpp"
#include "weft/kernels/backend.hpp"

namespace weft::engine {

struct NonrigidOptions {
  // Eq. (10)'s coefficients. E_fit is m²·m², E_area and E_angle are m², E_hinge is dimensionless, so κ and
  // β carry m² and α m⁴; the defaults suit garment-sized meshes with centimetre-sized triangles.
  double kappa = 1e-4;
  double beta = 1e-4;
  double alpha = 1e-7;
  int max_iterations = 30;
  double initial_damping = 1e-3;        // λ of the first step, relative to diag(JᵀJ)
  double min_relative_decrease = 1e-7;  // stop when an accepted step lowers E by less than this fraction
};

struct NonrigidEnergy {
  double fit = 0, area = 0, angle = 0, hinge = 0;  // eqs. (9), (11), (12), (13), before their coefficients
  double total = 0;                                // eq. (8) with eq. (10)'s coefficients
};

struct NonrigidResult {
  TriangleMesh mesh;  // S, the deformed source
  NonrigidEnergy before, after;
  int iterations = 0;  // LM steps tried (accepted or not)
};

// The energy of `mesh` (same topology as `rigid`, S̄) against the target's field; correspondences come from
// the `icp` hot path at the barycentres (backend from ctx).
NonrigidEnergy nonrigid_energy(const TriangleMesh& mesh, const TriangleMesh& rigid, const DistanceField& target,
                               const NonrigidOptions& options, const ExecutionContext& ctx = {});

// Minimises eq. (8) from S = S̄. The Jacobian is analytic (forward-mode automatic differentiation of each
// triangle's and hinge's residuals, Eigen's AutoDiffScalar; the fit residual's is exact for a held
// correspondence); the damped normal equations are solved by sparse Cholesky. Throws weft::Error for a mesh
// without triangles, a degenerate (zero-area) triangle in S̄ or non-positive coefficients.
NonrigidResult register_nonrigid(const TriangleMesh& rigid, const DistanceField& target,
                                 const NonrigidOptions& options = {}, const ExecutionContext& ctx = {});

}  // namespace weft::engine
