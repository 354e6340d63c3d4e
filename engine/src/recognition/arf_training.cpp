// Active Random Forest training (seed 002 §IV-B); see arf_training.hpp.
#include "weft/engine/recognition/arf_training.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <mutex>
#include <numeric>
#include <random>
#include <thread>

#include "weft/core/error.hpp"
#include "weft/engine/recognition/grasp_in_view.hpp"
#include "weft/reference/arf.hpp"

namespace weft::engine {
namespace {

// A seeded generator whose draws are the same with every standard library (no std:: distributions).
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  int below(int n) { return static_cast<int>(engine_() % static_cast<std::uint64_t>(n)); }
  float uniform(float lo, float hi) { return lo + (hi - lo) * static_cast<float>(unit()); }
  template <class T>
  void shuffle(std::vector<T>& v) {
    for (std::size_t i = v.size(); i > 1; --i)
      std::swap(v[i - 1], v[static_cast<std::size_t>(below(static_cast<int>(i)))]);
  }

 private:
  std::mt19937_64 engine_;
};

enum class Objective { classification, grasp, pose };

struct Data {
  std::span<const ArfGarmentViews> garments;
  std::span<const ArfSample> samples;
  int classes;
  int viewpoints;
  const ArfTrainingParameters& p;

  const ArfGarmentViews& garment(int s) const { return garments[samples[s].garment]; }
  int absolute(int s, int relative) const { return (samples[s].start + relative) % viewpoints; }
  reference::ArfView view(int s, int relative) const {
    const int a = absolute(s, relative);
    return {garment(s).views[a].view(), garment(s).boxes[a]};
  }
  std::vector<Eigen::Vector3f> grasp_in_view;  // per sample: g in its start view (grasp_in_view.hpp)
  const Eigen::Vector3f& target(int s, Objective o) const {
    return o == Objective::pose ? garment(s).pose[samples[s].start] : grasp_in_view[s];
  }
};

std::vector<double> class_counts(const Data& d, const std::vector<int>& set) {
  std::vector<double> counts(static_cast<std::size_t>(d.classes), 0.0);
  for (int s : set) counts[d.garment(s).garment_class] += 1;
  return counts;
}

double entropy_bits(const std::vector<double>& counts, double total) {
  double h = 0;
  for (double c : counts) {
    if (c > 0) h -= c / total * std::log2(c / total);
  }
  return h;
}

// Mean and covariance of a target, regularized so ln|Λ| stays finite on a few samples.
struct Gaussian {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
};
constexpr double covariance_floor = 1e-6;

Gaussian gaussian(const Data& d, const std::vector<int>& set, Objective o) {
  Gaussian g;
  if (set.empty()) return g;
  for (int s : set) g.mean += d.target(s, o).cast<double>();
  g.mean /= static_cast<double>(set.size());
  g.covariance = Eigen::Matrix3d::Identity() * covariance_floor;
  for (int s : set) {
    const Eigen::Vector3d e = d.target(s, o).cast<double>() - g.mean;
    g.covariance += e * e.transpose() / static_cast<double>(set.size());
  }
  return g;
}

// Running sums for Q_reg over one side of a split: ln|Λ| from Σq and Σqqᵀ.
struct Moments {
  double n = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  void add(const Eigen::Vector3d& q) {
    n += 1;
    sum += q;
    outer += q * q.transpose();
  }
  double log_det() const {
    const Eigen::Vector3d mean = sum / n;
    const Eigen::Matrix3d cov = outer / n - mean * mean.transpose() + Eigen::Matrix3d::Identity() * covariance_floor;
    return std::log(std::max(cov.determinant(), 1e-300));
  }
};

// Eq. (3) (higher is better: minus the children's population-weighted entropy) or eq. (4), for the split
// of `set` by response > threshold.
double quality(const Data& d, const std::vector<int>& set, const std::vector<float>& response, float threshold,
               Objective o) {
  const double total = static_cast<double>(set.size());
  if (o == Objective::classification) {
    std::vector<double> left(static_cast<std::size_t>(d.classes), 0.0), right = left;
    double nl = 0, nr = 0;
    for (std::size_t i = 0; i < set.size(); ++i) {
      const int c = d.garment(set[i]).garment_class;
      if (response[i] > threshold)
        right[c] += 1, nr += 1;
      else
        left[c] += 1, nl += 1;
    }
    if (nl == 0 || nr == 0) return -std::numeric_limits<double>::infinity();
    return -(nl / total * entropy_bits(left, nl) + nr / total * entropy_bits(right, nr));
  }
  Moments left, right;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const Eigen::Vector3d q = d.target(set[i], o).cast<double>();
    (response[i] > threshold ? right : left).add(q);
  }
  if (left.n < 2 || right.n < 2) return -std::numeric_limits<double>::infinity();
  return -(left.n / total * left.log_det() + right.n / total * right.log_det());
}

// Eqs. (5)–(7): P(v) = W(v)·B(v) over relative viewpoints, W decaying beyond the furthest seen one.
std::vector<double> viewpoint_distribution(const Data& d, const std::vector<int>& set,
                                           const std::vector<std::uint8_t>& seen) {
  const int v_count = d.viewpoints;
  std::vector<double> p(static_cast<std::size_t>(v_count), 1.0);
  if (d.p.uniform_viewpoints) return p;
  int v_max = 0;
  for (int v = 0; v < v_count; ++v) {
    if (seen[v]) v_max = v;
  }
  double visible_total = 0;
  std::vector<double> b(static_cast<std::size_t>(v_count), 0.0);
  for (int v = 0; v < v_count; ++v) {
    for (int s : set) b[v] += d.garment(s).grasp_visible[d.absolute(s, v)];
    visible_total += b[v];
  }
  for (int v = 0; v < v_count; ++v) {
    const double w = v <= v_max ? d.p.rho : d.p.rho * std::exp(-static_cast<double>(v - v_max) / v_count);
    p[v] = visible_total > 0 ? w * b[v] / visible_total : w;
  }
  return p;
}

int draw(Random& random, const std::vector<double>& weights) {
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  double x = random.unit() * total;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if ((x -= weights[i]) < 0) return static_cast<int>(i);
  }
  return static_cast<int>(weights.size()) - 1;
}

arf::Node random_test(Random& random, const Data& d, const std::vector<double>& viewpoint_weights) {
  arf::Node n{};
  n.test = static_cast<std::uint8_t>(random.below(arf::pixel_test_count));
  // f3 is the paper's curvature test; f1 and f2 read depth, or curvature a quarter of the time.
  const bool curvature = n.test == static_cast<std::uint8_t>(arf::PixelTest::one_pixel) || random.unit() < 0.25;
  n.channel = static_cast<std::uint8_t>(curvature ? arf::Channel::curvature : arf::Channel::depth);
  n.viewpoint = static_cast<std::uint8_t>(draw(random, viewpoint_weights));
  for (float& u : n.u) u = random.uniform(-d.p.offset_reach, 1.0f + d.p.offset_reach);
  return n;
}

struct Split {
  arf::Node node{};
  double score = -std::numeric_limits<double>::infinity();
};

Split best_split(Random& random, const Data& d, const std::vector<int>& set,
                 const std::vector<double>& viewpoint_weights, Objective o) {
  Split best;
  std::vector<float> response(set.size());
  for (int t = 0; t < d.p.tests_per_node; ++t) {
    arf::Node n = random_test(random, d, viewpoint_weights);
    for (std::size_t i = 0; i < set.size(); ++i) response[i] = reference::arf_view_test(n, d.view(set[i], n.viewpoint));
    for (int k = 0; k < d.p.thresholds_per_test; ++k) {
      n.threshold = response[static_cast<std::size_t>(random.below(static_cast<int>(set.size())))];
      const double q = quality(d, set, response, n.threshold, o);
      if (q > best.score) best = {n, q};
    }
  }
  return best;
}

void partition(const Data& d, const arf::Node& n, const std::vector<int>& set, std::vector<int>& left,
               std::vector<int>& right) {
  for (int s : set) (reference::arf_view_test(n, d.view(s, n.viewpoint)) > n.threshold ? right : left).push_back(s);
}

// Jeffrey divergence between two Gaussians: ½ tr(Σ1⁻¹Σ2 + Σ2⁻¹Σ1 − 2I) + ½ Δμᵀ(Σ1⁻¹ + Σ2⁻¹)Δμ.
double gaussian_jeffrey_divergence(const Gaussian& a, const Gaussian& b) {
  const Eigen::Matrix3d ia = a.covariance.inverse(), ib = b.covariance.inverse();
  const Eigen::Vector3d dm = a.mean - b.mean;
  return 0.5 * (ia * b.covariance + ib * a.covariance - 2 * Eigen::Matrix3d::Identity()).trace() +
         0.5 * dm.dot((ia + ib) * dm);
}

// Δ of the best split: the mean over its children of the divergence between the training and the
// validation samples' posteriors (class histograms, or Gaussians of the regressed target).
double split_divergence(const Data& d, const arf::Node& n, const std::vector<int>& train,
                        const std::vector<int>& validation, Objective o) {
  std::vector<int> tl, tr, vl, vr;
  partition(d, n, train, tl, tr);
  partition(d, n, validation, vl, vr);
  const auto one = [&](const std::vector<int>& t, const std::vector<int>& v) {
    if (o == Objective::classification) return engine::jeffrey_divergence(class_counts(d, t), class_counts(d, v));
    if (t.size() < 2 || v.size() < 2) return 0.0;
    return gaussian_jeffrey_divergence(gaussian(d, t, o), gaussian(d, v, o));
  };
  return 0.5 * (one(tl, vl) + one(tr, vr));
}

// A node under construction: its test and children (indices into the build list), or leaf statistics.
struct BuildNode {
  arf::Node node{};
  int left = -1;
  int right = -1;
  std::vector<int> samples;  // kept for leaves only
};

// The first two modes of a class's targets: 2-means from the two mutually furthest of a few candidates.
std::array<ArfMode, 2> two_modes(const Data& d, const std::vector<int>& set, Objective o, float class_weight) {
  std::array<ArfMode, 2> modes{};
  if (set.empty()) return modes;
  std::array<Eigen::Vector3f, 2> centre{d.target(set.front(), o), d.target(set.front(), o)};
  float far = -1;
  for (int s : set) {
    const float dist = (d.target(s, o) - centre[0]).squaredNorm();
    if (dist > far) far = dist, centre[1] = d.target(s, o);
  }
  std::array<int, 2> count{};
  for (int iteration = 0; iteration < 8; ++iteration) {
    std::array<Eigen::Vector3f, 2> sum{Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()};
    count = {0, 0};
    for (int s : set) {
      const Eigen::Vector3f& q = d.target(s, o);
      const int k = (q - centre[0]).squaredNorm() <= (q - centre[1]).squaredNorm() ? 0 : 1;
      sum[k] += q;
      ++count[k];
    }
    for (int k = 0; k < 2; ++k) {
      if (count[k] > 0) centre[k] = sum[k] / static_cast<float>(count[k]);
    }
  }
  const int major = count[0] >= count[1] ? 0 : 1;  // the first mode is the larger
  for (int m = 0; m < 2; ++m) {
    const int k = m == 0 ? major : 1 - major;
    Eigen::Vector3f value = centre[k];
    if (o == Objective::pose && value.norm() > 0) value.normalize();
    modes[m] = {value,
                count[k] > 0 ? class_weight * static_cast<float>(count[k]) / static_cast<float>(set.size()) : 0.0f};
  }
  return modes;
}

class TreeBuilder {
 public:
  TreeBuilder(const Data& d, std::uint64_t seed) : d_(d), random_(seed) {}

  int grow(std::vector<int> set, std::vector<std::uint8_t> seen, int depth) {
    const int id = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    const std::vector<double> counts = class_counts(d_, set);
    const double purest = *std::max_element(counts.begin(), counts.end());
    if (static_cast<int>(set.size()) < 2 * d_.p.min_samples || depth >= d_.p.max_depth ||
        (purest == static_cast<double>(set.size()) && set.size() < 4u * d_.p.min_samples)) {
      return leaf(id, std::move(set));
    }
    // Training and validation halves (§IV-B); tests are scored on the training half only.
    std::vector<int> shuffled = set;
    random_.shuffle(shuffled);
    const std::vector<int> train(shuffled.begin(), shuffled.begin() + static_cast<std::ptrdiff_t>(shuffled.size() / 2));
    const std::vector<int> validation(shuffled.begin() + static_cast<std::ptrdiff_t>(shuffled.size() / 2),
                                      shuffled.end());
    const std::vector<double> train_counts = class_counts(d_, train);
    const double train_purest =
        *std::max_element(train_counts.begin(), train_counts.end()) / static_cast<double>(train.size());
    const Objective o = train_purest <= d_.p.class_purity ? Objective::classification
                        : random_.unit() < 0.5            ? Objective::grasp
                                                          : Objective::pose;  // eq. (2)
    std::vector<double> seen_weights(seen.begin(), seen.end());
    Split best = best_split(random_, d_, train, seen_weights, o);
    if (!std::isfinite(best.score)) return leaf(id, std::move(set));
    const bool unseen_left = std::find(seen.begin(), seen.end(), 0) != seen.end();
    if (unseen_left && split_divergence(d_, best.node, train, validation, o) > d_.p.divergence_threshold) {
      // An action-selection node: tests over every viewpoint, drawn from P(v), scored on all of S^j.
      const Split active = best_split(random_, d_, set, viewpoint_distribution(d_, set, seen), o);
      if (std::isfinite(active.score)) best = active;
    }
    std::vector<int> left, right;
    partition(d_, best.node, set, left, right);
    if (left.empty() || right.empty()) return leaf(id, std::move(set));
    seen[best.node.viewpoint] = 1;
    nodes_[id].node = best.node;
    const int l = grow(std::move(left), seen, depth + 1);
    const int r = grow(std::move(right), seen, depth + 1);
    nodes_[id].left = l;
    nodes_[id].right = r;
    return id;
  }

  std::vector<BuildNode>& nodes() { return nodes_; }

 private:
  int leaf(int id, std::vector<int> set) {
    nodes_[id].node.left = -1;
    nodes_[id].samples = std::move(set);
    return id;
  }

  const Data& d_;
  Random random_;
  std::vector<BuildNode> nodes_;
};

// Appends one built tree to the model in breadth-first order, with its leaves' statistics.
void append_tree(const Data& d, std::vector<BuildNode>& built, ArfModel& model) {
  std::vector<int> order{0};
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (built[order[i]].left >= 0) order.insert(order.end(), {built[order[i]].left, built[order[i]].right});
  }
  const std::size_t first = model.forest.nodes.size();
  std::vector<std::int32_t> position(built.size());
  for (std::size_t i = 0; i < order.size(); ++i) position[order[i]] = static_cast<std::int32_t>(first + i);
  const std::size_t cells = static_cast<std::size_t>(d.classes);
  for (int b : order) {
    arf::Node n = built[b].node;
    n.left = built[b].left >= 0 ? position[built[b].left] : -1;
    model.forest.nodes.push_back(n);
    const std::vector<int>& set = built[b].samples;
    std::vector<float> p(cells, 0.0f);
    std::vector<ArfMode> g(cells * arf_modes_per_class), pose(cells * arf_modes_per_class);
    if (n.is_leaf() && !set.empty()) {
      for (int c = 0; c < d.classes; ++c) {
        std::vector<int> of_class;
        for (int s : set) {
          if (d.garment(s).garment_class == c) of_class.push_back(s);
        }
        p[c] = static_cast<float>(of_class.size()) / static_cast<float>(set.size());
        const auto gm = two_modes(d, of_class, Objective::grasp, p[c]);
        const auto pm = two_modes(d, of_class, Objective::pose, p[c]);
        std::copy(gm.begin(), gm.end(), g.begin() + static_cast<std::ptrdiff_t>(c * arf_modes_per_class));
        std::copy(pm.begin(), pm.end(), pose.begin() + static_cast<std::ptrdiff_t>(c * arf_modes_per_class));
      }
    }
    model.class_probability.insert(model.class_probability.end(), p.begin(), p.end());
    model.grasp_modes.insert(model.grasp_modes.end(), g.begin(), g.end());
    model.pose_modes.insert(model.pose_modes.end(), pose.begin(), pose.end());
  }
  model.forest.tree_first.push_back(static_cast<std::int32_t>(model.forest.nodes.size()));
}

void validate_data(std::span<const ArfGarmentViews> garments, std::span<const ArfSample> samples, int classes) {
  require(!garments.empty() && !samples.empty() && classes >= 1, ErrorCode::invalid_argument,
          "ARF training needs garments, samples and classes");
  const std::size_t v = garments.front().views.size();
  require(v >= 1 && v <= 256, ErrorCode::invalid_argument, "ARF training needs 1 to 256 viewpoints");
  for (const ArfGarmentViews& g : garments) {
    require(g.views.size() == v && g.boxes.size() == v && g.grasp.size() == v && g.pose.size() == v &&
                g.grasp_visible.size() == v,
            ErrorCode::invalid_argument, "every ARF training garment needs the same viewpoints and targets");
    validate(g.camera);
    for (const Eigen::Vector3f& point : g.grasp) {
      require(point.allFinite() && point.z() > 0, ErrorCode::invalid_argument,
              "ARF training grasp points must lie in front of the camera");
    }
    require(g.garment_class >= 0 && g.garment_class < classes, ErrorCode::invalid_argument,
            "ARF garment class " + std::to_string(g.garment_class) + " outside 0.." + std::to_string(classes - 1));
    for (const Image<float>& view : g.views) {
      require(view.planes() == arf::channel_count && !view.empty(), ErrorCode::invalid_argument,
              "ARF training views need two planes (depth, curvature)");
    }
  }
  for (const ArfSample& s : samples) {
    require(s.garment >= 0 && s.garment < static_cast<int>(garments.size()) && s.start >= 0 &&
                s.start < static_cast<int>(v),
            ErrorCode::invalid_argument, "ARF sample outside the garments or viewpoints");
  }
}

}  // namespace

double jeffrey_divergence(std::span<const double> p_counts, std::span<const double> q_counts) {
  const double p_total = std::accumulate(p_counts.begin(), p_counts.end(), 0.0) + static_cast<double>(p_counts.size());
  const double q_total = std::accumulate(q_counts.begin(), q_counts.end(), 0.0) + static_cast<double>(q_counts.size());
  double divergence = 0;
  for (std::size_t c = 0; c < p_counts.size(); ++c) {
    const double p = (p_counts[c] + 1) / p_total, q = (q_counts[c] + 1) / q_total;
    divergence += (p - q) * std::log(p / q);
  }
  return divergence;
}

ArfModel train_arf(std::span<const ArfGarmentViews> garments, std::span<const ArfSample> samples, int classes,
                   const ArfTrainingParameters& parameters, const std::function<void(int)>& tree_done) {
  validate_data(garments, samples, classes);
  require(parameters.trees >= 1 && parameters.max_depth >= 0 && parameters.min_samples >= 1 &&
              parameters.tests_per_node >= 1 && parameters.thresholds_per_test >= 1,
          ErrorCode::invalid_argument, "ARF training parameters out of range");
  const int viewpoints = static_cast<int>(garments.front().views.size());
  Data d{garments, samples, classes, viewpoints, parameters, {}};
  for (const ArfSample& s : samples) {
    const ArfGarmentViews& g = garments[s.garment];
    d.grasp_in_view.push_back(grasp_in_view(g.grasp[s.start], {g.views[s.start].view(), g.boxes[s.start]}, g.camera));
  }
  std::vector<std::vector<BuildNode>> trees(static_cast<std::size_t>(parameters.trees));
  std::vector<int> all(samples.size());
  std::iota(all.begin(), all.end(), 0);
  std::vector<std::uint8_t> first_view(static_cast<std::size_t>(viewpoints), 0);
  first_view[0] = 1;  // V_seen = {v0} at the root
  std::mutex progress;
  int done = 0;
  const int threads =
      parameters.threads > 0 ? parameters.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads) if (threads > 1)
  for (int t = 0; t < parameters.trees; ++t) {
    TreeBuilder builder(d, parameters.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(t));
    builder.grow(all, first_view, 0);
    trees[t] = std::move(builder.nodes());
    std::lock_guard lock(progress);
    if (tree_done) tree_done(++done);
  }
  ArfModel model;
  model.classes = classes;
  model.forest.viewpoints = viewpoints;
  model.forest.tree_first.push_back(0);
  for (std::vector<BuildNode>& tree : trees) append_tree(d, tree, model);
  validate(model);
  return model;
}

}  // namespace weft::engine
