// Seed 004 §V-B's truth (coat_check_truth.hpp).
#include "weft/hw_emul/coat_check_truth.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include "weft/core/error.hpp"
#include "weft/engine/boundary/polygon_distance.hpp"

namespace weft::hw_emul {
namespace {

// A cap lying with any part lower than this above the table top has not come up.
constexpr float off_table_m = 0.02f;

std::vector<Eigen::Vector3d> rim_positions(const ClothWorld& world, const std::vector<int>& rim) {
  std::vector<Eigen::Vector3d> at;
  for (int v : rim) at.push_back(world.simulation().positions()[static_cast<std::size_t>(v)].cast<double>());
  return at;
}

std::vector<int> cap_rim(const ClothWorld& world) {
  require(world.garment_count() >= 1, ErrorCode::invalid_argument, "coat-check truth: the world holds no garment");
  return rim_vertices(world.simulation().mesh());  // garment 1's particles come first
}

}  // namespace

std::vector<int> rim_vertices(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> uses;
  for (const Eigen::Vector3i& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
  std::multimap<int, int> next;
  for (const auto& [edge, n] : uses) {
    if (n != 1) continue;
    next.emplace(edge.first, edge.second);
    next.emplace(edge.second, edge.first);
  }
  require(!next.empty(), ErrorCode::invalid_argument, "rim: the mesh has no open boundary");
  std::vector<int> loop{next.begin()->first};
  for (int previous = -1;;) {
    const auto [first, last] = next.equal_range(loop.back());
    require(std::distance(first, last) == 2, ErrorCode::invalid_argument, "rim: the open boundary branches");
    const int step = first->second != previous ? first->second : std::next(first)->second;
    if (step == loop.front()) break;
    previous = loop.back();
    loop.push_back(step);
  }
  require(2 * loop.size() == next.size(), ErrorCode::invalid_argument, "rim: the open boundary is not one loop");
  return loop;
}

BoundaryTruth boundary_truth(const ClothWorld& world, const std::vector<Eigen::Vector3d>& polygon_world,
                             const BoundaryTolerance& tolerance) {
  BoundaryTruth truth;
  if (polygon_world.empty()) {
    truth.reason = "no boundary polygon";
    return truth;
  }
  const std::vector<int> rim = cap_rim(world);
  const std::vector<Eigen::Vector3d> rim_loop = rim_positions(world, rim);
  for (const Eigen::Vector3d& p : polygon_world) {
    const double d = boundary::distance_to_polygon(rim_loop, p);
    truth.mean_m += d / static_cast<double>(polygon_world.size());
    truth.max_m = std::max(truth.max_m, d);
  }
  int covered = 0;
  for (const Eigen::Vector3d& p : rim_loop)
    covered += boundary::distance_to_polygon(polygon_world, p) <= tolerance.max_m ? 1 : 0;
  truth.rim_covered = static_cast<double>(covered) / static_cast<double>(rim.size());
  truth.perceived = truth.mean_m <= tolerance.mean_m && truth.max_m <= tolerance.max_m;
  if (!truth.perceived)
    truth.reason = "the polygon lies " + std::to_string(std::lround(1000 * truth.mean_m)) + " mm from the rim (max " +
                   std::to_string(std::lround(1000 * truth.max_m)) + " mm)";
  return truth;
}

bool cap_picked(Workcell& cell, int arm) {
  const std::vector<int> held = cell.gripper(arm).held_objects();
  return std::find(held.begin(), held.end(), 1) != held.end() && cell.world().lowest_z(1) > off_table_m;
}

RimHoldTruth rim_hold_truth(Workcell& cell, int arm, double max_arc_m) {
  RimHoldTruth truth;
  const std::vector<int> rim = cap_rim(cell.world());
  const std::set<int> held(cell.gripper(arm).held_particles().begin(), cell.gripper(arm).held_particles().end());
  std::vector<int> at;  // positions along the rim of the held rim particles, increasing
  for (std::size_t i = 0; i < rim.size(); ++i)
    if (held.count(rim[i]) != 0) at.push_back(static_cast<int>(i));
  truth.rim_particles = static_cast<int>(at.size());
  if (at.empty()) {
    truth.reason = held.empty() ? "the jaws hold nothing" : "the jaws hold the cap but not its rim";
    return truth;
  }
  // The shortest covering arc leaves out the largest gap between consecutive held positions.
  const int n = static_cast<int>(rim.size());
  int largest_gap = at.front() + n - at.back();
  for (std::size_t i = 1; i < at.size(); ++i) largest_gap = std::max(largest_gap, at[i] - at[i - 1]);
  truth.arc_share = static_cast<double>(n - largest_gap) / n;
  const std::vector<Eigen::Vector3f> made = cell.world().garments().front().rest_vertices;
  double perimeter = 0;
  for (std::size_t i = 0; i < rim.size(); ++i)
    perimeter +=
        (made[static_cast<std::size_t>(rim[(i + 1) % rim.size()])] - made[static_cast<std::size_t>(rim[i])]).norm();
  truth.arc_m = truth.arc_share * perimeter;
  truth.held = truth.arc_m <= max_arc_m;
  if (!truth.held)
    truth.reason = "the jaws hold rim " + std::to_string(std::lround(100 * truth.arc_m)) +
                   " cm apart along it: its opposite part too (Fig. 9c)";
  return truth;
}

}  // namespace weft::hw_emul
