// Levenberg–Marquardt on the residuals of eqs. (9)–(13). Each energy term is a sum of squares; each square
// is one residual: E_fit's √Ā_i·(g_i − w_i) (w_i the field's closest point, held during a step), E_area's
// √(κĀ_i/2)·(A_i/Ā_i − 1), E_angle's √(βĀ_i/6)·(θ_ik/θ̄_ik − 1) and E_hinge's √(α‖ē‖/h̄_e)·(θ_e − θ̄_e).
#include "weft/engine/registration/nonrigid_registration.hpp"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <unsupported/Eigen/AutoDiff>
#include <utility>
#include <vector>

#include "weft/core/error.hpp"
#include "weft/kernels/icp.hpp"

namespace weft::engine {
namespace {

template <class T>
using Vec3 = Eigen::Matrix<T, 3, 1>;

template <class T>
T triangle_area(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& c) {
  return T(0.5) * (b - a).cross(c - a).norm();
}

// The corner angle at p between the edges to q and r, by atan2 (accurate for every angle).
template <class T>
T corner_angle(const Vec3<T>& p, const Vec3<T>& q, const Vec3<T>& r) {
  using std::atan2;
  const Vec3<T> u = q - p, v = r - p;
  return atan2(u.cross(v).norm(), u.dot(v));
}

// The signed hinge angle of edge ab between triangles abc and bad (eq. 13's θ_e): 0 when they are flat.
template <class T>
T hinge_angle(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& c, const Vec3<T>& d) {
  using std::atan2;
  const Vec3<T> e = b - a;
  const Vec3<T> n1 = e.cross(c - a), n2 = (a - b).cross(d - b);
  return atan2(n1.cross(n2).dot(e) / e.norm(), n1.dot(n2));
}

double wrapped(double angle) {
  while (angle > std::numbers::pi) angle -= 2 * std::numbers::pi;
  while (angle <= -std::numbers::pi) angle += 2 * std::numbers::pi;
  return angle;
}

struct Hinge {
  int a, b, c, d;         // edge ab, opposite vertices c (in abc) and d (in bad)
  double rest_angle = 0;  // θ̄_e
  double weight = 0;      // ‖ē‖ / h̄_e
};

// What S̄ fixes: areas, corner angles, hinges.
struct RestShape {
  std::vector<double> area;                    // Ā_i
  std::vector<Eigen::Vector3d> corner_angles;  // θ̄_ik
  std::vector<Hinge> hinges;
};

Vec3<double> vertex(const std::vector<Eigen::Vector3d>& x, int i) { return x[static_cast<std::size_t>(i)]; }

std::vector<Hinge> find_hinges(const TriangleMesh& mesh) {
  // Each undirected edge with the (triangle, corner) pairs using it; only edges of exactly two triangles
  // hinge (a garment's seams join more, its openings fewer).
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> edges;
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.triangles[t][k], j = mesh.triangles[t][(k + 1) % 3];
      edges[{std::min(i, j), std::max(i, j)}].emplace_back(t, k);
    }
  }
  std::vector<Hinge> hinges;
  for (const auto& [edge, uses] : edges) {
    if (uses.size() != 2) continue;
    const auto [t1, k1] = uses[0];
    const auto [t2, k2] = uses[1];
    const Eigen::Vector3i& f1 = mesh.triangles[t1];
    const Eigen::Vector3i& f2 = mesh.triangles[t2];
    hinges.push_back({f1[k1], f1[(k1 + 1) % 3], f1[(k1 + 2) % 3], f2[(k2 + 2) % 3]});
  }
  return hinges;
}

RestShape rest_shape(const TriangleMesh& rigid, const std::vector<Eigen::Vector3d>& x) {
  RestShape rest;
  for (const Eigen::Vector3i& t : rigid.triangles) {
    const Vec3<double> a = vertex(x, t[0]), b = vertex(x, t[1]), c = vertex(x, t[2]);
    const double area = triangle_area(a, b, c);
    require(area > 0, ErrorCode::invalid_argument, "non-rigid registration of a mesh with a zero-area triangle");
    rest.area.push_back(area);
    rest.corner_angles.emplace_back(corner_angle(a, b, c), corner_angle(b, c, a), corner_angle(c, a, b));
  }
  std::map<std::pair<int, int>, double> height_sum;  // per edge: the heights of its triangles
  for (std::size_t t = 0; t < rigid.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int i = rigid.triangles[t][k], j = rigid.triangles[t][(k + 1) % 3];
      height_sum[{std::min(i, j), std::max(i, j)}] += 2 * rest.area[t] / (vertex(x, i) - vertex(x, j)).norm();
    }
  }
  for (Hinge& h : find_hinges(rigid)) {
    const double length = (vertex(x, h.a) - vertex(x, h.b)).norm();
    h.rest_angle = hinge_angle(vertex(x, h.a), vertex(x, h.b), vertex(x, h.c), vertex(x, h.d));
    h.weight = length / (height_sum[{std::min(h.a, h.b), std::max(h.a, h.b)}] / 3);  // h̄_e: a third of the sum
    rest.hinges.push_back(h);
  }
  return rest;
}

std::vector<Eigen::Vector3d> positions(const TriangleMesh& mesh) {
  std::vector<Eigen::Vector3d> x;
  for (const Eigen::Vector3f& v : mesh.vertices) x.push_back(v.cast<double>());
  return x;
}

// The field's closest point to every triangle's barycentre, through the icp hot path.
std::vector<Eigen::Vector3d> barycentre_targets(const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& x,
                                                const DistanceField& field, const ExecutionContext& ctx) {
  std::vector<Eigen::Vector3f> barycentres;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    barycentres.push_back(((vertex(x, t[0]) + vertex(x, t[1]) + vertex(x, t[2])) / 3).cast<float>());
  }
  icp::Correspondences c;
  icp::correspond(field, barycentres, RigidTransform{}, c, ctx);
  std::vector<Eigen::Vector3d> w;
  for (const Eigen::Vector3f& q : c.closest) w.push_back(q.cast<double>());
  return w;
}

// Residuals and (when wanted) their Jacobian, one term at a time; `energy` gets each term's Σ r² divided
// by its coefficient.
class Residuals {
 public:
  Residuals(const TriangleMesh& mesh, const RestShape& rest, const NonrigidOptions& options)
      : mesh_(&mesh), rest_(&rest), options_(&options) {}

  void evaluate(const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3d>& targets, bool jacobian) {
    values_.clear();
    triplets_.clear();
    energy_ = {};
    want_jacobian_ = jacobian;
    for (std::size_t t = 0; t < mesh_->triangles.size(); ++t) fit(x, targets, t);
    for (std::size_t t = 0; t < mesh_->triangles.size(); ++t) shape(x, t);
    for (const Hinge& h : rest_->hinges) hinge(x, h);
    energy_.total =
        energy_.fit + options_->kappa * energy_.area + options_->beta * energy_.angle + options_->alpha * energy_.hinge;
  }

  Eigen::VectorXd values() const {
    return Eigen::Map<const Eigen::VectorXd>(values_.data(), static_cast<Eigen::Index>(values_.size()));
  }
  Eigen::SparseMatrix<double> jacobian(int variables) const {
    Eigen::SparseMatrix<double> j(static_cast<Eigen::Index>(values_.size()), variables);
    j.setFromTriplets(triplets_.begin(), triplets_.end());
    return j;
  }
  const NonrigidEnergy& energy() const { return energy_; }

 private:
  template <int N>
  using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;

  // Appends residual `value` with derivatives `grad` w.r.t. the coordinates of `vertices`.
  template <int N>
  void append(double scale, const Ad<N>& r, const int (&vertices)[N / 3]) {
    const int row = static_cast<int>(values_.size());
    values_.push_back(scale * r.value());
    if (!want_jacobian_) return;
    for (int v = 0; v < N / 3; ++v) {
      for (int k = 0; k < 3; ++k) triplets_.emplace_back(row, 3 * vertices[v] + k, scale * r.derivatives()[3 * v + k]);
    }
  }

  template <int N>
  static Vec3<Ad<N>> active(const Eigen::Vector3d& p, int slot) {
    Vec3<Ad<N>> out;
    for (int k = 0; k < 3; ++k) out[k] = Ad<N>(p[k], N, 3 * slot + k);
    return out;
  }

  // Eq. (9): √Ā_i·(g_i − w_i), three residuals whose Jacobian is √Ā_i/3 per vertex and axis.
  void fit(const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3d>& targets, std::size_t t) {
    const Eigen::Vector3i& f = mesh_->triangles[t];
    const double s = std::sqrt(rest_->area[t]);
    const Eigen::Vector3d g = (vertex(x, f[0]) + vertex(x, f[1]) + vertex(x, f[2])) / 3;
    const Eigen::Vector3d d = g - targets[t];
    if (!d.allFinite()) return;  // a barycentre the field cannot place (none for a finite mesh)
    energy_.fit += rest_->area[t] * d.squaredNorm();
    for (int k = 0; k < 3; ++k) {
      const int row = static_cast<int>(values_.size());
      values_.push_back(s * d[k]);
      if (!want_jacobian_) continue;
      for (int v = 0; v < 3; ++v) triplets_.emplace_back(row, 3 * f[v] + k, s / 3);
    }
  }

  // Eqs. (11) and (12) of one triangle.
  void shape(const std::vector<Eigen::Vector3d>& x, std::size_t t) {
    const Eigen::Vector3i& f = mesh_->triangles[t];
    const int vertices[3] = {f[0], f[1], f[2]};
    const Vec3<Ad<9>> a = active<9>(vertex(x, f[0]), 0), b = active<9>(vertex(x, f[1]), 1),
                      c = active<9>(vertex(x, f[2]), 2);
    const double rest_area = rest_->area[t];
    const Ad<9> area_change = triangle_area(a, b, c) / rest_area - 1.0;
    energy_.area += 0.5 * area_change.value() * area_change.value() * rest_area;
    append<9>(std::sqrt(options_->kappa * rest_area / 2), area_change, vertices);
    const Ad<9> angles[3] = {corner_angle(a, b, c), corner_angle(b, c, a), corner_angle(c, a, b)};
    for (int k = 0; k < 3; ++k) {
      const Ad<9> change = angles[k] / rest_->corner_angles[t][k] - 1.0;
      energy_.angle += change.value() * change.value() * rest_area / 6;
      append<9>(std::sqrt(options_->beta * rest_area / 6), change, vertices);
    }
  }

  // Eq. (13) of one edge; the change is wrapped into (−π, π] (a constant shift: the derivative is the same).
  void hinge(const std::vector<Eigen::Vector3d>& x, const Hinge& h) {
    const int vertices[4] = {h.a, h.b, h.c, h.d};
    const Ad<12> angle = hinge_angle(active<12>(vertex(x, h.a), 0), active<12>(vertex(x, h.b), 1),
                                     active<12>(vertex(x, h.c), 2), active<12>(vertex(x, h.d), 3));
    Ad<12> change = angle - h.rest_angle;
    change.value() = wrapped(change.value());
    energy_.hinge += change.value() * change.value() * h.weight;
    append<12>(std::sqrt(options_->alpha * h.weight), change, vertices);
  }

  const TriangleMesh* mesh_;
  const RestShape* rest_;
  const NonrigidOptions* options_;
  bool want_jacobian_ = false;
  std::vector<double> values_;
  std::vector<Eigen::Triplet<double>> triplets_;
  NonrigidEnergy energy_;
};

void validate_inputs(const TriangleMesh& rigid, const DistanceField& target, const NonrigidOptions& options) {
  validate(rigid, "non-rigid source");
  require(!rigid.triangles.empty(), ErrorCode::invalid_argument, "non-rigid registration of a mesh without triangles");
  validate(target, "non-rigid target field");
  require(options.kappa > 0 && options.beta > 0 && options.alpha > 0, ErrorCode::invalid_argument,
          "non-rigid coefficients kappa, beta and alpha must be positive");
  require(options.max_iterations >= 0 && options.initial_damping > 0, ErrorCode::invalid_argument,
          "non-rigid registration needs max_iterations >= 0 and a positive initial damping");
}

std::vector<Eigen::Vector3d> stepped(const std::vector<Eigen::Vector3d>& x, const Eigen::VectorXd& delta) {
  std::vector<Eigen::Vector3d> out = x;
  for (std::size_t i = 0; i < out.size(); ++i) out[i] += delta.segment<3>(3 * static_cast<Eigen::Index>(i));
  return out;
}

}  // namespace

NonrigidEnergy nonrigid_energy(const TriangleMesh& mesh, const TriangleMesh& rigid, const DistanceField& target,
                               const NonrigidOptions& options, const ExecutionContext& ctx) {
  validate_inputs(rigid, target, options);
  require(mesh.vertices.size() == rigid.vertices.size() && mesh.triangles == rigid.triangles, ErrorCode::size_mismatch,
          "the deformed mesh must have the rigid mesh's vertices and triangles");
  const RestShape rest = rest_shape(rigid, positions(rigid));
  const std::vector<Eigen::Vector3d> x = positions(mesh);
  Residuals residuals(rigid, rest, options);
  residuals.evaluate(x, barycentre_targets(rigid, x, target, ctx), false);
  return residuals.energy();
}

NonrigidResult register_nonrigid(const TriangleMesh& rigid, const DistanceField& target, const NonrigidOptions& options,
                                 const ExecutionContext& ctx) {
  validate_inputs(rigid, target, options);
  std::vector<Eigen::Vector3d> x = positions(rigid);
  const RestShape rest = rest_shape(rigid, x);
  const int variables = 3 * static_cast<int>(x.size());
  Residuals residuals(rigid, rest, options);
  residuals.evaluate(x, barycentre_targets(rigid, x, target, ctx), true);
  NonrigidResult result;
  result.before = residuals.energy();
  NonrigidEnergy current = result.before;
  double damping = options.initial_damping;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  for (; result.iterations < options.max_iterations; ++result.iterations) {
    const Eigen::SparseMatrix<double> j = residuals.jacobian(variables);
    const Eigen::SparseMatrix<double> jtj = j.transpose() * j;
    const Eigen::VectorXd gradient = j.transpose() * residuals.values();
    Eigen::SparseMatrix<double> damped = jtj;
    for (int i = 0; i < variables; ++i) damped.coeffRef(i, i) += damping * (jtj.coeff(i, i) + 1e-12);
    solver.compute(damped);
    require(solver.info() == Eigen::Success, ErrorCode::invalid_argument,
            "non-rigid registration: the damped normal equations could not be factorized");
    const std::vector<Eigen::Vector3d> trial = stepped(x, solver.solve(-gradient));
    Residuals next(rigid, rest, options);
    next.evaluate(trial, barycentre_targets(rigid, trial, target, ctx), true);
    if (next.energy().total < current.total) {
      const double decrease = (current.total - next.energy().total) / current.total;
      x = trial;
      residuals = std::move(next);
      current = residuals.energy();
      damping = std::max(damping / 3, 1e-9);
      if (decrease < options.min_relative_decrease) {
        ++result.iterations;
        break;
      }
    } else {
      damping *= 4;  // reject the step and lean toward gradient descent
    }
  }
  result.after = current;
  result.mesh = rigid;
  for (std::size_t i = 0; i < x.size(); ++i) result.mesh.vertices[i] = x[i].cast<float>();
  return result;
}

}  // namespace weft::engine
