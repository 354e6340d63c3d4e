// The signed dihedral angle of two triangles that share an edge, and its gradient: what the cloth's
// bending constraints (cloth_simulation.hpp) hold at its rest value.
#pragma once

#include <Eigen/Core>
#include <array>

namespace weft::hw_emul {

struct DihedralAngle {
  float angle = 0;                            // radians in (−π, π]: 0 when the triangles are coplanar and unfolded
  std::array<Eigen::Vector3f, 4> gradient{};  // ∂angle/∂x for the vertices in the order given
  bool degenerate = true;                     // a triangle or the edge has no extent: no angle
};

// Triangles (a, b, c) and (b, a, d) share the edge a–b; c and d are the far corners. The angle is
// positive when the triangles fold so that d moves along the first triangle's normal (a−c)×(b−c).
// Gradient after Bridson, Marino & Fedkiw 2003 (§4.1).
DihedralAngle dihedral_angle(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                             const Eigen::Vector3f& d);

}  // namespace weft::hw_emul
