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

DihedralAngle dihedral_angle(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                             const Eigen::Vector3f& d) {
  DihedralAngle out;
  const Eigen::Vector3f edge = b - a;
  const float length = edge.norm();
  const Eigen::Vector3f n1 = edge.cross(c - a), n2 = (a - b).cross(d - b);
  const float area1 = n1.norm(), area2 = n2.norm();  // twice each triangle's area
  if (length < 1e-9f || area1 < 1e-12f || area2 < 1e-12f) return out;
  const Eigen::Vector3f u1 = n1 / area1, u2 = n2 / area2, e = edge / length;
  out.angle = atan2_polynomial(e.dot(u2.cross(u1)), u1.dot(u2));
  const float h1 = area1 / length, h2 = area2 / length;  // the far corners' heights above the edge
  const Eigen::Vector3f gc = u1 / h1, gd = u2 / h2;
  const float sc = (c - a).dot(e) / length, sd = (d - a).dot(e) / length;  // their feet along the edge, a = 0, b = 1
  out.gradient = {-(1 - sc) * gc - (1 - sd) * gd, -sc * gc - sd * gd, gc, gd};
  out.degenerate = false;
  return out;
}

}  // namespace weft::hw_emul
