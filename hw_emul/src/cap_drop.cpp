// Dropping a cap on the table (cap_drop.hpp).
#include "weft/hw_emul/cap_drop.hpp"

#include <Eigen/Geometry>
#include <random>

#include "weft/core/error.hpp"
#include "weft/hw_emul/coat_check_truth.hpp"

namespace weft::hw_emul {
namespace {
constexpr float settled_speed_m_s = 0.01f;
constexpr int max_fall_frames = 600;  // 10 s of simulated time: a 50 cm fall, the bounce and the slump

// Uniform over rotations (Shoemake): a unit quaternion from three uniform numbers.
Eigen::Quaternionf random_orientation(std::mt19937_64& random) {
  std::uniform_real_distribution<float> u(0, 1);
  const float a = u(random), b = 6.2831853f * u(random), c = 6.2831853f * u(random);
  const float s = std::sqrt(1 - a), t = std::sqrt(a);
  return {t * std::cos(c), s * std::sin(b), s * std::cos(b), t * std::sin(c)};
}

Eigen::Vector3f centre_of(const std::vector<Eigen::Vector3f>& points) {
  Eigen::Vector3f c = Eigen::Vector3f::Zero();
  for (const auto& p : points) c += p;
  return c / static_cast<float>(points.size());
}

}  // namespace

Garment dropped_cap(const Garment& cap, const Eigen::Vector2f& centre, std::uint64_t seed, float height_m,
                    const ClothParameters& parameters) {
  require(height_m >= 0.05f && height_m <= 1.5f, ErrorCode::invalid_argument,
          "dropped cap: the drop height must be 0.05–1.5 m");
  std::mt19937_64 random(seed);
  const TriangleMesh rest = rest_mesh(cap);
  const Eigen::Quaternionf turn = random_orientation(random);
  const Eigen::Vector3f middle = centre_of(rest.vertices), at(centre.x(), centre.y(), height_m);
  std::vector<Eigen::Vector3f> start;
  for (const auto& v : rest.vertices) start.push_back(at + turn * (v - middle));
  ClothSimulation sim(rest, parameters);
  sim.set_positions(start);
  sim.step_until_settled(settled_speed_m_s, max_fall_frames);
  return moved_to(cap, sim.positions());
}

Eigen::Vector2d opening_heading(const Garment& cap) {
  const std::vector<int> rim = rim_vertices(cap.mesh);
  std::vector<Eigen::Vector3f> rim_points;
  for (int v : rim) rim_points.push_back(cap.mesh.vertices[static_cast<std::size_t>(v)]);
  const Eigen::Vector2d d = (centre_of(rim_points) - centre_of(cap.mesh.vertices)).head<2>().cast<double>();
  require(d.norm() > 1e-6, ErrorCode::invalid_argument, "opening heading: the rim's middle is the cap's");
  return d.normalized();
}

}  // namespace weft::hw_emul
