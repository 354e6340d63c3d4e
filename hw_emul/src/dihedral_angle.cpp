// The dihedral angle and its gradient (dihedral_angle.hpp). Moving a far corner along its triangle's normal
// turns that triangle about the shared edge by the distance over the corner's height above the edge; the
// edge's ends take the rest so that a rigid translation changes nothing (the gradients sum to zero).
#include "weft/hw_emul/dihedral_angle.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace weft::hw_emul {
namespace {

// atan on [−1, 1] by a degree-11 odd minimax polynomial (error under 1e-5 rad): libm's atan2f was a fifth of
// a cloth step, and a polynomial gives the same bits on every machine.
float atan_unit(float z) {
  const float z2 = z * z;
  return z * (0.99997726f +
              z2 * (-0.33262347f + z2 * (0.19354346f + z2 * (-0.11643287f + z2 * (0.05265332f + z2 * -0.01172120f)))));
}

float atan2_polynomial(float y, float x) {
  const float ax = std::abs(x), ay = std::abs(y);
  if (ax == 0 && ay == 0) return 0;
  float a = ay <= ax ? atan_unit(ay / ax) : 0.5f * std::numbers::pi_v<float> - atan_unit(ax / ay);  // [0, π/2]
  if (x < 0) a = std::numbers::pi_v<float> - a;
  return y < 0 ? -a : a;
}

}  // namespace

// Unnormalised: with n₁ = e × (c − a), n₂ = (a − b) × (d − b) and L = |e|, atan2 of e·(n₂ × n₁) and
// L n₁·n₂ is the angle between the unit normals (both arguments carry the factor L |n₁| |n₂|), and a far
// corner's height above the edge is |nᵢ| / L. One square root and three divisions: this is a hot loop of
// the cloth step.
DihedralAngle dihedral_angle(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                             const Eigen::Vector3f& d) {
  DihedralAngle out;
  const Eigen::Vector3f edge = b - a;
  const float length2 = edge.squaredNorm();
  const Eigen::Vector3f n1 = edge.cross(c - a), n2 = (a - b).cross(d - b);
  const float area1_2 = n1.squaredNorm(), area2_2 = n2.squaredNorm();  // (twice each triangle's area)²
  if (length2 < 1e-18f || area1_2 < 1e-24f || area2_2 < 1e-24f) return out;
  const float length = std::sqrt(length2);
  out.angle = atan2_polynomial(edge.dot(n2.cross(n1)), length * n1.dot(n2));
  const Eigen::Vector3f gc = (length / area1_2) * n1, gd = (length / area2_2) * n2;  // uᵢ / hᵢ
  const float inverse_length2 = 1 / length2;
  const float sc = (c - a).dot(edge) * inverse_length2, sd = (d - a).dot(edge) * inverse_length2;  // feet: a = 0, b = 1
  out.gradient = {-(1 - sc) * gc - (1 - sd) * gd, -sc * gc - sd * gd, gc, gd};
  out.degenerate = false;
  return out;
}

}  // namespace weft::hw_emul
