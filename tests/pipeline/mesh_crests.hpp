// Ground-truth fold crests of settled cloth, taken from the cloth's triangle mesh and the props' geometry
// only (never from a rendered depth image or the ridge filter), projected through the camera into pixels;
// and the matching of ridge points to them. Used by ridge_rendered_test.cpp.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "weft/core/camera.hpp"
#include "weft/core/mesh.hpp"
#include "weft/hw_emul/capsule.hpp"
#include "weft/hw_emul/ray_caster.hpp"
#include "weft/kernels/ridge_points.hpp"

namespace weft::testing_crests {

// A camera as the scene has it: intrinsics and the camera-to-world pose (camera frame x right, y down).
struct View {
  CameraIntrinsics camera;
  Eigen::Isometry3f camera_to_world = Eigen::Isometry3f::Identity();
};

// A world point's pixel coordinates (u = cx + fx·x/z, the convention of weft::backproject).
Eigen::Vector2d project(const View& view, const Eigen::Vector3f& world);

struct RodCrestParams {
  float end_margin_m = 0.05f;   // cross-sections start and stop this far inside the rod's ends
  float step_m = 0.002f;        // between cross-sections along the rod
  float half_window_m = 0.03f;  // the cloth is looked at this far to either side of the rod's axis
  float cap_depth_m = 0.002f;   // the crest is the centre of the cloth lying within this of its top
};

// The crest of the cloth lying over a rod on the table (the rod's axis horizontal). In each vertical plane
// across the rod, the upper envelope of the cloth's triangles (their exact cross-sections, sampled every
// 0.25 mm across) has a top; the crest point is the middle of the contiguous stretch around that top that
// lies within cap_depth_m of it, at the top's height. A single highest vertex is not used: the cloth's mesh
// is faceted (1–2 cm edges) and flat on the rod's top within a fraction of a millimetre, so its argmax
// wanders by several pixels across the rod while the fold's shape does not. Returns the crest points in
// pixels, ordered along the rod; a cross-section with no cloth above the rod is skipped. It reads the flat
// triangles, so it is the crest of a faceted render (the rod tests render faceted).
std::vector<Eigen::Vector2d> rod_crest(const std::vector<TriangleMesh>& cloth, const hw_emul::Capsule& rod,
                                       const View& view, const RodCrestParams& params = {});

// A ridge point's match to the nearest crest polyline within the capture distance, beside its inside (a
// point beyond either end of a crest is not matched to it): which crest, the distance to it (px), the
// nearest crest point (`foot`), and the angle between the point's fold direction and the crest's (deg, in
// [0, 90]; the crest's direction is taken over 7 samples, which a single mesh facet cannot tilt).
struct CrestMatch {
  int crest = -1;  // −1: no crest within the capture distance
  double distance_px = 0;
  Eigen::Vector2d foot{0, 0};
  double angle_deg = 0;
};

// `normal` is the ridge point's unit normal across the fold (the fold runs along (−ny, nx)).
CrestMatch match_to_crest(const std::vector<std::vector<Eigen::Vector2d>>& crests, const Eigen::Vector2d& pixel,
                          const Eigen::Vector2d& normal, double capture_px);

struct ProbeParams {
  double half_length_px = 14;       // the probe line runs this far to either side of the ridge point
  double step_px = 0.05;            // between rays along it
  double min_prominence_m = 0.004;  // the mesh must fall this far below the crest on both sides
  // As RodCrestParams::cap_depth_m. Kept on smooth surfaces: a broad top's single highest point moves by
  // pixels for a tenth of a millimetre, the middle of its top 2 mm does not (the gripper closes on those).
  // Measured on smooth pile-3 (seeds 1–3): with a 1 mm cap the refined points' share within 1 px moves by
  // −11 to +4 points, with the bare maximum it falls by 1–12; within 3 px both fall, by up to 13.
  double cap_depth_m = 0.002;
  // The top's own stretch: the run within this of the top, where "the crest position" itself is uncertain.
  // The camera's depth is whole millimetres (exact renders too), so no depth-based method can tell points
  // within a quarter of that from the top; on broad tops (a 2 mm cap ≥ 8 px wide) this stretch is 4–6 px
  // wide and the cap's middle moves by under 1 px between 0.5 and 3 mm caps. A second, looser figure only,
  // always reported beside the strict cap-middle one (ProbeCounts).
  double top_depth_m = 0.00025;
  double side_offset_px = 3;  // the crest is probed again this far along the fold on either side
};

// The mesh's own crest near a ridge point of a pile. Rays through the image line across the fold at the
// point (along its normal) hit the settled meshes as `meshes` casts them — flat triangles, or for smooth
// objects the same Embree subdivision surface the camera rendered — exactly, with no sensor model;
// their heights above the table (z = 0) form a profile whose crest is found as in rod_crest. The point is
// on a mesh crest when the profile's top is a real one (it falls by min_prominence_m on both sides within
// the line) and lies within the line's middle half; its offset is then the crest's distance from the point
// along the line. Two more probes side_offset_px along the fold on either side give the crest's local
// direction, compared with the point's.
struct Probe {
  bool on_crest = false;
  double offset_px = 0;    // from the cap's middle (the strict figure)
  double from_top_px = 0;  // from the top's own stretch (ProbeParams::top_depth_m; 0 inside it)
  double angle_deg = 0;
};

Probe probe_mesh_crest(const hw_emul::RayCaster& meshes, const View& view, const Eigen::Vector2d& pixel,
                       const Eigen::Vector2d& normal, const ProbeParams& params = {});

// Every point probed: how many lie on a mesh crest, and of those how many within 1 px, within 3 px and
// within 10° of it (of the cap's middle), and how many within 1 px of the top's own stretch.
struct ProbeCounts {
  int points = 0, on_crest = 0, within_1px = 0, within_3px = 0, within_10deg = 0;
  int within_1px_of_top = 0;
};

ProbeCounts probe_points(const hw_emul::RayCaster& meshes, const View& view,
                         const std::vector<ridge::RidgePoint>& points, const ProbeParams& params = {});

}  // namespace weft::testing_crests
