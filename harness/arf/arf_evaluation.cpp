// Table I of seed 002 on weft's data: train ARF and a plain forest, infer on held-out garments, score.
#include "weft/harness/arf/arf_evaluation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <sstream>

#include "weft/engine/recognition/arf_inference.hpp"
#include "weft/harness/common/progress.hpp"

namespace weft::harness {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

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
    correct_pose += std::acos(cosine) * 180.0 / std::numbers::pi <= pose_tolerance_deg ? 1 : 0;
  }
  ArfMethodScore score(std::string name) const {
    const double n = std::max(1, samples);
    return {std::move(name),  correct_class / n, correct_grasp / n,
            correct_pose / n, views / n,         1e3 * seconds / std::max(1, views)};
  }
};

struct MethodRun {
  Tally all;
  std::vector<Tally> per_class;
};

template <class Infer>
MethodRun run_method(const ArfDataset& test, Infer infer) {
  MethodRun run;
  run.per_class.resize(static_cast<std::size_t>(test.classes));
  for (const engine::ArfSample& s : test.samples) {
    const engine::ArfGarmentViews& g = test.garments[s.garment];
    const engine::ArfViewSource source = [&](int k) {
      const int a = (s.start + k) % test.viewpoints;
      return arf::ViewInput{g.views[a].view(), g.boxes[a]};
    };
    const Clock::time_point start = Clock::now();
    const engine::ArfEstimate e = infer(source, g.camera);
    const double seconds = seconds_since(start);
    run.all.add(e, g, s.start, seconds);
    run.per_class[static_cast<std::size_t>(g.garment_class)].add(e, g, s.start, seconds);
  }
  return run;
}

double grasp_visible_share(const ArfDataset& data) {
  int seen = 0;
  for (const engine::ArfSample& s : data.samples) seen += data.garments[s.garment].grasp_visible[s.start];
  return static_cast<double>(seen) / std::max<std::size_t>(1, data.samples.size());
}

}  // namespace

ArfDataset arf_dataset(const ArfEvaluationOptions& options, bool test) {
  if (options.data == ArfDataSource::hw_emul)
    return hw_emul_hanging_garments(test ? options.hw_emul_test : options.hw_emul_train);
  return synthetic_hanging_garments(test ? options.test : options.train);
}

ArfEvaluation evaluate_arf(const ArfEvaluationOptions& options) {
  const Clock::time_point data_start = Clock::now();
  const ArfDataset train_data = arf_dataset(options, false);
  const ArfDataset test_data = arf_dataset(options, true);
  const double data_seconds = seconds_since(data_start);
  ArfEvaluation out = evaluate_arf(train_data, test_data, options);
  out.data_seconds = data_seconds;
  return out;
}

ArfEvaluation evaluate_arf(const ArfDataset& train_data, const ArfDataset& test_data,
                           const ArfEvaluationOptions& options) {
  require(train_data.viewpoints == test_data.viewpoints, ErrorCode::invalid_argument,
          "training and test data need the same viewpoints");
  ArfEvaluation out;
  out.train_samples = static_cast<int>(train_data.samples.size());
  out.test_samples = static_cast<int>(test_data.samples.size());
  out.grasp_visible = grasp_visible_share(test_data);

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
  const MethodRun active_run =
      run_method(test_data, [&](const engine::ArfViewSource& source, const CameraIntrinsics& camera) {
        return engine::infer_active(arf_model, arf_forest, source, camera, ctx);
      });
  const ArfMethodScore active = active_run.all.score("ARF");
  const std::vector<std::string> names = arf_class_names();
  for (std::size_t c = 0; c < active_run.per_class.size(); ++c)
    out.arf_per_class.push_back(active_run.per_class[c].score(names.at(c)));
  out.methods.push_back(run_method(test_data, [&](const engine::ArfViewSource& source, const CameraIntrinsics& camera) {
                          return engine::infer_single_view(rf_model, rf_forest, source, camera, ctx);
                        }).all.score("Single RF"));
  // The random strategy gets as many views as ARF used on average.
  const int extra = std::clamp(static_cast<int>(std::lround(active.mean_views)) - 1, 0, test_data.viewpoints - 1);
  std::uint64_t seed = options.data == ArfDataSource::hw_emul ? options.hw_emul_test.seed : options.test.seed;
  const engine::ArfFrameChange to_start = [&](const Eigen::Vector3f& v, int k, bool direction) {
    return to_start_frame(test_data, v, k, direction);
  };
  out.methods.push_back(run_method(test_data, [&](const engine::ArfViewSource& source, const CameraIntrinsics& camera) {
                          return engine::infer_random_views(rf_model, rf_forest, source, camera, to_start, extra,
                                                            seed++, ctx);
                        }).all.score("Random RF"));
  out.methods.push_back(active);
  return out;
}

namespace {

constexpr const char* table1_title = "# Active Random Forests: Table I of seed 002 on weft's hanging-garment data\n";

std::string data_line(const ArfEvaluation& e, const ArfEvaluationOptions& o) {
  char line[1024];
  if (o.data == ArfDataSource::hw_emul) {
    const HwEmulArfOptions& t = o.hw_emul_train;
    std::snprintf(line, sizeof(line),
                  "Data: hw_emul's garments (harness/arf/arf_hw_emul_dataset.cpp) held by each lowest point of Fig. "
                  "3c, brought there as the robot loop brings them, each in a workcell of its own with the XPBD "
                  "cloth (vertex spacing %.0f mm; start bumps %.0f mm where hung in the air instead), cut out by "
                  "engine::hanging_view and rendered by the "
                  "Embree Kinect model at %dx%d (fx %.2f) from %d turns of the gripper, the camera level at the "
                  "robot base %.2f m away; 7 classes; %d training samples (%d garments per class, seed %llu), %d "
                  "test samples (%d other garments per class, seed %llu); desired grasp point visible in %.0f %% "
                  "of the test start views; data made in %.1f s.\n",
                  1000 * t.vertex_spacing_m, 1000 * t.crumple_m, t.camera.width, t.camera.height, t.camera.fx,
                  t.viewpoints, (t.gripper - t.camera_eye).head<2>().norm(), e.train_samples, t.instances_per_class,
                  static_cast<unsigned long long>(t.seed), e.test_samples, o.hw_emul_test.instances_per_class,
                  static_cast<unsigned long long>(o.hw_emul_test.seed), 100 * e.grasp_visible, e.data_seconds);
  } else {
    std::snprintf(line, sizeof(line),
                  "Data: procedural hanging garments (harness/arf_dataset.hpp), 7 classes (type/lowest point), %d "
                  "viewpoints, %dx%d depth views; %d training samples (%d instances per class, seed %llu), %d test "
                  "samples (%d instances per class, seed %llu).\n",
                  o.train.viewpoints, o.train.width, o.train.height, e.train_samples, o.train.instances_per_class,
                  static_cast<unsigned long long>(o.train.seed), e.test_samples, o.test.instances_per_class,
                  static_cast<unsigned long long>(o.test.seed));
  }
  return line;
}

}  // namespace

std::string arf_table1_markdown(const ArfEvaluation& e, const ArfEvaluationOptions& o) {
  std::ostringstream md;
  char line[512];
  md << (o.data == ArfDataSource::hw_emul ? "## hw_emul data: rendered hanging garments\n\n"
                                          : "## Synthetic data: procedural hanging garments\n\n")
     << "| method | class. | grasp | pose | mean views | ms per view |\n|---|---|---|---|---|---|\n";
  for (const ArfMethodScore& m : e.methods) {
    std::snprintf(line, sizeof(line), "| weft %s | %.0f | %.0f | %.0f | %.2f | %.3f |\n", m.name.c_str(),
                  100 * m.classification, 100 * m.grasp, 100 * m.pose, m.mean_views, m.mean_view_ms);
    md << line;
  }
  md << "| paper Single RF | 90 | 95 | 49 | 1 | — |\n"
     << "| paper Random RF | 92 | 93 | 52 | — | — |\n"
     << "| paper ARF | 98 | 94 | 71 | ≈ 5 | 30–40 |\n\n"
     << "ARF per class (the paper's Fig. 14 reports these per garment type):\n\n"
     << "| class | class. | grasp | pose | mean views |\n|---|---|---|---|---|\n";
  for (const ArfMethodScore& m : e.arf_per_class) {
    std::snprintf(line, sizeof(line), "| %s | %.0f | %.0f | %.0f | %.2f |\n", m.name.c_str(), 100 * m.classification,
                  100 * m.grasp, 100 * m.pose, m.mean_views);
    md << line;
  }
  md << "\n" << data_line(e, o);
  std::snprintf(line, sizeof(line),
                "Forests: %d trees, depth ≤ %d, %d tests × %d thresholds a node, t_c = %.2f, t_Δ = %.2f (the plain "
                "RF: t_Δ = ∞), seed %llu; ARF trained in %.1f s.\n",
                o.arf.trees, o.arf.max_depth, o.arf.tests_per_node, o.arf.thresholds_per_test, o.arf.class_purity,
                o.arf.divergence_threshold, static_cast<unsigned long long>(o.arf.seed), e.train_seconds);
  md << line;
  return md.str();
}

std::string with_arf_table1_section(const std::string& existing, const std::string& section) {
  const std::string heading = section.substr(0, section.find('\n') + 1);
  const std::size_t first = existing.find("\n## ");
  if (existing.rfind(table1_title, 0) != 0 || first == std::string::npos) {
    // A new file, or one written before the sections: start over with the title and the criteria.
    std::ostringstream intro;
    intro
        << table1_title
        << "\nEach section is written by `weft arf evaluate --data <source> --out` (harness/arf/arf_evaluation.cpp),\n"
        << "which keeps the others. Accuracies in percent on held-out garments; grasp point correct within "
        << grasp_tolerance_m * 100 << " cm,\npose within " << pose_tolerance_deg
        << "° (§VII-B). ms per view: one view's traversal and voting, one thread, on the machine that wrote it.\n";
    return intro.str() + "\n" + section;
  }
  // Sections start at "## "; keep every one but this section's.
  std::string out = existing.substr(0, first + 1);
  bool replaced = false;
  for (std::size_t at = first + 1; at < existing.size();) {
    std::size_t next = existing.find("\n## ", at);
    next = next == std::string::npos ? existing.size() : next + 1;
    const std::string part = existing.substr(at, next - at);
    const bool same = part.rfind(heading, 0) == 0;
    out += same ? section + (next < existing.size() ? "\n" : "") : part;
    replaced |= same;
    at = next;
  }
  if (!replaced) out += (out.back() == '\n' ? "\n" : "\n\n") + section;
  return out;
}

}  // namespace weft::harness
