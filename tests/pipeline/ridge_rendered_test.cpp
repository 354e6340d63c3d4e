// Ridge points on rendered cloth (seed 002 §III-A, issue 7): hw_emul's XPBD cloth settles over rods of known
// geometry lying on the table (settled once per arrangement, reused), the Embree camera renders it with the
// base camera's Kinect intrinsics (exact depth, and the Kinect sensor model with fixed seeds), and the
// pick-up pipeline of `weft pickup` (table plane → height map → ridge filter → NMS → pruning) runs on it.
// Its ridge pixels are matched to crests taken from the settled mesh (mesh_crests.hpp): a ridge pixel
// belongs to the nearest crest within the capture distance beside the crest's inside; every check also
// demands enough matched pixels, coverage of the crest and pruned points on it, so nothing matched fails.
// Within 1 px and 10° holds for symmetric folds seen from above; the tilted base camera and asymmetric
// folds bias the ridge by up to 3 and 4.5 px (eq. 1's bias towards the gentler flank), which the crest
// refinement (crest_refinement.hpp) removes: every ridge pixel refined, and the pruned points `weft pickup`
// ranks (refined by it), are checked against the crest as well. Crumpled piles (rendered smooth) are looser
// still: each test states the bound it checks and what was measured.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include "mesh_crests.hpp"
#include "pile_ridge_probe.hpp"
#include "weft/engine/pickup/crest_refinement.hpp"
#include "weft/engine/pickup/pile_pickup.hpp"
#include "weft/hw_emul/named_scenes.hpp"
#include "weft/hw_emul/workcell.hpp"

namespace weft {
namespace {

using testing_crests::CrestMatch;
using Crests = std::vector<std::vector<Eigen::Vector2d>>;

// A ridge pixel this close to a crest's inside belongs to it (6 px where the bound checked is above 1 px).
constexpr double capture_px = 4;

hw_emul::Capsule rod(float x, float y, float direction_deg, float length, float radius) {
  const float a = direction_deg * std::numbers::pi_v<float> / 180.0f;
  const Eigen::Vector3f half(0.5f * length * std::cos(a), 0.5f * length * std::sin(a), 0);
  const Eigen::Vector3f centre(x, y, radius);
  return hw_emul::Capsule{centre - half, centre + half, radius};
}

// Rods on the table with cloth settled over them, in the workcell, seen by a base camera 0.9 m above them at
// the tilt these measurements were made with (the robot loop's camera now looks from 1.35 m, workcell_layout.hpp).
struct RodPile {
  std::vector<hw_emul::Capsule> rods;
  std::unique_ptr<hw_emul::Workcell> cell;
};

hw_emul::Garment towel(float size_scale, std::uint64_t seed) {
  hw_emul::GarmentOptions options;
  options.vertex_spacing_m = 0.01f;  // finer than the thinnest rod's diameter, so no rod slips between particles
  options.size_scale = size_scale;
  return hw_emul::make_garment(hw_emul::GarmentType::towel, seed, options);
}

// Moves a garment (its frame: flat in x, y) so that its middle lies at `centre`, its x axis turned to `yaw_deg`.
void place(hw_emul::Garment& g, const Eigen::Vector3f& centre, float yaw_deg) {
  Eigen::Vector3f mid = Eigen::Vector3f::Zero();
  for (const Eigen::Vector3f& v : g.mesh.vertices) mid += v;
  mid /= static_cast<float>(g.mesh.vertices.size());
  const Eigen::Matrix3f turn =
      Eigen::AngleAxisf(yaw_deg * std::numbers::pi_v<float> / 180.0f, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  for (Eigen::Vector3f& v : g.mesh.vertices) v = centre + turn * (v - mid);
}

RodPile settle(std::vector<hw_emul::Capsule> rods, std::vector<hw_emul::Garment> garments) {
  hw_emul::WorkcellOptions options;
  options.rest_frames = 0;  // the cloth must not fall before the rods are in place
  options.layout.camera_eye = {0, -0.30f, 0.90f};
  options.layout.camera_target = {0, 0, 0};
  RodPile p{std::move(rods), std::make_unique<hw_emul::Workcell>(std::move(garments), options)};
  for (std::size_t i = 0; i < p.rods.size(); ++i) p.cell->world().add_prop("rod" + std::to_string(i), p.rods[i]);
  p.cell->world().settle(600);
  return p;
}

// Symmetric folds: each rod under its own small towel, laid centred across it and dropped from 2 cm above
// the rod, so the cloth falls the same way on both sides.
const RodPile& draped_rods() {
  static const RodPile pile = [] {
    std::vector<hw_emul::Capsule> rods{rod(-0.26f, 0.0f, 80, 0.22f, 0.010f), rod(0.0f, 0.02f, 105, 0.22f, 0.015f),
                                       rod(0.26f, -0.01f, 72, 0.22f, 0.020f)};
    std::vector<hw_emul::Garment> garments;
    for (std::size_t i = 0; i < rods.size(); ++i) {
      hw_emul::Garment g = towel(0.5f, 11 + i);
      const Eigen::Vector3f mid = 0.5f * (rods[i].a + rods[i].b);
      const Eigen::Vector3f d = rods[i].b - rods[i].a;
      place(g, mid + Eigen::Vector3f(0, 0, rods[i].radius_m + 0.02f),
            std::atan2(d.y(), d.x()) * 180.0f / std::numbers::pi_v<float>);
      garments.push_back(std::move(g));
    }
    return settle(std::move(rods), std::move(garments));
  }();
  return pile;
}

// A pile-like arrangement: one towel dropped flat over three rods side by side, and a T-shirt dropped over
// its right half, so each fold's flanks differ (the cloth spans to the next rod on one side and falls to the
// table or a garment's edge on the other) and the thickest rod's fold is two garments deep.
const RodPile& towel_over_rods() {
  static const RodPile pile = [] {
    std::vector<hw_emul::Capsule> rods{rod(-0.2f, 0.0f, 80, 0.3f, 0.012f), rod(0.0f, 0.01f, 105, 0.3f, 0.015f),
                                       rod(0.2f, -0.01f, 72, 0.3f, 0.020f)};
    hw_emul::Garment g = towel(1.0f, 7);
    place(g, {0, 0, 0.05f}, 0);
    hw_emul::GarmentOptions options;
    options.vertex_spacing_m = 0.015f;  // lies on the towel, not on a rod: a coarser mesh settles sooner
    hw_emul::Garment shirt = hw_emul::make_garment(hw_emul::GarmentType::tshirt, 8, options);
    place(shirt, {0.2f, 0, 0.09f}, 90);
    return settle(std::move(rods), {g, shirt});
  }();
  return pile;
}

testing_crests::View base_view(const RodPile& pile) {
  return {pile.cell->base_camera().intrinsics(), pile.cell->base_camera().pose()};
}

// A camera with the base camera's intrinsics 0.9 m straight above a rod's middle: it sees the fold's two
// flanks alike, where the tilted base camera sees the flank facing it stretched over more pixels.
testing_crests::View nadir_view(const RodPile& pile, const hw_emul::Capsule& rod) {
  const Eigen::Vector3f mid(0.5f * (rod.a.x() + rod.b.x()), 0.5f * (rod.a.y() + rod.b.y()), 0);
  return {pile.cell->base_camera().intrinsics(), hw_emul::look_at(mid + Eigen::Vector3f(0, 0, 0.9f), mid, {0, 1, 0})};
}

Crests rod_crests(const RodPile& pile, const testing_crests::View& view) {
  std::vector<TriangleMesh> cloth;
  for (const hw_emul::Garment& g : pile.cell->world().garments()) cloth.push_back(g.mesh);
  Crests crests;
  for (const hw_emul::Capsule& rod : pile.rods) crests.push_back(testing_crests::rod_crest(cloth, rod, view));
  return crests;
}

// The exact depth (still in whole millimetres) and the Kinect sensor model (axial noise, 1/8 px disparity
// steps, shadows) with fixed seeds.
struct Shot {
  const char* name;
  bool sensor_model;
  std::uint64_t seed;
};
const std::vector<Shot> exact_shot{{"exact", false, 1}};
const std::vector<Shot> both_shots{{"exact", false, 1}, {"kinect seed 1", true, 1}};
const std::vector<Shot> three_shots{{"exact", false, 1}, {"kinect seed 1", true, 1}, {"kinect seed 2", true, 2}};

// What `weft pickup` computes (table plane → height map → ridge filter → NMS → pruning) on one frame.
engine::PileGraspSelection pipeline_on(const RodPile& pile, const testing_crests::View& view, const Shot& shot) {
  hw_emul::SensorModel model;
  model.enabled = shot.sensor_model;
  hw_emul::WorkcellCamera camera(pile.cell->world(), view.camera, view.camera_to_world, shot.seed, nullptr, model);
  return engine::select_pile_grasps(camera.capture().depth, {});
}

// Per crest: how the ridge pixels after NMS that are matched to it (within capture_px of its inside) and
// the pruned points lie. Offsets are signed: positive on the side of the crest facing the camera (the side
// where the camera's foot on the table appears in the image).
struct CrestAccuracy {
  int matched = 0, within = 0;  // matched ridge pixels; those within 1 px and 10°
  int within_10deg = 0;         // matched ridge pixels within 10°, at any distance
  double mean_offset_px = 0, worst_px = 0, worst_deg = 0;
  double coverage = 0;                  // share of the crest's samples with a matched ridge pixel within 1 px of them
  int points = 0, points_within = 0;    // pruned (and refined) points matched to it; those within 1 px and 10°
  int refined = 0, refined_within = 0;  // every ridge pixel refined to the crest: matched, within 1 px and 10°
  double refined_worst_px = 0, refined_worst_deg = 0;
};

// Every ridge pixel after NMS as a point (not only the pruned ones), for the statistics of the refinement.
std::vector<ridge::RidgePoint> every_ridge_pixel(const engine::PileGraspSelection& s) {
  std::vector<ridge::RidgePoint> points;
  for (int y = 0; y < s.ridges.height(); ++y) {
    for (int x = 0; x < s.ridges.width(); ++x) {
      if (s.ridges.at(x, y) == 0) continue;
      points.push_back({x, y, s.ridge_maps.at(x, y, ridge::response_plane), s.ridge_maps.at(x, y, ridge::sigma_plane),
                        s.ridge_maps.at(x, y, ridge::normal_x_plane), s.ridge_maps.at(x, y, ridge::normal_y_plane)});
    }
  }
  return points;
}

Eigen::Vector2d position(const ridge::RidgePoint& p) { return {p.x + p.offset_x, p.y + p.offset_y}; }

std::vector<CrestAccuracy> measure(const engine::PileGraspSelection& s, const Crests& crests,
                                   const testing_crests::View& view, double capture = capture_px) {
  const Eigen::Vector3f eye = view.camera_to_world.translation();
  const Eigen::Vector2d foot_of_camera = testing_crests::project(view, {eye.x(), eye.y(), 0});
  std::vector<CrestAccuracy> a(crests.size());
  std::vector<std::vector<bool>> covered;
  for (const auto& c : crests) covered.emplace_back(c.size(), false);
  const auto within = [](const CrestMatch& m) { return m.distance_px <= 1 && m.angle_deg <= 10; };
  for (int y = 0; y < s.ridges.height(); ++y) {
    for (int x = 0; x < s.ridges.width(); ++x) {
      if (s.ridges.at(x, y) == 0) continue;
      const Eigen::Vector2d pixel(x, y);
      const Eigen::Vector2d normal(s.ridge_maps.at(x, y, ridge::normal_x_plane),
                                   s.ridge_maps.at(x, y, ridge::normal_y_plane));
      const CrestMatch m = testing_crests::match_to_crest(crests, pixel, normal, capture);
      if (m.crest < 0) continue;
      CrestAccuracy& c = a[static_cast<std::size_t>(m.crest)];
      ++c.matched;
      const Eigen::Vector2d facing = foot_of_camera - m.foot;
      c.mean_offset_px += (pixel - m.foot).dot(facing) >= 0 ? m.distance_px : -m.distance_px;
      c.worst_px = std::max(c.worst_px, m.distance_px);
      c.worst_deg = std::max(c.worst_deg, m.angle_deg);
      c.within_10deg += m.angle_deg <= 10;
      if (!within(m)) continue;
      ++c.within;
      const auto& line = crests[static_cast<std::size_t>(m.crest)];
      for (std::size_t i = 0; i < line.size(); ++i) {
        if ((line[i] - pixel).norm() <= 1) covered[static_cast<std::size_t>(m.crest)][i] = true;
      }
    }
  }
  for (std::size_t c = 0; c < crests.size(); ++c) {
    if (a[c].matched > 0) a[c].mean_offset_px /= a[c].matched;
    a[c].coverage = static_cast<double>(std::count(covered[c].begin(), covered[c].end(), true)) /
                    static_cast<double>(std::max<std::size_t>(1, covered[c].size()));
  }
  for (const ridge::RidgePoint& p : s.points) {
    const CrestMatch m = testing_crests::match_to_crest(crests, position(p), {p.normal_x, p.normal_y}, capture);
    if (m.crest < 0) continue;
    ++a[static_cast<std::size_t>(m.crest)].points;
    if (within(m)) ++a[static_cast<std::size_t>(m.crest)].points_within;
  }
  // As select_pile_grasps refines its pruned points.
  const ridge::CrestRefineParams crest = engine::crest_params({}, static_cast<float>(s.table.d / view.camera.fx));
  for (const ridge::RidgePoint& p : ridge::refine_to_crest(s.height.view(), every_ridge_pixel(s), crest)) {
    const CrestMatch m = testing_crests::match_to_crest(crests, position(p), {p.normal_x, p.normal_y}, capture);
    if (m.crest < 0) continue;
    CrestAccuracy& c = a[static_cast<std::size_t>(m.crest)];
    ++c.refined;
    c.refined_within += within(m);
    c.refined_worst_px = std::max(c.refined_worst_px, m.distance_px);
    c.refined_worst_deg = std::max(c.refined_worst_deg, m.angle_deg);
  }
  return a;
}

void report(const std::string& what, const CrestAccuracy& a) {
  std::printf(
      "%-34s %3d matched, %3d within 1 px and 10 deg, %3d within 10 deg, mean offset %+.2f px, worst %.2f px "
      "%.1f deg, coverage %.2f, pruned points %d (%d within); refined %d, %d within, worst %.2f px %.1f deg\n",
      what.c_str(), a.matched, a.within, a.within_10deg, a.mean_offset_px, a.worst_px, a.worst_deg, a.coverage,
      a.points, a.points_within, a.refined, a.refined_within, a.refined_worst_px, a.refined_worst_deg);
}

// Seen from straight above, a fold whose flanks fall alike has its ridge on the crest: every ridge pixel
// matched to the crest lies within 1 px and 10° of it, the crest is covered, and pruning keeps a point on it.
TEST(RidgeOnRenderedCloth, FoldsSeenFromAboveLieWithin1PxAnd10DegOfTheCrest) {
  const RodPile& pile = draped_rods();
  for (std::size_t r = 0; r < pile.rods.size(); ++r) {
    const testing_crests::View view = nadir_view(pile, pile.rods[r]);
    const Crests crests = rod_crests(pile, view);
    ASSERT_GE(crests[r].size(), 50u) << "rod " << r << ": the cloth must lie over the rod";
    for (const Shot& shot : both_shots) {
      const engine::PileGraspSelection s = pipeline_on(pile, view, shot);
      const CrestAccuracy a = measure(s, crests, view)[r];
      const std::string what = "rod " + std::to_string(r) + " from above, " + shot.name;
      report(what, a);
      EXPECT_GE(a.matched, 40) << what;
      EXPECT_EQ(a.within, a.matched) << what;
      EXPECT_GE(a.coverage, 0.9) << what;
      EXPECT_GE(a.points, 1) << what;
      EXPECT_EQ(a.points_within, a.points) << what;
      // Refined, every ridge pixel stays: measured within 0.19 px (exact) and 0.69 px (Kinect).
      EXPECT_EQ(a.refined, a.matched) << what;
      EXPECT_EQ(a.refined_within, a.refined) << what;
      // The check can fail: against the crest moved 2 px sideways almost nothing is within 1 px.
      Crests moved = crests;
      for (Eigen::Vector2d& q : moved[r]) q.x() += 2;
      const CrestAccuracy off = measure(s, moved, view)[r];
      EXPECT_LT(off.within, a.matched / 10) << what;
      EXPECT_LT(off.coverage, 0.1) << what;
    }
  }
}

// The robot loop's base camera looks down at 18° from 0.9 m: a fold off the image's middle has its flank
// facing the camera spread over more pixels than the other, and eq. (1) — the smaller of the two flank
// slopes σ either side — peaks off the crest towards the gentler flank (seed 002 §VII-B: "biased fold
// locations when folds were asymmetric"). Refined onto the middle of the top, the points are back on the
// crest: measured, every ridge pixel within 1 px and 10° (worst 0.97 px, Kinect; 59–63 of 61–63 with the
// parabola through the maximum, worst 1.28 px), and every pruned point. Checked: 95 % of the refined pixels
// and 1.2 px, all pruned points.
TEST(RidgeOnRenderedCloth, TheTiltedBaseCameraBiasesOffAxisFoldsTowardsItselfUntilRefined) {
  const RodPile& pile = draped_rods();
  const testing_crests::View view = base_view(pile);
  const Crests crests = rod_crests(pile, view);
  for (const Shot& shot : three_shots) {
    const std::vector<CrestAccuracy> a = measure(pipeline_on(pile, view, shot), crests, view, 6);
    for (std::size_t r = 0; r < a.size(); ++r) {
      const std::string what = "rod " + std::to_string(r) + " base camera, " + shot.name;
      report(what, a[r]);
      EXPECT_GE(a[r].matched, 40) << what;
      EXPECT_LE(a[r].worst_deg, 10) << what;
      EXPECT_LE(a[r].worst_px, 3) << what;
      EXPECT_GE(a[r].points, 1) << what;
      EXPECT_EQ(a[r].points_within, a[r].points) << what;
      EXPECT_GE(a[r].refined, 0.95 * a[r].matched) << what;
      EXPECT_GE(a[r].refined_within, 0.95 * a[r].refined) << what;
      EXPECT_LE(a[r].refined_worst_px, 1.2) << what;
    }
    // Rod 1 runs along the tilt, so the view is level across it: its fold stays on the crest (unrefined,
    // worst 1.56 px with the default level-1 pyramid, 1.28 px with every scale at full resolution).
    EXPECT_GE(a[1].within, 0.6 * a[1].matched) << shot.name;
    EXPECT_LE(a[1].worst_px, 1.6) << shot.name;
    // Rods 0 and 2 lie 0.26 m to either side: their ridges shift towards the camera, by 1.5–2.2 px.
    EXPECT_GE(a[0].mean_offset_px, 1) << shot.name;
    EXPECT_GE(a[2].mean_offset_px, 1) << shot.name;
  }
}

// A towel over three rods and a T-shirt over its right half: each fold's flanks differ, and eq. (1)'s bias
// towards the gentler flank stays even from straight above. Measured (fixed seeds, dihedral bending, friction
// between the layers): 47–111 ridge pixels matched to a crest (the middle rod's the fewest, from above: 38 %
// of its crest covered), worst 2.5 px, 10–97 % within 1 px (the off-axis rods seen by the tilted camera the
// fewest), all within 10° (worst 8.1°); refined, all but one within 1 px and 10° (worst
// 1.02 px) and every pruned point. Checked: 40 matched, 4.5 px, 75 % within 10°, none beyond 25°, 85 %
// refined, 90 % of them within, 1.5 px.
TEST(RidgeOnRenderedCloth, AsymmetricFoldsUnderTwoGarmentsStayWithin4_5PxAndRefineOntoTheCrest) {
  const RodPile& pile = towel_over_rods();
  for (int v = -1; v < 3; ++v) {
    const testing_crests::View view =
        v < 0 ? base_view(pile) : nadir_view(pile, pile.rods[static_cast<std::size_t>(v)]);
    const Crests crests = rod_crests(pile, view);
    for (const Shot& shot : v < 0 ? both_shots : exact_shot) {
      const std::vector<CrestAccuracy> a = measure(pipeline_on(pile, view, shot), crests, view, 6);
      for (std::size_t r = 0; r < a.size(); ++r) {
        if (v >= 0 && static_cast<int>(r) != v) continue;  // from above: the rod under the camera
        const std::string what =
            "towel rod " + std::to_string(r) + (v < 0 ? " base camera, " : " from above, ") + shot.name;
        report(what, a[r]);
        EXPECT_GE(a[r].matched, 40) << what;
        EXPECT_GE(a[r].within_10deg, 0.75 * a[r].matched) << what;
        EXPECT_GE(a[r].points, 1) << what;
        EXPECT_GE(a[r].refined, 0.85 * a[r].matched) << what;
        EXPECT_GE(a[r].points_within, a[r].points - 1) << what;
        EXPECT_LE(a[r].worst_px, 4.5) << what;
        EXPECT_LE(a[r].worst_deg, 25) << what;
        EXPECT_GE(a[r].refined_within, 0.9 * a[r].refined) << what;
        EXPECT_LE(a[r].refined_worst_px, 1.5) << what;
      }
    }
  }
}

// pile-3 (the pile `make run` picks from, seed 2), its garments rendered as their smooth subdivision surface
// (SceneObject::smooth; hw_emul's 2 cm facets are a simulation artefact that real cloth does not have): the
// pruned ridge points that `weft pickup` ranks, each probed against the meshes' own crest across it
// (mesh_crests.hpp: exact ray heights on the same smooth surface every 0.05 px along the point's normal, a
// crest that falls 4 mm on both sides within 14 px). Crumpled cloth is far from the rods' clean folds and
// the camera looks down at 16°. Measured with dihedral bending, friction between the layers and the default
// level-1 ridge pyramid (exact depth, Kinect seeds 1–2): 50–65 points (98–109 before the refinement's
// straightness check), 95–98 % on a mesh crest; of those 96–100 % within 3 px, 86–97 % within 1 px of the
// cap's middle (the strict figure), 94–95 % within 10°, 92–98 % within 1 px of the top's own stretch (the
// run within 0.25 mm of the top, below the depth's whole millimetre: ProbeParams::top_depth_m). Checked:
// the floors of expect_on_the_mesh_crests (pile_ridge_probe.hpp), at least 40 points.
TEST(RidgeOnPile, PrunedPointsOfSmoothPile3LieOnTheMeshCrests) {
  hw_emul::Scene scene = hw_emul::make_named_scene("pile-3", 2);
  hw_emul::smooth_garments(scene);
  for (const Shot& shot : three_shots) {
    testing_crests::expect_on_the_mesh_crests(testing_crests::probe_pile(scene, shot.sensor_model, shot.seed),
                                              std::string("pile-3 seed 2, ") + shot.name, 40);
  }
}

}  // namespace
}  // namespace weft
