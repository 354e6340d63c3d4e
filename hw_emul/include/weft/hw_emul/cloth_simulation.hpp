// Cloth physics by extended position-based dynamics (XPBD; Macklin, Müller & Chentanez 2016, with the small-
// steps scheme of Macklin et al. 2019): stretch constraints and dihedral bending with compliance, attachments to
// grippers, gravity, damping, a table with friction, and particle-level self-collision.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "weft/core/mesh.hpp"
#include "weft/hw_emul/capsule.hpp"

namespace weft::hw_emul {

struct ClothParameters {
  float frame_dt_s = 1.0f / 60.0f;    // one call of step() advances this much simulated time
  int substeps = 12;                  // XPBD substeps per frame (one constraint pass each)
  float areal_density_kg_m2 = 0.15f;  // mass per area: 0.15 kg/m² is a light cotton jersey
  float stretch_compliance = 1e-8f;   // inverse stiffness of the edges (m/N): near-inextensible cloth
  // Flexural rigidity B (N·m): bending moment per width over curvature. KES-FB2 bending tests put light
  // cotton shirting and jersey at 0.05–0.3 gf·cm²/cm; 0.2 gf·cm²/cm is 2e-5 N·m (hw_emul/README.md).
  float bending_rigidity_nm = 2e-5f;
  float damping_per_s = 2.5f;   // fraction of velocity lost per second (air drag and internal friction)
  float table_height_m = 0.0f;  // the table's top; NaN for no table
  float friction = 0.6f;  // table and props: slip below friction × contact depth sticks, faster slip loses this share
  float thickness_m = 0.003f;  // particles keep at least this distance from the table and each other
  Eigen::Vector3f gravity{0, 0, -9.81f};
};

class ClothSimulation {
 public:
  // Vertices that coincide (the sewn seams of a two-layer garment) are one particle already in the mesh.
  ClothSimulation(const TriangleMesh& rest_mesh, const ClothParameters& parameters);

  // Holds `vertex` at `position` (a gripper's grasp), until released. Moving the target moves the cloth.
  void attach(int vertex, const Eigen::Vector3f& position);
  void release(int vertex);
  bool attached(int vertex) const;

  // Rigid obstacles, in the order added; a collider can be moved (a brush sweeping the table).
  int add_collider(const Capsule& capsule);
  void move_collider(int index, const Capsule& capsule);
  const std::vector<Capsule>& colliders() const { return colliders_; }

  void step();                                               // advances one frame
  void step_until_settled(float speed_m_s, int max_frames);  // stops once every particle is slower
  float max_speed() const;

  const std::vector<Eigen::Vector3f>& positions() const { return x_; }
  TriangleMesh mesh() const;  // the rest mesh's topology at the current positions
  // Places the whole cloth anew (e.g. dropping it from a height); velocities are zeroed.
  void set_positions(const std::vector<Eigen::Vector3f>& positions);

 private:
  struct Distance {
    int a, b;
    float rest;
    float compliance;
  };
  void substep(float h);
  struct Hinge {
    std::array<int, 4> vertices;  // the shared edge's ends, then the far corners (dihedral_angle.hpp's order)
    float rest_angle;
    float compliance;
  };
  void add_hinge(const TriangleMesh& rest, int a, int b, int c, int d, float areas);
  void solve_distance(const Distance& c, float h);
  void solve_hinge(const Hinge& hinge, float h);
  void collide_table(int i);
  void collide_capsules(int i);
  void apply_friction(int i, const Eigen::Vector3f& normal, float depth);
  void collide_self();
  void push_apart(int i, int j);

  TriangleMesh topology_;
  ClothParameters p_;
  std::vector<Eigen::Vector3f> x_, v_, previous_;
  std::vector<float> inverse_mass_, free_inverse_mass_;
  std::vector<Distance> constraints_;
  std::vector<Hinge> hinges_;
  std::vector<std::pair<int, Eigen::Vector3f>> attachments_;
  std::vector<Capsule> colliders_;
  std::vector<std::vector<int>> neighbours_;  // particles joined by an edge: never pushed apart
  std::vector<int> cell_key_, cell_order_, cell_start_,
      cell_fill_;  // collide_self's spatial hash, kept to reuse memory
};

}  // namespace weft::hw_emul
