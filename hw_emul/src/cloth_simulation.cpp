// XPBD cloth. Each substep predicts positions from velocities, projects every constraint once in a fixed
// order (Gauss–Seidel, single-threaded, so the same input gives the same output bit for bit), and derives
// velocities from the positional change. Pieces of cloth at rest far from anything moving sleep.
#include "weft/hw_emul/cloth_simulation.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>

#include "weft/core/error.hpp"
#include "weft/hw_emul/dihedral_angle.hpp"

namespace weft::hw_emul {
namespace {

using Edge = std::pair<int, int>;
Edge ordered(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

Eigen::AlignedBox3f bounds(const Capsule& c) {
  const Eigen::Vector3f r = Eigen::Vector3f::Constant(c.radius_m);
  return {c.a.cwiseMin(c.b) - r, c.a.cwiseMax(c.b) + r};
}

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
  find_pieces();
}

// Pieces by union–find over the edges. Constraints go in piece order, stably: pieces share no particle, so
// solving piece after piece gives the same bits as one pass over every constraint in the mesh's order.
void ClothSimulation::find_pieces() {
  const std::size_t n = x_.size();
  std::vector<int> root(n);
  std::iota(root.begin(), root.end(), 0);
  const auto find = [&](int i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  for (const Distance& c : constraints_) root[find(c.a)] = find(c.b);
  std::vector<int> piece_of_root(n, -1);
  piece_of_.resize(n);
  for (int i = 0; i < static_cast<int>(n); ++i) {
    int& piece = piece_of_root[find(i)];
    if (piece < 0) {
      piece = static_cast<int>(pieces_.size());
      pieces_.emplace_back();
    }
    piece_of_[i] = piece;
    pieces_[piece].particles.push_back(i);
  }
  std::stable_sort(constraints_.begin(), constraints_.end(),
                   [&](const Distance& l, const Distance& r) { return piece_of_[l.a] < piece_of_[r.a]; });
  std::stable_sort(hinges_.begin(), hinges_.end(),
                   [&](const Hinge& l, const Hinge& r) { return piece_of_[l.vertices[0]] < piece_of_[r.vertices[0]]; });
  std::vector<std::size_t> distances(pieces_.size(), 0), hinges(pieces_.size(), 0);  // each piece's count
  for (const Distance& c : constraints_) ++distances[piece_of_[c.a]];
  for (const Hinge& h : hinges_) ++hinges[piece_of_[h.vertices[0]]];
  std::size_t distance_end = 0, hinge_end = 0;
  for (std::size_t k = 0; k < pieces_.size(); ++k) {
    Piece& p = pieces_[k];
    p.distances_begin = distance_end;
    p.distances_end = distance_end += distances[k];
    p.hinges_begin = hinge_end;
    p.hinges_end = hinge_end += hinges[k];
    for (int i : p.particles) p.box.extend(x_[i]);
  }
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
  wake(pieces_[piece_of_[vertex]]);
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
  wake_near(bounds(capsule));
  return static_cast<int>(colliders_.size()) - 1;
}

void ClothSimulation::move_collider(int index, const Capsule& capsule) {
  require(index >= 0 && index < static_cast<int>(colliders_.size()), ErrorCode::invalid_argument,
          "move_collider: no collider " + std::to_string(index));
  require(capsule.a.allFinite() && capsule.b.allFinite() && capsule.radius_m > 0, ErrorCode::invalid_argument,
          "collider: a capsule needs finite ends and a positive radius");
  wake_near(bounds(colliders_[static_cast<std::size_t>(index)]));  // what it leaves may fall
  colliders_[static_cast<std::size_t>(index)] = capsule;
  wake_near(bounds(capsule));
}

void ClothSimulation::set_positions(const std::vector<Eigen::Vector3f>& positions) {
  require(positions.size() == x_.size(), ErrorCode::size_mismatch, "set_positions: wrong number of positions");
  x_ = positions;
  previous_ = positions;
  for (auto& v : v_) v.setZero();
  for (Piece& p : pieces_) {
    wake(p);
    p.box.setEmpty();
    for (int i : p.particles) p.box.extend(x_[i]);
  }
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

// Particles of awake cloth closer than two thicknesses and not joined by an edge are in contact this frame.
// A spatial hash with cells of two thicknesses finds them: particles are counting-sorted by bucket into flat
// arrays (rebuilt every frame, no per-frame allocation once sized), and each particle visits the distinct
// buckets of its 27 neighbour cells in a fixed order, so the contacts come in the same order every run.
// (Particle-level only: with a vertex spacing larger than the thickness, a triangle can still pass between
// two particles of another layer.)
void ClothSimulation::find_contacts() {
  const float reach = 2 * p_.thickness_m, reach2 = reach * reach;
  const int n = static_cast<int>(x_.size());
  std::size_t buckets = 1;
  while (buckets < 2 * x_.size()) buckets <<= 1;
  const std::uint64_t mask = buckets - 1;
  const auto bucket = [&](const Eigen::Array<std::int64_t, 3, 1>& c, int dx, int dy, int dz) {
    const auto h =
        static_cast<std::uint64_t>(((c.x() + dx) * 73856093) ^ ((c.y() + dy) * 19349663) ^ ((c.z() + dz) * 83492791));
    return static_cast<int>(h & mask);
  };
  cell_.resize(x_.size());
  cell_key_.resize(x_.size());
  cell_order_.resize(x_.size());
  cell_start_.assign(buckets + 1, 0);
  for (int i = 0; i < n; ++i) {
    cell_[i] = (x_[i] / reach).array().floor().cast<std::int64_t>();
    cell_key_[i] = bucket(cell_[i], 0, 0, 0);
    ++cell_start_[static_cast<std::size_t>(cell_key_[i]) + 1];
  }
  for (std::size_t b = 0; b < buckets; ++b) cell_start_[b + 1] += cell_start_[b];
  cell_fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (int i = 0; i < n; ++i) cell_order_[cell_fill_[cell_key_[i]]++] = i;  // stable: particle order in a bucket
  contacts_.clear();
  std::array<int, 27> visited{};
  for (int i = 0; i < n; ++i) {
    if (pieces_[piece_of_[i]].asleep) continue;
    int seen = 0;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const int b = bucket(cell_[i], dx, dy, dz);
          if (std::find(visited.begin(), visited.begin() + seen, b) != visited.begin() + seen) continue;  // a collision
          visited[static_cast<std::size_t>(seen++)] = b;
          for (int k = cell_start_[b]; k < cell_start_[b + 1]; ++k) {
            const int j = cell_order_[k];
            // Each pair once: from its smaller awake particle, or from the awake one beside a sleeping one.
            if ((j <= i && !pieces_[piece_of_[j]].asleep) || (x_[i] - x_[j]).squaredNorm() >= reach2) continue;
            if (std::find(neighbours_[i].begin(), neighbours_[i].end(), j) != neighbours_[i].end()) continue;
            // Sleeping cloth does not move this frame: it is pushed against like the table.
            contacts_.push_back({i, j, inverse_mass_[i], pieces_[piece_of_[j]].asleep ? 0.0f : inverse_mass_[j]});
          }
        }
      }
    }
  }
}

// A contact closer than the thickness is pushed apart, with Coulomb friction between the layers (Macklin et
// al. 2014, eq. 24): relative slip this substep within friction·depth sticks, faster slip loses friction·depth
// of it, so layers pressed together hold and layers barely touching (a hanging garment's) slide. Solved in
// every substep, so the velocities that follow from positions see the contact, and cloth on cloth rests.
void ClothSimulation::solve_contact(const Contact& c) {
  const int i = c.i, j = c.j;
  const float d = p_.thickness_m, wi = c.wi, wj = c.wj, w = wi + wj;
  const Eigen::Vector3f delta = x_[i] - x_[j];
  const float dist = delta.norm();
  if (dist >= d || dist < 1e-9f || w == 0) return;
  const Eigen::Vector3f normal = delta / dist;
  const float depth = d - dist;
  x_[i] += (wi * depth / w) * normal;
  x_[j] -= (wj * depth / w) * normal;
  Eigen::Vector3f slip = (x_[i] - previous_[i]) - (x_[j] - previous_[j]);
  slip -= slip.dot(normal) * normal;
  const float slip_m = slip.norm(), grip_m = p_.friction * depth;
  const Eigen::Vector3f held = slip_m <= grip_m ? slip : Eigen::Vector3f((grip_m / slip_m) * slip);
  x_[i] -= (wi / w) * held;
  x_[j] += (wj / w) * held;
}

// Only awake pieces move. Each particle's collisions and velocity depend on that particle alone, so they
// share one pass.
void ClothSimulation::substep(float h) {
  for (const Piece& piece : pieces_) {
    if (piece.asleep) continue;
    for (int i : piece.particles) {
      previous_[i] = x_[i];
      if (inverse_mass_[i] == 0) continue;
      v_[i] += h * p_.gravity;
      x_[i] += h * v_[i];
    }
  }
  for (const auto& [vertex, target] : attachments_) x_[vertex] = target;
  for (const Piece& piece : pieces_) {
    if (piece.asleep) continue;
    // Hinges before stretch: the edges' lengths have the last word.
    for (std::size_t k = piece.hinges_begin; k < piece.hinges_end; ++k) solve_hinge(hinges_[k], h);
    for (std::size_t k = piece.distances_begin; k < piece.distances_end; ++k) solve_distance(constraints_[k], h);
  }
  for (const Contact& c : contacts_) solve_contact(c);
  const float keep = std::max(0.0f, 1.0f - p_.damping_per_s * h);
  for (const Piece& piece : pieces_) {
    if (piece.asleep) continue;
    for (int i : piece.particles) {
      collide_table(i);
      collide_capsules(i);
      v_[i] = keep * (x_[i] - previous_[i]) / h;
    }
  }
}

void ClothSimulation::step() {
  const float h = p_.frame_dt_s / static_cast<float>(p_.substeps);
  find_contacts();
  for (int s = 0; s < p_.substeps; ++s) substep(h);
  for (const Piece& piece : pieces_) {
    if (piece.asleep) continue;
    for (int i : piece.particles) {
      require(x_[i].allFinite(), ErrorCode::invalid_argument, "cloth simulation diverged (non-finite position)");
    }
  }
  update_sleep();
}

// After a frame: the awake pieces' bounds and calm counts; then a piece calm long enough with nothing moving
// near falls asleep, and a sleeping piece that moving cloth came near wakes.
void ClothSimulation::update_sleep() {
  const float slow2 = p_.sleep_speed_m_s * p_.sleep_speed_m_s;
  for (Piece& piece : pieces_) {
    if (piece.asleep) continue;
    piece.box.setEmpty();
    bool calm = true;
    for (int i : piece.particles) {
      piece.box.extend(x_[i]);
      calm = calm && v_[i].squaredNorm() < slow2 && inverse_mass_[i] == free_inverse_mass_[i];  // not held
    }
    piece.calm_frames = calm ? piece.calm_frames + 1 : 0;
  }
  for (Piece& piece : pieces_) {
    if (piece.asleep || !ready_to_sleep(piece) || moving_near(piece.box)) continue;
    piece.asleep = true;
    for (int i : piece.particles) {
      v_[i].setZero();
      previous_[i] = x_[i];  // no slip against cloth resting on it
    }
  }
  for (Piece& piece : pieces_) {
    if (piece.asleep && moving_near(piece.box)) wake(piece);
  }
}

Eigen::AlignedBox3f ClothSimulation::near(const Eigen::AlignedBox3f& box) const {
  const Eigen::Vector3f margin = Eigen::Vector3f::Constant(p_.sleep_margin_m);
  return {box.min() - margin, box.max() + margin};
}

bool ClothSimulation::moving_near(const Eigen::AlignedBox3f& box) const {
  const Eigen::AlignedBox3f around = near(box);
  return std::any_of(pieces_.begin(), pieces_.end(), [&](const Piece& other) {
    return !other.asleep && !ready_to_sleep(other) && around.intersects(other.box);
  });
}

void ClothSimulation::wake(Piece& piece) {
  piece.asleep = false;
  piece.calm_frames = 0;
}

void ClothSimulation::wake_near(const Eigen::AlignedBox3f& box) {
  const Eigen::AlignedBox3f around = near(box);
  for (Piece& piece : pieces_) {
    if (piece.asleep && around.intersects(piece.box)) wake(piece);
  }
}

bool ClothSimulation::asleep(int vertex) const {
  require(vertex >= 0 && vertex < static_cast<int>(x_.size()), ErrorCode::invalid_argument,
          "asleep: vertex " + std::to_string(vertex) + " is not in the cloth");
  return pieces_[piece_of_[vertex]].asleep;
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
