// Table I of seed 002 on weft's data: train ARF and a plain forest, infer on held-out garments, score.
#include "weft/harness/arf_evaluation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "weft/engine/arf_inference.hpp"
#include "weft/harness/progress.hpp"

namespace weft::harness {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

engine::ArfModel train(const ArfDataset& data, const engine::ArfTrainingParameters& p, const std::string& what,
                       bool progress) {
  std::unique_ptr<Progress> line;
  if (progress) line = std::make_unique<Progress>("training " + what, static_cast<std::size_t>(p.trees));
  return engine::train_arf(data.garments, data.samples, data.classes, p, [&](int done) {
    if (line) line->update(static_cast<std::size_t>(done), "tree " + std::to_string(done));
  });
}

struct Tally {
  int correct_class = 0, correct_grasp = 0, correct_pose = 0, views = 0, samples = 0;
  double seconds = 0;

  void add(const engine::ArfEstimate& e, const engine::ArfGarmentViews& g, int start, double s) {
    ++samples;
    views += e.views;
    seconds += s;
    correct_class += e.garment_class == g.garment_class ? 1 : 0;
    correct_grasp += (e.grasp - g.grasp[start]).norm() <= grasp_tolerance_m ? 1 : 0;
    const double cosine = std::clamp(static_cast<double>(e.pose.dot(g.pose[start])), -1.0, 1.0);
    correct_pose += std::acos(cosine) * 180.0 / 3.14159265358979 <= pose_tolerance_deg ? 1 : 0;
  }
  ArfMethodScore score(std::string name) const {
    const double n = std::max(1, samples);
    return {std::move(name), correct_class / n, correct_grasp / n, correct_pose / n, views / n,
            1e3 * seconds / std::max(1, views)};
  }
};

template <class Infer>
ArfMethodScore run_method(const std::string& name, const ArfDataset& test, Infer infer) {
  Tally tally;
  for (const engine::ArfSample& s : test.samples) {
    const engine::ArfGarmentViews& g = test.garments[s.garment];
    const engine::ArfViewSource source = [&](int k) {
      const int a = (s.start + k) % test.viewpoints;
      return arf::ViewInput{g.views[a].view(), g.boxes[a]};
    };
    const Clock::time_point start = Clock::now();
    const engine::ArfEstimate e = infer(source);
    tally.add(e, g, s.start, seconds_since(start));
  }
  return tally.score(name);
}

}  // namespace

ArfEvaluation evaluate_arf(const ArfEvaluationOptions& options) {
  const ArfDataset train_data = synthetic_hanging_garments(options.train);
  const ArfDataset test_data = synthetic_hanging_garments(options.test);
  require(train_data.viewpoints == test_data.viewpoints, ErrorCode::invalid_argument,
          "training and test data need the same viewpoints");
  ArfEvaluation out;
  out.train_samples = static_cast<int>(train_data.samples.size());
  out.test_samples = static_cast<int>(test_data.samples.size());

  const Clock::time_point start = Clock::now();
  const engine::ArfModel arf_model = train(train_data, options.arf, "ARF", options.progress);
  out.train_seconds = seconds_since(start);
  engine::ArfTrainingParameters plain = options.arf;
  plain.divergence_threshold = std::numeric_limits<double>::infinity();
  const engine::ArfModel rf_model = train(train_data, plain, "plain RF", options.progress);
  if (!options.save_model.empty()) engine::save(arf_model, options.save_model);

  const arf::ValidForest arf_forest(arf_model.forest), rf_forest(rf_model.forest);
  ExecutionContext ctx = ExecutionContext::from_environment();
  ctx.threads = 1;  // one view is a few thousand node steps
  const ArfMethodScore active = run_method("ARF", test_data, [&](const engine::ArfViewSource& source) {
    return engine::infer_active(arf_model, arf_forest, source, ctx);
  });
  out.methods.push_back(run_method("Single RF", test_data, [&](const engine::ArfViewSource& source) {
    return engine::infer_single_view(rf_model, rf_forest, source, ctx);
  }));
  // The random strategy gets as many views as ARF used on average.
  const int extra = std::clamp(static_cast<int>(std::lround(active.mean_views)) - 1, 0, test_data.viewpoints - 1);
  std::uint64_t seed = options.test.seed;
  const engine::ArfFrameChange to_start = [&](const Eigen::Vector3f& v, int k, bool direction) {
    return to_start_frame(test_data, v, k, direction);
  };
  out.methods.push_back(run_method("Random RF", test_data, [&](const engine::ArfViewSource& source) {
    return engine::infer_random_views(rf_model, rf_forest, source, to_start, extra, seed++, ctx);
  }));
  out.methods.push_back(active);
  return out;
}

std::string arf_table1_markdown(const ArfEvaluation& e, const ArfEvaluationOptions& o) {
  std::ostringstream md;
  char line[256];
  md << "# Active Random Forests: Table I of seed 002 on weft's hanging-garment data\n\n"
     << "Written by `weft arf evaluate` (harness/arf/arf_evaluation.cpp). Accuracies in percent on held-out\n"
     << "garments; grasp point correct within " << grasp_tolerance_m * 100 << " cm, pose within " << pose_tolerance_deg
     << "° (§VII-B).\n\n"
     << "| method | class. | grasp | pose | mean views | ms per view |\n|---|---|---|---|---|---|\n";
  for (const ArfMethodScore& m : e.methods) {
    std::snprintf(line, sizeof(line), "| weft %s | %.0f | %.0f | %.0f | %.2f | %.3f |\n", m.name.c_str(),
                  100 * m.classification, 100 * m.grasp, 100 * m.pose, m.mean_views, m.mean_view_ms);
    md << line;
  }
  md << "| paper Single RF | 90 | 95 | 49 | 1 | — |\n"
     << "| paper Random RF | 92 | 93 | 52 | — | — |\n"
     << "| paper ARF | 98 | 94 | 71 | ≈ 5 | 30–40 |\n\n";
  std::snprintf(line, sizeof(line),
                "Data: procedural hanging garments (harness/arf_dataset.hpp), 7 classes (type/lowest point), %d "
                "viewpoints, %dx%d depth views; %d training samples (%d instances per class, seed %llu), %d test "
                "samples (%d instances per class, seed %llu).\n",
                o.train.viewpoints, o.train.width, o.train.height, e.train_samples, o.train.instances_per_class,
                static_cast<unsigned long long>(o.train.seed), e.test_samples, o.test.instances_per_class,
                static_cast<unsigned long long>(o.test.seed));
  md << line;
  std::snprintf(line, sizeof(line),
                "Forests: %d trees, depth ≤ %d, %d tests × %d thresholds a node, t_c = %.2f, t_Δ = %.2f (the plain "
                "RF: t_Δ = ∞), seed %llu; ARF trained in %.1f s.\n",
                o.arf.trees, o.arf.max_depth, o.arf.tests_per_node, o.arf.thresholds_per_test, o.arf.class_purity,
                o.arf.divergence_threshold, static_cast<unsigned long long>(o.arf.seed), e.train_seconds);
  md << line;
  return md.str();
}

}  // namespace weft::harness
