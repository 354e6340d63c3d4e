// XPBD cloth. Each substep predicts positions from velocities, projects every constraint once in a fixed
// order (Gauss–Seidel, single-threaded, so the same input gives the same output bit for bit), and derives
// velocities from the positional change.
#include "weft/hw_emul/cloth_simulation.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include "weft/core/error.hpp"
#include "weft/hw_emul/dihedral_angle.hpp"

namespace weft::hw_emul {
namespace {

using Edge = std::pair<int, int>;
Edge ordered(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

}  // namespace

ClothSimulation::ClothSimulation(const TriangleMesh& rest, const ClothParameters& p) : topology_(rest), p_(p) {
  validate(rest, "cloth mesh");
  require(p.substeps > 0 && p.frame_dt_s > 0 && p.areal_density_kg_m2 > 0 && p.bending_rigidity_nm > 0,
          ErrorCode::invalid_argument,
          "cloth parameters need positive substeps, frame time, density and bending rigidity");
  const std::size_t n = rest.vertices.size();
  x_ = rest.vertices;
  v_.assign(n, Eigen::Vector3f::Zero());
  previous_ = x_;
  std::vector<float> mass(n, 0.0f);
  // Stretch: one distance constraint per edge. Bending: one dihedral-angle hinge per edge two triangles
  // share, held at its rest angle.
  std::map<Edge, std::pair<int, float>> first_side;  // edge → the far corner and area of the first triangle on it
  neighbours_.assign(n, {});
  for (const Eigen::Vector3i& t : rest.triangles) {
    const float area =
        0.5f * (rest.vertices[t[1]] - rest.vertices[t[0]]).cross(rest.vertices[t[2]] - rest.vertices[t[0]]).norm();
    for (int k = 0; k < 3; ++k) {
      mass[t[k]] += p.areal_density_kg_m2 * area / 3;
      const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      const auto [side, first] = first_side.try_emplace(ordered(a, b), c, area);
      if (first) {
        constraints_.push_back({a, b, (rest.vertices[a] - rest.vertices[b]).norm(), p.stretch_compliance});
        neighbours_[a].push_back(b);
        neighbours_[b].push_back(a);
      } else if (const int d = side->second.first; d != c) {
        add_hinge(rest, b, a, d, c, side->second.second + area);  // (b, a, d) is the first triangle's order
      }
    }
  }
  inverse_mass_.resize(n);
  for (std::size_t i = 0; i < n; ++i) inverse_mass_[i] = mass[i] > 0 ? 1.0f / mass[i] : 0.0f;
  free_inverse_mass_ = inverse_mass_;
}

// Discrete-shell bending (Grinspun et al. 2003): a hinge over an edge e between triangles of areas A₁ and
// A₂ stores ½ k (θ − θ₀)² with k = 3 B |e|² / (2 (A₁ + A₂)), the continuum's ½ B κ² over the strip the hinge
// stands for. XPBD takes its compliance 1/k.
void ClothSimulation::add_hinge(const TriangleMesh& rest, int a, int b, int c, int d, float areas) {
  const DihedralAngle at_rest = dihedral_angle(rest.vertices[a], rest.vertices[b], rest.vertices[c], rest.vertices[d]);
  if (at_rest.degenerate) return;
  const float length2 = (rest.vertices[a] - rest.vertices[b]).squaredNorm();
  const float stiffness = 3 * p_.bending_rigidity_nm * length2 / (2 * areas);
  hinges_.push_back({{a, b, c, d}, at_rest.angle, 1 / stiffness});
}

void ClothSimulation::attach(int vertex, const Eigen::Vector3f& position) {
  require(vertex >= 0 && vertex < static_cast<int>(x_.size()), ErrorCode::invalid_argument,
          "attach: vertex " + std::to_string(vertex) + " is not in the cloth");
  release(vertex);
  attachments_.emplace_back(vertex, position);
  inverse_mass_[vertex] = 0;  // held: the gripper is infinitely heavier than cloth
  x_[vertex] = position;
  v_[vertex].setZero();
}

void ClothSimulation::release(int vertex) {
  attachments_.erase(
      std::remove_if(attachments_.begin(), attachments_.end(), [&](const auto& a) { return a.first == vertex; }),
      attachments_.end());
  if (vertex >= 0 && vertex < static_cast<int>(x_.size())) inverse_mass_[vertex] = free_inverse_mass_[vertex];
}

bool ClothSimulation::attached(int vertex) const {
  return std::any_of(attachments_.begin(), attachments_.end(), [&](const auto& a) { return a.first == vertex; });
}

int ClothSimulation::add_collider(const Capsule& capsule) {
  require(capsule.a.allFinite() && capsule.b.allFinite() && capsule.radius_m > 0, ErrorCode::invalid_argument,
          "collider: a capsule needs finite ends and a positive radius");
  colliders_.push_back(capsule);
  return static_cast<int>(colliders_.size()) - 1;
}

void ClothSimulation::move_collider(int index, const Capsule& capsule) {
  require(index >= 0 && index < static_cast<int>(colliders_.size()), ErrorCode::invalid_argument,
          "move_collider: no collider " + std::to_string(index));
  require(capsule.a.allFinite() && capsule.b.allFinite() && capsule.radius_m > 0, ErrorCode::invalid_argument,
          "collider: a capsule needs finite ends and a positive radius");
  colliders_[static_cast<std::size_t>(index)] = capsule;
}

void ClothSimulation::set_positions(const std::vector<Eigen::Vector3f>& positions) {
  require(positions.size() == x_.size(), ErrorCode::size_mismatch, "set_positions: wrong number of positions");
  x_ = positions;
  previous_ = positions;
  for (auto& v : v_) v.setZero();
}

// XPBD distance constraint (Macklin et al. 2016, eq. 18 with α̃ = α / h²); λ restarts every substep, as
// the small-steps scheme prescribes, so only the current correction is needed.
void ClothSimulation::solve_distance(const Distance& c, float h) {
  const float wa = inverse_mass_[c.a], wb = inverse_mass_[c.b];
  const float w = wa + wb;
  if (w == 0) return;
  const Eigen::Vector3f d = x_[c.a] - x_[c.b];
  const float length = d.norm();
  if (length < 1e-9f) return;
  const float alpha = c.compliance / (h * h);
  const float delta_lambda = -(length - c.rest) / (w + alpha);
  const Eigen::Vector3f correction = (delta_lambda / length) * d;
  x_[c.a] += wa * correction;
  x_[c.b] -= wb * correction;
}

// XPBD on C = θ − θ₀ (Macklin et al. 2016, eq. 18), the angle's difference taken the short way round.
void ClothSimulation::solve_hinge(const Hinge& hinge, float h) {
  const auto& v = hinge.vertices;
  const DihedralAngle now = dihedral_angle(x_[v[0]], x_[v[1]], x_[v[2]], x_[v[3]]);
  if (now.degenerate) return;
  float w = 0;
  for (int k = 0; k < 4; ++k) w += inverse_mass_[v[k]] * now.gradient[k].squaredNorm();
  if (w == 0) return;
  constexpr float pi = std::numbers::pi_v<float>;
  float c = now.angle - hinge.rest_angle;  // both in (−π, π]: one turn at most brings it back
  if (c > pi) c -= 2 * pi;
  if (c < -pi) c += 2 * pi;
  const float delta_lambda = -c / (w + hinge.compliance / (h * h));
  for (int k = 0; k < 4; ++k) x_[v[k]] += (inverse_mass_[v[k]] * delta_lambda) * now.gradient[k];
}

void ClothSimulation::collide_table(int i) {
  if (std::isnan(p_.table_height_m) || inverse_mass_[i] == 0) return;
  const float floor = p_.table_height_m + 0.5f * p_.thickness_m;
  if (x_[i].z() >= floor) return;
  const float depth = floor - x_[i].z();
  x_[i].z() = floor;
  apply_friction(i, Eigen::Vector3f::UnitZ(), depth);
}

// Friction of a contact that pushed particle i out by `depth` along `normal`. Sliding within friction·depth
// sticks (the static part of position-based Coulomb friction, Macklin et al. 2014, eq. 24): without it a
// steady pull — a stretched edge, gravity on a flap over a rail — makes cloth creep forever. Faster sliding
// loses the share `friction` of this substep's slip.
void ClothSimulation::apply_friction(int i, const Eigen::Vector3f& normal, float depth) {
  Eigen::Vector3f slip = x_[i] - previous_[i];
  slip -= slip.dot(normal) * normal;
  x_[i] -= slip.norm() <= p_.friction * depth ? slip : Eigen::Vector3f(p_.friction * slip);
}

// A particle inside a capsule (grown by half the cloth's thickness) goes to its surface along the shortest
// way out, with the table's friction along the surface.
void ClothSimulation::collide_capsules(int i) {
  if (inverse_mass_[i] == 0) return;
  for (const Capsule& c : colliders_) {
    const Eigen::Vector3f axis = c.b - c.a;
    const float length2 = axis.squaredNorm();
    const float s = length2 > 0 ? std::clamp((x_[i] - c.a).dot(axis) / length2, 0.0f, 1.0f) : 0.0f;
    const Eigen::Vector3f closest = c.a + s * axis;
    const Eigen::Vector3f out = x_[i] - closest;
    const float distance = out.norm();
    const float surface = c.radius_m + 0.5f * p_.thickness_m;
    if (distance >= surface) continue;
    const Eigen::Vector3f normal = distance > 1e-9f ? Eigen::Vector3f(out / distance) : Eigen::Vector3f::UnitZ();
    const float depth = surface - distance;
    x_[i] = closest + surface * normal;
    apply_friction(i, normal, depth);
  }
}

// Particles closer than the cloth's thickness and not joined by an edge are pushed apart. A spatial hash
// with cells of one thickness finds the candidates: particles are counting-sorted by bucket into flat
// arrays (rebuilt every frame, no per-frame allocation once sized), and each particle visits the distinct
// buckets of its 27 neighbour cells in a fixed order, so the pushes are deterministic. (Particle-level only:
// with a vertex spacing larger than the thickness, a triangle can still pass between two particles of
// another layer.)
void ClothSimulation::collide_self() {
  const float d = p_.thickness_m;
  const int n = static_cast<int>(x_.size());
  std::size_t buckets = 1;
  while (buckets < 2 * x_.size()) buckets <<= 1;
  const std::uint64_t mask = buckets - 1;
  const auto bucket = [&](const Eigen::Vector3f& q, int dx, int dy, int dz) {
    const auto c = (q / d).array().floor().cast<std::int64_t>();
    const auto h =
        static_cast<std::uint64_t>(((c.x() + dx) * 73856093) ^ ((c.y() + dy) * 19349663) ^ ((c.z() + dz) * 83492791));
    return static_cast<int>(h & mask);
  };
  cell_key_.resize(x_.size());
  cell_order_.resize(x_.size());
  cell_start_.assign(buckets + 1, 0);
  for (int i = 0; i < n; ++i) {
    cell_key_[static_cast<std::size_t>(i)] = bucket(x_[static_cast<std::size_t>(i)], 0, 0, 0);
    ++cell_start_[static_cast<std::size_t>(cell_key_[static_cast<std::size_t>(i)]) + 1];
  }
  for (std::size_t b = 0; b < buckets; ++b) cell_start_[b + 1] += cell_start_[b];
  cell_fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (int i = 0; i < n; ++i) {  // in particle order within each bucket: a stable counting sort
    cell_order_[static_cast<std::size_t>(
        cell_fill_[static_cast<std::size_t>(cell_key_[static_cast<std::size_t>(i)])]++)] = i;
  }
  std::array<int, 27> visited{};
  for (int i = 0; i < n; ++i) {
    int seen = 0;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const int b = bucket(x_[i], dx, dy, dz);
          if (std::find(visited.begin(), visited.begin() + seen, b) != visited.begin() + seen) continue;  // a collision
          visited[static_cast<std::size_t>(seen++)] = b;
          for (int k = cell_start_[static_cast<std::size_t>(b)]; k < cell_start_[static_cast<std::size_t>(b) + 1];
               ++k) {
            push_apart(i, cell_order_[static_cast<std::size_t>(k)]);
          }
        }
      }
    }
  }
}

void ClothSimulation::push_apart(int i, int j) {
  if (j <= i) return;
  const float d = p_.thickness_m;
  const Eigen::Vector3f delta = x_[i] - x_[j];
  const float dist = delta.norm();
  const float w = inverse_mass_[i] + inverse_mass_[j];
  if (dist >= d || dist < 1e-9f || w == 0) return;
  if (std::find(neighbours_[i].begin(), neighbours_[i].end(), j) != neighbours_[i].end()) return;
  const Eigen::Vector3f push = ((d - dist) / (dist * w)) * delta;
  x_[i] += inverse_mass_[i] * push;
  x_[j] -= inverse_mass_[j] * push;
}

void ClothSimulation::substep(float h) {
  for (std::size_t i = 0; i < x_.size(); ++i) {
    previous_[i] = x_[i];
    if (inverse_mass_[i] == 0) continue;
    v_[i] += h * p_.gravity;
    x_[i] += h * v_[i];
  }
  for (const auto& [vertex, target] : attachments_) x_[vertex] = target;
  for (const Hinge& hinge : hinges_) solve_hinge(hinge, h);  // before stretch: the edges' lengths have the last word
  for (const Distance& c : constraints_) solve_distance(c, h);
  for (int i = 0; i < static_cast<int>(x_.size()); ++i) {
    collide_table(i);
    collide_capsules(i);
  }
  const float keep = std::max(0.0f, 1.0f - p_.damping_per_s * h);
  for (std::size_t i = 0; i < x_.size(); ++i) v_[i] = keep * (x_[i] - previous_[i]) / h;
}

void ClothSimulation::step() {
  const float h = p_.frame_dt_s / static_cast<float>(p_.substeps);
  for (int s = 0; s < p_.substeps; ++s) substep(h);
  collide_self();  // once a frame: the push-apart is positional, velocities follow next substep
  for (int i = 0; i < static_cast<int>(x_.size()); ++i) collide_table(i);  // a push may not sink into the table
  for (const auto& x : x_) {
    require(x.allFinite(), ErrorCode::invalid_argument, "cloth simulation diverged (non-finite position)");
  }
}

float ClothSimulation::max_speed() const {
  float fastest = 0;
  for (const auto& v : v_) fastest = std::max(fastest, v.norm());
  return fastest;
}

void ClothSimulation::step_until_settled(float speed_m_s, int max_frames) {
  for (int frame = 0; frame < max_frames; ++frame) {
    step();
    if (frame > 5 && max_speed() < speed_m_s) return;
  }
}

TriangleMesh ClothSimulation::mesh() const {
  TriangleMesh m = topology_;
  m.vertices = x_;
  return m;
}

}  // namespace weft::hw_emul
