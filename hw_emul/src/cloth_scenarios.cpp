// Cloth scenarios: all garments of a scenario share one simulation, so they collide with each other too.
#include "weft/hw_emul/cloth_scenarios.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "weft/core/error.hpp"

namespace weft::hw_emul {
namespace {

constexpr float settled_speed_m_s = 0.01f;
constexpr int max_settle_frames = 360;  // 6 s of simulated time

float uniform(std::mt19937_64& random, float lo, float hi) {
  return lo + (hi - lo) * static_cast<float>(random() >> 11) * 0x1.0p-53f;
}

// Compresses the garment's flat pattern around its centre and adds smooth seeded bumps: the start of a
// crumple.
std::vector<Eigen::Vector3f> crumpled_start(const std::vector<Eigen::Vector3f>& pattern, std::mt19937_64& random,
                                            float drop_height) {
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  for (const auto& v : pattern) centre += v;
  centre /= static_cast<float>(pattern.size());
  const float squeeze = uniform(random, 0.55f, 0.75f);
  const float yaw = uniform(random, -3.14159f, 3.14159f);
  const Eigen::Matrix2f turn = Eigen::Rotation2Df(yaw).toRotationMatrix();
  float phase[3], kx[3], ky[3];
  for (int k = 0; k < 3; ++k)
    phase[k] = uniform(random, 0, 6.28f), kx[k] = uniform(random, -25, 25), ky[k] = uniform(random, -25, 25);
  std::vector<Eigen::Vector3f> start;
  for (const auto& v : pattern) {
    const Eigen::Vector2f planar = turn * (squeeze * Eigen::Vector2f(v.x() - centre.x(), v.y() - centre.y()));
    float bump = 0;
    for (int k = 0; k < 3; ++k) bump += 0.02f * std::sin(kx[k] * v.x() + ky[k] * v.y() + phase[k]);
    start.emplace_back(planar.x(), planar.y(), drop_height + v.z() + bump);
  }
  return start;
}

}  // namespace

std::vector<Garment> drop_and_crumple(const std::vector<Garment>& garments, std::uint64_t seed,
                                      const ClothParameters& parameters) {
  require(!garments.empty(), ErrorCode::invalid_argument, "drop_and_crumple needs at least one garment");
  std::mt19937_64 random(seed);
  std::vector<int> first_vertex;
  ClothSimulation sim(combined_rest_mesh(garments, first_vertex), parameters);
  std::vector<Eigen::Vector3f> start;
  for (std::size_t i = 0; i < garments.size(); ++i) {
    const auto part = crumpled_start(rest_mesh(garments[i]).vertices, random, 0.06f + 0.08f * static_cast<float>(i));
    start.insert(start.end(), part.begin(), part.end());
  }
  sim.set_positions(start);
  sim.step_until_settled(settled_speed_m_s, max_settle_frames);
  std::vector<Garment> settled;
  for (std::size_t i = 0; i < garments.size(); ++i) {
    const auto first = sim.positions().begin() + first_vertex[i];
    settled.push_back(moved_to(
        garments[i],
        std::vector<Eigen::Vector3f>(first, first + static_cast<std::ptrdiff_t>(garments[i].mesh.vertices.size()))));
  }
  return settled;
}

Garment laid_flat(const Garment& garment, const Eigen::Vector2f& centre) {
  Eigen::Vector3f lo = garment.mesh.vertices.front(), hi = lo;
  for (const auto& v : garment.mesh.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  const Eigen::Vector3f shift(centre.x() - (lo.x() + hi.x()) / 2, centre.y() - (lo.y() + hi.y()) / 2, 0.002f - lo.z());
  Garment laid = garment;
  for (auto& v : laid.mesh.vertices) v += shift;
  return laid;
}

Garment hang(const Garment& garment, const std::vector<std::string>& grasped,
             const std::vector<Eigen::Vector3f>& grippers, const ClothParameters& parameters, float crumple_m,
             std::uint64_t crumple_seed) {
  require(!grasped.empty() && grasped.size() == grippers.size(), ErrorCode::invalid_argument,
          "hang needs one gripper position per grasped landmark");
  require(crumple_m >= 0 && crumple_m < 0.2f, ErrorCode::invalid_argument, "hang: crumple_m must be in [0, 0.2) m");
  for (const std::string& name : grasped) {
    require(garment.landmarks.count(name) == 1, ErrorCode::invalid_argument,
            "hang: the " + std::string(to_string(garment.type)) + " has no landmark '" + name + "'");
  }
  ClothParameters p = parameters;
  p.table_height_m = std::numeric_limits<float>::quiet_NaN();  // hanging in the air
  // Start from the flat garment stood upright, turned in its plane so that its centre hangs straight below
  // the first grasp: it then settles without a long pendulum swing.
  const TriangleMesh rest = rest_mesh(garment);
  const Eigen::Vector3f anchor = rest.vertices.at(garment.landmarks.at(grasped[0]));
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  for (const auto& v : rest.vertices) centre += v;
  centre /= static_cast<float>(rest.vertices.size());
  const Eigen::Vector2f down = (centre - anchor).head<2>();
  const Eigen::Matrix2f turn =
      Eigen::Rotation2Df(-std::numbers::pi_v<float> / 2 - std::atan2(down.y(), down.x())).toRotationMatrix();
  std::mt19937_64 random(crumple_seed);
  float phase[3], kx[3], ky[3];
  for (int k = 0; k < 3; ++k)
    phase[k] = uniform(random, 0, 6.28f), kx[k] = uniform(random, -12, 12), ky[k] = uniform(random, -12, 12);
  std::vector<Eigen::Vector3f> start;
  for (const auto& v : rest.vertices) {
    const Eigen::Vector2f planar = turn * (v - anchor).head<2>();
    float bump = 0;  // moves the anchor too; attach() pins it to the gripper
    for (int k = 0; k < 3; ++k) bump += crumple_m * std::sin(kx[k] * v.x() + ky[k] * v.y() + phase[k]);
    start.emplace_back(planar.x() + grippers[0].x(), v.z() + bump + grippers[0].y(), planar.y() + grippers[0].z());
  }
  ClothSimulation sim(rest, p);
  sim.set_positions(start);
  for (std::size_t k = 0; k < grasped.size(); ++k) sim.attach(garment.landmarks.at(grasped[k]), grippers[k]);
  sim.step_until_settled(settled_speed_m_s, max_settle_frames);
  return moved_to(garment, sim.positions());
}

}  // namespace weft::hw_emul
