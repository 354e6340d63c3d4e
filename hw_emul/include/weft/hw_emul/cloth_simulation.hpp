// Cloth physics by extended position-based dynamics (XPBD; Macklin, Müller & Chentanez 2016, with the small-
// steps scheme of Macklin et al. 2019): stretch constraints and dihedral bending with compliance, attachments to
// grippers, gravity, damping, a table with friction, and particle-level self-collision with friction.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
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
  // Table and props: slip below friction × contact depth sticks, faster slip loses this share. Cloth on
  // cloth: the same static part, and faster slip loses friction × depth of it (Coulomb).
  float friction = 0.6f;
  float thickness_m = 0.003f;  // particles keep at least this distance from the table and each other
  Eigen::Vector3f gravity{0, 0, -9.81f};
  // A piece of cloth (particles joined by edges: one garment) that nothing holds and that stays slower than
  // sleep_speed_m_s for sleep_frames frames sleeps: it skips the substeps, as it is, until cloth that moves
  // or a collider comes within sleep_margin_m of it. The rest of a pile then costs nothing while the robot
  // works on one garment.
  float sleep_speed_m_s = 0.005f;
  int sleep_frames = 30;
  float sleep_margin_m = 0.05f;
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
  bool asleep(int vertex) const;  // the vertex's piece of cloth sleeps (ClothParameters::sleep_speed_m_s)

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
  // Two particles near each other this frame (i awake), with the inverse masses the contact moves them by.
  struct Contact {
    int i, j;
    float wi, wj;
  };
  void find_contacts();
  void solve_contact(const Contact& c);
  // Particles joined by edges, with the ranges of constraints_ and hinges_ that act on them.
  struct Piece {
    std::vector<int> particles;
    std::size_t distances_begin = 0, distances_end = 0, hinges_begin = 0, hinges_end = 0;
    bool asleep = false;
    int calm_frames = 0;      // frames in a row held by nothing and slower than sleep_speed_m_s
    Eigen::AlignedBox3f box;  // its particles' bounds at the end of the last frame
  };
  void find_pieces();
  bool ready_to_sleep(const Piece& piece) const { return piece.calm_frames >= p_.sleep_frames; }
  Eigen::AlignedBox3f near(const Eigen::AlignedBox3f& box) const;  // grown by sleep_margin_m
  bool moving_near(const Eigen::AlignedBox3f& box) const;          // an awake piece not ready to sleep is near the box
  void wake(Piece& piece);
  void wake_near(const Eigen::AlignedBox3f& box);
  void update_sleep();

  TriangleMesh topology_;
  ClothParameters p_;
  std::vector<Eigen::Vector3f> x_, v_, previous_;
  std::vector<float> inverse_mass_, free_inverse_mass_;
  std::vector<Distance> constraints_;
  std::vector<Hinge> hinges_;
  std::vector<std::pair<int, Eigen::Vector3f>> attachments_;
  std::vector<Capsule> colliders_;
  std::vector<std::vector<int>> neighbours_;  // particles joined by an edge: never pushed apart
  std::vector<Piece> pieces_;
  std::vector<int> piece_of_;  // particle → its index in pieces_
  // find_contacts's spatial hash, kept to reuse memory: each particle's cell, its bucket, the particles by
  // bucket and where each bucket starts.
  std::vector<Eigen::Array<std::int64_t, 3, 1>> cell_;
  std::vector<int> cell_key_, cell_order_, cell_start_, cell_fill_;
  std::vector<Contact> contacts_;  // this frame's, each pair once
};

}  // namespace weft::hw_emul
