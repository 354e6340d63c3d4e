// The next regrasp point (seed 003 §III and §IV-B's global localisation): which hand lets go and which anchor
// it takes, chosen by the objective of eq. (3), then found on the reconstruction through the registered
// reference mesh.
#pragma once

#include <Eigen/Core>

#include "weft/core/mesh.hpp"
#include "weft/engine/regrasp/regrasp_objective.hpp"

namespace weft::engine {

enum class Hand { left, right };

struct RegraspChoice {
  Hand hand = Hand::right;   // the hand that lets go and regrasps
  int anchor = 0;            // index into S_g
  int reference_vertex = 0;  // that anchor's vertex on the reference mesh
  double log_objective = 0;  // ln f of eq. (3) expected once the hand holds the anchor
};

// Eq. (1) one hand at a time: the held hand keeps its recognised marginal Σ p(x_l, x_r | y), the regrasping
// hand holds anchor a for certain, and the (hand, a) with the largest ln f wins. The anchor the held hand most
// probably holds is excluded (two grippers cannot take one point). Ties go to the right hand and the lower
// anchor index. Throws weft::Error as validate() does, or for fewer than two anchors.
RegraspChoice choose_regrasp(const AnchorPoints& anchors, const RegraspGoal& goal, const GraspProbabilities& p);

struct ReconstructionPoint {
  int vertex = 0;                                      // index into the reconstruction's vertices
  Eigen::Vector3f position = Eigen::Vector3f::Zero();  // metres, the reconstruction's frame
  float distance_m = 0;                                // from the registered reference vertex
};

// §IV-B: `registered` is the reference mesh after rigid + non-rigid registration (register_meshes keeps the
// reference's vertex order), so its vertex `reference_vertex` is the anchor in the reconstruction's frame;
// the regrasp point is the reconstruction vertex nearest to it (a mesh or a point cloud). Throws weft::Error
// for an index out of range or an empty reconstruction; NaN vertices of the reconstruction are skipped.
ReconstructionPoint map_to_reconstruction(const TriangleMesh& registered, int reference_vertex,
                                          const TriangleMesh& reconstruction);

}  // namespace weft::engine
