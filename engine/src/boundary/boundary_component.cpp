// The boundary-component pipeline of seed 004 §IV, one frame: edges → skeleton → graph in the ROI → edges that
// pass a criterion → simple cycles → the cycle of expected length with the best convexity → 3D polygon.
#include "weft/engine/boundary/boundary_component.hpp"

#include <algorithm>
#include <cmath>

#include "weft/core/error.hpp"
#include "weft/engine/boundary/edge_cleanup.hpp"
#include "weft/engine/boundary/skeleton_cleanup.hpp"
#include "weft/kernels/zhang_suen.hpp"

namespace weft::boundary {
namespace {

// Invalid readings of every frame → the background depth, so the edge detector sees a jump there.
Image<float> with_background(ConstImageView<float> frames, float background_m) {
  Image<float> out(frames.width, frames.height, frames.planes);
  for (int i = 0; i < frames.planes; ++i)
    for (int y = 0; y < frames.height; ++y)
      for (int x = 0; x < frames.width; ++x) {
        const float z = frames.at(x, y, i);
        out.at(x, y, i) = z > 0.0f && std::isfinite(z) ? z : background_m;
      }
  return out;
}

// The mean of each pixel's valid readings over the frames (NaN where none): the criteria and the lifting read
// this rather than one frame, whose sensor noise is larger than the few millimetres Fig. 5 compares.
Image<float> temporal_mean(ConstImageView<float> frames) {
  Image<float> mean(frames.width, frames.height, 1, NAN);
  for (int y = 0; y < frames.height; ++y)
    for (int x = 0; x < frames.width; ++x) {
      double sum = 0;
      int n = 0;
      for (int i = 0; i < frames.planes; ++i) {
        const float z = frames.at(x, y, i);
        if (z > 0.0f && std::isfinite(z)) sum += z, ++n;
      }
      if (n > 0) mean.at(x, y) = static_cast<float>(sum / n);
    }
  return mean;
}

void mask_outside(Image<std::uint8_t>& skeleton, const Roi& roi) {
  for (int y = 0; y < skeleton.height(); ++y)
    for (int x = 0; x < skeleton.width(); ++x)
      if (x < roi.x0 || x >= roi.x1 || y < roi.y0 || y >= roi.y1) skeleton.at(x, y) = 0;
}

// Junction clusters: node pixels joined by edges without pixels are one junction drawn a few pixels wide.
// Left apart, every cluster is a clique of tiny edges, and each of its triangles multiplies the simple
// cycles through it; so clusters become one node each for the cycle search.
std::vector<int> junction_of_node(const contour::ContourGraph& graph) {
  std::vector<int> parent(graph.nodes.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  const auto root = [&](int v) {
    while (parent[static_cast<std::size_t>(v)] != v)
      v = parent[static_cast<std::size_t>(v)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(v)])];
    return v;
  };
  for (const contour::ContourEdge& e : graph.edges)
    if (e.path.empty()) parent[static_cast<std::size_t>(root(e.from))] = root(e.to);
  std::vector<int> junction(graph.nodes.size());
  for (std::size_t i = 0; i < junction.size(); ++i) junction[i] = root(static_cast<int>(i));
  return junction;
}

// The simple cycles through the kept edges that have pixels, nodes merged into junctions; steps are
// renumbered to index the whole graph's edges.
contour::CycleSearch cycles_of_kept(const contour::ContourGraph& graph, const std::vector<int>& kept) {
  const std::vector<int> junction = junction_of_node(graph);
  std::vector<std::pair<int, int>> edges;
  std::vector<int> graph_edge;
  for (int e : kept) {
    const contour::ContourEdge& edge = graph.edges[static_cast<std::size_t>(e)];
    if (edge.path.empty()) continue;
    edges.emplace_back(junction[static_cast<std::size_t>(edge.from)], junction[static_cast<std::size_t>(edge.to)]);
    graph_edge.push_back(e);
  }
  contour::CycleSearch search = contour::find_simple_cycles(static_cast<int>(graph.nodes.size()), edges);
  for (contour::SimpleCycle& c : search.cycles)
    for (contour::CycleStep& s : c.steps) s.edge = graph_edge[static_cast<std::size_t>(s.edge)];
  return search;
}

// The pixels of a cycle: each step's start node pixel, then its path.
std::vector<contour::Pixel> walk_pixels(const contour::ContourGraph& graph, const contour::SimpleCycle& cycle) {
  std::vector<contour::Pixel> out;
  for (const contour::CycleStep& s : cycle.steps) {
    const contour::ContourEdge& e = graph.edges[static_cast<std::size_t>(s.edge)];
    out.push_back(graph.nodes[static_cast<std::size_t>(s.reversed ? e.to : e.from)]);
    if (s.reversed)
      out.insert(out.end(), e.path.rbegin(), e.path.rend());
    else
      out.insert(out.end(), e.path.begin(), e.path.end());
  }
  return out;
}

struct CycleScore {
  double length_px = 0;
  double convex_ratio = 0;
};

CycleScore score_cycle(const std::vector<contour::EdgeScore>& scores, const contour::SimpleCycle& cycle) {
  int points = static_cast<int>(cycle.nodes.size()), convex = 0;
  for (const contour::CycleStep& s : cycle.steps) {
    points += scores[static_cast<std::size_t>(s.edge)].points;
    convex += scores[static_cast<std::size_t>(s.edge)].convex_points;
  }
  return {static_cast<double>(points), static_cast<double>(convex) / std::max(1, points)};
}

// §IV-C: of the cycles in the expected length range that stick out better than the threshold, the best.
void choose(Detection& d, const Params& params) {
  double best = -1;
  for (std::size_t i = 0; i < d.search.cycles.size(); ++i) {
    const CycleScore s = score_cycle(d.scores, d.search.cycles[i]);
    if (s.length_px < params.min_length_px || s.length_px > params.max_length_px) continue;
    if (s.convex_ratio < params.min_convex_ratio || s.convex_ratio <= best) continue;
    best = s.convex_ratio;
    d.chosen = i;
    d.chosen_convex_ratio = s.convex_ratio;
  }
  if (!d.chosen)
    d.failure = std::to_string(d.search.cycles.size()) + " simple cycles, none of length " +
                std::to_string(params.min_length_px) + "–" + std::to_string(params.max_length_px) +
                " px with a convex share of at least " + std::to_string(params.min_convex_ratio);
}

}  // namespace

Roi roi_around(const Eigen::Vector3d& centre_camera_m, double radius_m, const CameraIntrinsics& camera) {
  require(centre_camera_m.z() > 0 && radius_m > 0, ErrorCode::invalid_argument,
          "region of interest around a point behind the camera or with a radius of " + std::to_string(radius_m) + " m");
  const double u = camera.cx + camera.fx * centre_camera_m.x() / centre_camera_m.z();
  const double v = camera.cy + camera.fy * centre_camera_m.y() / centre_camera_m.z();
  const double ru = camera.fx * radius_m / centre_camera_m.z(), rv = camera.fy * radius_m / centre_camera_m.z();
  const auto clip = [](double value, int size) {
    return static_cast<int>(std::clamp(std::floor(value), 0.0, double(size)));
  };
  return {clip(u - ru, camera.width), clip(v - rv, camera.height), clip(u + ru + 1, camera.width),
          clip(v + rv + 1, camera.height)};
}

std::vector<contour::Pixel> cycle_contour(const Detection& d, std::size_t index) {
  require(index < d.search.cycles.size(), ErrorCode::invalid_argument,
          "cycle " + std::to_string(index) + " of " + std::to_string(d.search.cycles.size()));
  return walk_pixels(d.graph, d.search.cycles[index]);
}

Detection detect(ConstImageView<float> frames, const CameraIntrinsics& camera, const Roi& roi, const Params& params,
                 const ExecutionContext& ctx) {
  require(roi.x0 < roi.x1 && roi.y0 < roi.y1, ErrorCode::invalid_argument, "empty region of interest");
  require(!frames.empty(), ErrorCode::invalid_argument, "boundary detection in an empty depth input");
  Detection d;
  const Image<float> filled = with_background(frames, params.background_depth_m);
  d.edges = normal_edges::detect(filled.view(), camera, params.edges, ctx);
  Image<std::uint8_t> closed = d.edges;
  contour::fill_small_holes(closed.view(), params.max_hole_px);
  d.skeleton = zhang_suen::thin(closed.view(), ctx);
  mask_outside(d.skeleton, roi);
  contour::remove_staircase_corners(d.skeleton.view());
  d.graph = contour::build_contour_graph(d.skeleton.view());
  const Image<float> mean = temporal_mean(frames);
  const ConstImageView<float> depth = mean.view();
  d.scores = contour::score_edges(depth, d.graph, params.criteria);
  for (std::size_t e = 0; e < d.scores.size(); ++e)
    if (d.scores[e].kept) d.kept_edges.push_back(static_cast<int>(e));
  d.search = cycles_of_kept(d.graph, d.kept_edges);
  if (!d.search.complete) {
    d.failure = d.search.gave_up_reason;
    return d;
  }
  choose(d, params);
  if (!d.chosen) return d;
  d.contour = walk_pixels(d.graph, d.search.cycles[*d.chosen]);
  d.corners = contour::polygon_corners(d.contour, params.corners);
  std::vector<contour::Pixel> corner_pixels;
  for (int i : d.corners) corner_pixels.push_back(d.contour[static_cast<std::size_t>(i)]);
  d.polygon_3d = contour::lift_to_3d(depth, camera, corner_pixels, params.lift_search_px);
  return d;
}

}  // namespace weft::boundary
