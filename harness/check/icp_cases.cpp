// Procedural ICP targets and random correspondence cases.
#include "weft/harness/check/icp_cases.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>

#include "weft/engine/registration/fast_sweeping.hpp"

namespace weft::harness {
namespace {

constexpr double semi_axes[3] = {0.30, 0.20, 0.12};
constexpr int bump_count = 9;

struct Bump {
  Eigen::Vector3d centre;  // a unit direction
  double height, width;
};

std::vector<Bump> bumps(std::uint64_t seed) {
  CaseRandom random(seed * 0x2545F4914F6CDD1DULL + 17);
  std::vector<Bump> out;
  for (int k = 0; k < bump_count; ++k) {
    Eigen::Vector3d d(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
    if (d.norm() < 1e-3) d = Eigen::Vector3d::UnitX();
    out.push_back({d.normalized(), random.uniform(-0.15, 0.25), random.uniform(0.25, 0.6)});
  }
  return out;
}

Eigen::Vector3f surface_point(const Eigen::Vector3d& direction, const std::vector<Bump>& bs) {
  double radius = 1.0;
  for (const Bump& b : bs) radius += b.height * std::exp(-(direction - b.centre).squaredNorm() / (b.width * b.width));
  Eigen::Vector3d p = radius * direction;
  for (int k = 0; k < 3; ++k) p[k] *= semi_axes[k];
  return p.cast<float>();
}

Eigen::Vector3f random_point(CaseRandom& random, const GridSpec& g, double beyond) {
  Eigen::Vector3f p;
  const int n[3] = {g.nx, g.ny, g.nz};
  for (int k = 0; k < 3; ++k) {
    const double side = g.spacing_m * (n[k] - 1);
    p[k] = static_cast<float>(g.origin[k] + random.uniform(-beyond * side, (1 + beyond) * side));
  }
  return p;
}

DistanceField random_field(CaseRandom& random, std::string& description) {
  if (random.chance(0.5)) {
    const TriangleMesh blob =
        bumpy_blob(static_cast<int>(random.integer(3, 14)), static_cast<int>(random.integer(3, 17)), random.bits());
    const GridSpec grid =
        grid_around(blob, static_cast<int>(random.integer(2, 33)), static_cast<float>(random.uniform(0, 0.1)));
    description = "swept blob " + std::to_string(grid.nx) + "^3";
    return engine::fast_sweeping_field(blob, grid);
  }
  GridSpec grid;
  grid.nx = static_cast<int>(random.integer(2, 23));
  grid.ny = static_cast<int>(random.integer(2, 23));
  grid.nz = static_cast<int>(random.integer(2, 23));
  grid.spacing_m = static_cast<float>(random.uniform(0.001, 0.05));
  grid.inverse_spacing = 1.0f / grid.spacing_m;
  grid.origin = Eigen::Vector3f(static_cast<float>(random.uniform(-1, 1)), static_cast<float>(random.uniform(-1, 1)),
                                static_cast<float>(random.uniform(-1, 1)));
  DistanceField field(grid);
  // Closest points anywhere near the grid, some repeated so that corners tie.
  for (std::size_t i = 0; i < grid.point_count(); ++i) {
    const Eigen::Vector3f q = (i > 0 && random.chance(0.2)) ? field.closest(i - 1) : random_point(random, grid, 0.2);
    field.closest_x[i] = q.x(), field.closest_y[i] = q.y(), field.closest_z[i] = q.z();
    field.distance_m[i] = 0;  // not read by the correspondence step
  }
  description =
      "random field " + std::to_string(grid.nx) + "x" + std::to_string(grid.ny) + "x" + std::to_string(grid.nz);
  return field;
}

Eigen::Vector3f awkward_vertex(CaseRandom& random, const GridSpec& g) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  switch (random.integer(0, 5)) {
    case 0: return Eigen::Vector3f(random.chance(0.5) ? nan : 0.1f, 0.2f, random.chance(0.5) ? nan : 0.3f);  // NaN hole
    case 1: return Eigen::Vector3f(random.chance(0.5) ? inf : -inf, 0.0f, 0.0f);
    case 2: return Eigen::Vector3f::Constant(random.chance(0.5) ? 3e37f : -3e37f);
    case 3:  // exactly on a grid point: corners at equal distances
      return g.position(static_cast<int>(random.integer(0, g.nx - 1)), static_cast<int>(random.integer(0, g.ny - 1)),
                        static_cast<int>(random.integer(0, g.nz - 1)));
    default: return random_point(random, g, 1.0);  // far outside the grid
  }
}

}  // namespace

TriangleMesh bumpy_blob(int rings, int segments, std::uint64_t seed) {
  const std::vector<Bump> bs = bumps(seed);
  TriangleMesh mesh;
  mesh.vertices.push_back(surface_point(Eigen::Vector3d::UnitZ(), bs));
  for (int r = 1; r <= rings; ++r) {
    const double polar = std::numbers::pi * r / (rings + 1);
    for (int s = 0; s < segments; ++s) {
      const double azimuth = 2 * std::numbers::pi * s / segments;
      const Eigen::Vector3d d(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth),
                              std::cos(polar));
      mesh.vertices.push_back(surface_point(d, bs));
    }
  }
  mesh.vertices.push_back(surface_point(-Eigen::Vector3d::UnitZ(), bs));
  const int south = static_cast<int>(mesh.vertices.size()) - 1;
  const auto at = [segments](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) {
    mesh.triangles.emplace_back(0, at(1, s), at(1, s + 1));
    mesh.triangles.emplace_back(south, at(rings, s + 1), at(rings, s));
    for (int r = 1; r < rings; ++r) {
      mesh.triangles.emplace_back(at(r, s), at(r + 1, s), at(r + 1, s + 1));
      mesh.triangles.emplace_back(at(r, s), at(r + 1, s + 1), at(r, s + 1));
    }
  }
  return mesh;
}

RigidTransform random_motion(CaseRandom& random, double angle_rad, double offset_m) {
  Eigen::Vector3d axis(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
  Eigen::Vector3d direction(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
  if (axis.norm() < 1e-3) axis = Eigen::Vector3d::UnitZ();
  if (direction.norm() < 1e-3) direction = Eigen::Vector3d::UnitX();
  RigidTransform t;
  t.rotation = Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix().cast<float>();
  t.translation = (offset_m * direction.normalized()).cast<float>();
  return t;
}

IcpCase random_icp_case(CaseRandom& random, int index) {
  IcpCase c;
  c.field = random_field(random, c.description);
  // Odd counts around vector widths first, then up to a few thousand vertices.
  const int counts[] = {0, 1, 7, 15, 17, 33};
  const int n = index < 6 ? counts[index] : static_cast<int>(random.integer(1, 3000));
  const GridSpec& g = c.field.grid;
  for (int j = 0; j < n; ++j) {
    c.source.push_back(random.chance(0.1) ? awkward_vertex(random, g) : random_point(random, g, 0.05));
  }
  c.transform =
      random.chance(0.3) ? RigidTransform{} : random_motion(random, random.uniform(0, 0.6), random.uniform(0, 0.05));
  c.description += ", " + std::to_string(n) + " vertices";
  return c;
}

}  // namespace weft::harness
