// Seed 003 §IV-A's registration, end to end: scale the source to the target (eqs. 6–7), align the centres,
// rigid ICP on the target's fast-swept distance field, then optionally the non-rigid step (eqs. 8–13).
#pragma once

#include "weft/core/mesh.hpp"
#include "weft/core/rigid_transform.hpp"
#include "weft/engine/registration/nonrigid_registration.hpp"
#include "weft/engine/registration/rigid_icp.hpp"
#include "weft/kernels/backend.hpp"

namespace weft::engine {

struct RegistrationOptions {
  int grid_resolution = 128;  // distance-field points per axis
  float grid_padding_m = 0.1f;
  bool scale = true;  // eqs. (6)–(7); off when both meshes are already in the same units and size
  IcpOptions icp{};
  bool nonrigid = false;
  NonrigidOptions nonrigid_options{};
};

struct RegistrationResult {
  double scale = 1;         // l_T / l_S applied about the source's centre
  IcpResult rigid;          // the rigid motion after scaling and centring
  RigidTransform total;     // source (scaled) → target, centring included
  TriangleMesh registered;  // the source scaled, moved and (with nonrigid) deformed
  bool deformed = false;
  NonrigidEnergy nonrigid_before, nonrigid_after;
  double field_ms = 0, rigid_ms = 0, nonrigid_ms = 0;
};

// A target without triangles (a point cloud) is registered to as points: each point a degenerate triangle.
// Non-rigid registration needs source triangles (weft::Error otherwise).
RegistrationResult register_meshes(const TriangleMesh& source, const TriangleMesh& target,
                                   const RegistrationOptions& options, const ExecutionContext& ctx = {});

}  // namespace weft::engine
