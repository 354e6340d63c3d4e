// Active Random Forest inference (seed 002 Algorithm 1) and Table I's baselines; see arf_inference.hpp.
#include "weft/engine/recognition/arf_inference.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>

#include "weft/core/error.hpp"
#include "weft/engine/recognition/grasp_in_view.hpp"

namespace weft::engine {
namespace {

// Hough neighbourhoods: votes closer than these to a candidate support it. Half the evaluation criteria
// of §VII-B (10 cm, 18°), so the winning cluster is tighter than what counts as correct.
constexpr float grasp_vote_radius_m = 0.05f;
const float pose_vote_cosine = std::cos(9.0f * std::numbers::pi_v<float> / 180.0f);

struct Vote {
  Eigen::Vector3f value;
  float weight;
};

// The vote with the largest weighted support, refined to the weighted mean of its supporters.
Eigen::Vector3f hough(const std::vector<Vote>& votes, bool direction) {
  if (votes.empty()) return Eigen::Vector3f::Zero();
  const auto near = [&](const Vote& a, const Vote& b) {
    return direction ? a.value.dot(b.value) >= pose_vote_cosine : (a.value - b.value).norm() <= grasp_vote_radius_m;
  };
  std::size_t best = 0;
  float best_support = -1;
  for (std::size_t i = 0; i < votes.size(); ++i) {
    float support = 0;
    for (const Vote& v : votes) support += near(votes[i], v) ? v.weight : 0.0f;
    if (support > best_support) best_support = support, best = i;
  }
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  for (const Vote& v : votes) {
    if (near(votes[best], v)) sum += v.weight * v.value;
  }
  return direction && sum.norm() > 0 ? Eigen::Vector3f(sum.normalized()) : Eigen::Vector3f(sum / best_support);
}

// The reached leaves of every analysed view, with the frame change of the view they were reached from.
struct ReachedLeaf {
  std::int32_t node;
  int relative_viewpoint;
};

// `views[k]`: relative viewpoint k's view, in which its leaves' grasp modes (grasp_in_view.hpp) are read.
ArfEstimate estimate(const ArfModel& model, const std::vector<ReachedLeaf>& leaves, const ArfFrameChange& to_start,
                     const std::vector<arf::ViewInput>& views, const CameraIntrinsics& camera) {
  ArfEstimate e;
  e.leaves = static_cast<int>(leaves.size());
  e.class_probability.assign(static_cast<std::size_t>(model.classes), 0.0f);
  if (leaves.empty()) return e;
  for (const ReachedLeaf& l : leaves) {
    for (int c = 0; c < model.classes; ++c)
      e.class_probability[c] += model.probability(l.node, c) / static_cast<float>(leaves.size());
  }
  e.garment_class = static_cast<int>(std::max_element(e.class_probability.begin(), e.class_probability.end()) -
                                     e.class_probability.begin());
  std::vector<Vote> grasp, pose;
  for (const ReachedLeaf& l : leaves) {
    for (int m = 0; m < arf_modes_per_class; ++m) {
      const ArfMode& g = model.grasp_mode(l.node, e.garment_class, m);
      const ArfMode& p = model.pose_mode(l.node, e.garment_class, m);
      const bool moved = l.relative_viewpoint != 0;
      const std::optional<Eigen::Vector3f> seen =
          g.weight > 0 ? point_in_view(g.value, views[l.relative_viewpoint], camera) : std::nullopt;
      if (seen) grasp.push_back({moved ? to_start(*seen, l.relative_viewpoint, false) : *seen, g.weight});
      if (p.weight > 0) pose.push_back({moved ? to_start(p.value, l.relative_viewpoint, true) : p.value, p.weight});
    }
  }
  e.grasp = hough(grasp, false);
  e.pose = hough(pose, true);
  return e;
}

// Views cached by relative viewpoint, captured on first use.
class SeenViews {
 public:
  SeenViews(const ArfViewSource& source, int viewpoints)
      : source_(source), views_(static_cast<std::size_t>(viewpoints)) {}
  void see(int v) {
    if (views_[v].image.empty()) {
      views_[v] = source_(v);
      ++count_;
    }
  }
  const std::vector<arf::ViewInput>& all() const { return views_; }
  int count() const { return count_; }

 private:
  const ArfViewSource& source_;
  std::vector<arf::ViewInput> views_;
  int count_ = 0;
};

const ArfFrameChange& no_frame_change() {
  static const ArfFrameChange identity = [](const Eigen::Vector3f& v, int, bool) { return v; };
  return identity;
}

}  // namespace

ArfEstimate infer_active(const ArfModel& model, const arf::ValidForest& forest, const ArfViewSource& source,
                         const CameraIntrinsics& camera, const ExecutionContext& ctx) {
  const int viewpoints = forest.viewpoints();
  const int n_leaf = forest.trees() / 2;  // N_leaf: half the trees (§IV-C)
  SeenViews seen(source, viewpoints);
  seen.see(0);
  std::vector<std::int32_t> reached;
  while (true) {
    reached = arf::traverse_views(forest, seen.all(), ctx);
    std::vector<int> votes(static_cast<std::size_t>(viewpoints), 0);
    int leaves = 0;
    for (std::int32_t node : reached) {
      const arf::Node& n = forest.forest().nodes[node];
      if (n.is_leaf())
        ++leaves;
      else
        ++votes[n.viewpoint];  // an action-selection node's viewpoint decision d
    }
    const auto most = std::max_element(votes.begin(), votes.end());
    if (leaves > n_leaf || *most == 0) break;
    seen.see(static_cast<int>(most - votes.begin()));
  }
  // Every view's leaves are in the start frame already: the trees regress g(v0) and p(v0).
  std::vector<ReachedLeaf> leaves;
  for (std::int32_t node : reached) {
    if (forest.forest().nodes[node].is_leaf()) leaves.push_back({node, 0});
  }
  ArfEstimate e = estimate(model, leaves, no_frame_change(), seen.all(), camera);
  e.views = seen.count();
  return e;
}

ArfEstimate infer_single_view(const ArfModel& model, const arf::ValidForest& forest, const ArfViewSource& source,
                              const CameraIntrinsics& camera, const ExecutionContext& ctx) {
  return infer_random_views(model, forest, source, camera, no_frame_change(), 0, 0, ctx);
}

ArfEstimate infer_random_views(const ArfModel& model, const arf::ValidForest& forest, const ArfViewSource& source,
                               const CameraIntrinsics& camera, const ArfFrameChange& to_start, int extra_views,
                               std::uint64_t seed, const ExecutionContext& ctx) {
  const int viewpoints = forest.viewpoints();
  require(extra_views >= 0 && extra_views < viewpoints, ErrorCode::invalid_argument,
          std::to_string(extra_views) + " extra views of " + std::to_string(viewpoints) + " viewpoints");
  std::vector<int> order(static_cast<std::size_t>(viewpoints - 1));
  for (int v = 1; v < viewpoints; ++v) order[v - 1] = v;
  std::mt19937_64 random(seed);
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[random() % i]);
  order.resize(static_cast<std::size_t>(extra_views));
  order.insert(order.begin(), 0);
  std::vector<ReachedLeaf> leaves;
  // Each view is read by the single-view forest as if it were a start view: its viewpoint 0 slot.
  std::vector<arf::ViewInput> one(static_cast<std::size_t>(viewpoints)), seen(one.size());
  for (int v : order) {
    one[0] = seen[v] = source(v);
    for (std::int32_t node : arf::traverse_views(forest, one, ctx)) {
      if (forest.forest().nodes[node].is_leaf()) leaves.push_back({node, v});
    }
  }
  ArfEstimate e = estimate(model, leaves, to_start, seen, camera);
  e.views = static_cast<int>(order.size());
  return e;
}

}  // namespace weft::engine
