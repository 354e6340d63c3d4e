// `weft arf evaluate [...]`: trains an Active Random Forest and a plain Random Forest on hanging garments
// (procedural, or hw_emul's rendered cloth with --data hw_emul), infers on held-out ones and prints (and
// with --out writes its section of) Table I of seed 002 beside the paper's. Fixed seeds give the same
// accuracies on any machine and thread count. `weft arf cache [--dir D]` trains the robot loop's forest
// when its cache file is missing (the build runs it, so runs and tests find it there).
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "weft/core/error.hpp"
#include "weft/harness/arf/arf_evaluation.hpp"
#include "weft/harness/robot/garment_knowledge.hpp"

namespace weft::cli {
namespace {

struct ArfArgs {
  harness::ArfEvaluationOptions options;
  int train_instances = 10;
  int test_instances = 4;
  int viewpoints = 8;
  int size = 64;
  int width = 320;  // hw_emul views: the Kinect's 4:3 at this width
  harness::ArfDataSource data = harness::ArfDataSource::synthetic;
  std::uint64_t seed = 1;
  std::string out;
};

int run_evaluate(ArfArgs& a) {
  harness::ArfEvaluationOptions& o = a.options;
  o.train.instances_per_class = a.train_instances;
  o.test.instances_per_class = a.test_instances;
  o.train.viewpoints = o.test.viewpoints = a.viewpoints;
  o.train.width = o.train.height = o.test.width = o.test.height = a.size;
  o.train.seed = a.seed;
  o.test.seed = a.seed + 1000;  // other garments
  o.arf.seed = a.seed;
  o.data = a.data;
  for (harness::HwEmulArfOptions* h : {&o.hw_emul_train, &o.hw_emul_test}) {
    h->viewpoints = a.viewpoints;
    const double scale = a.width / 640.0;  // Kinect v1 intrinsics scaled to the width
    h->camera = {525 * scale, 525 * scale, (a.width - 1) / 2.0, (a.width * 3 / 4 - 1) / 2.0, a.width, a.width * 3 / 4};
    h->threads = o.arf.threads;
  }
  o.hw_emul_train.instances_per_class = a.train_instances;
  o.hw_emul_test.instances_per_class = a.test_instances;
  o.hw_emul_train.seed = a.seed;
  o.hw_emul_test.seed = a.seed + 1000;  // other garment instances
  const harness::ArfEvaluation e = harness::evaluate_arf(o);
  const std::string table = harness::arf_table1_markdown(e, o);
  std::fputs(table.c_str(), stdout);
  if (!a.out.empty()) {
    std::ostringstream existing;
    if (std::ifstream in(a.out); in) existing << in.rdbuf();
    std::ofstream file(a.out);
    file << harness::with_arf_table1_section(existing.str(), table);
    require(static_cast<bool>(file), ErrorCode::bad_file, a.out + ": cannot write");
  }
  return exit_ok;
}

}  // namespace

Command add_arf_command(CLI::App& weft) {
  auto a = std::make_shared<ArfArgs>();
  CLI::App* app = weft.add_subcommand("arf", "Active Random Forests (seed 002 §IV): training and Table I");
  app->require_subcommand(1);
  CLI::App* evaluate = app->add_subcommand("evaluate", "train ARF and a plain RF, score them on held-out garments");
  evaluate->add_option("--train-instances", a->train_instances, "training garments per class")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  evaluate->add_option("--test-instances", a->test_instances, "held-out garments per class")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  evaluate->add_option("--viewpoints", a->viewpoints, "rotations about the gripper axis")
      ->capture_default_str()
      ->check(CLI::Range(2, 64));
  evaluate->add_option("--data", a->data, "hanging garments: procedural (synthetic) or hw_emul's rendered cloth")
      ->transform(CLI::CheckedTransformer(std::map<std::string, harness::ArfDataSource>{
          {"synthetic", harness::ArfDataSource::synthetic}, {"hw_emul", harness::ArfDataSource::hw_emul}}))
      ->capture_default_str();
  evaluate->add_option("--size", a->size, "synthetic views are SIZE×SIZE pixels")
      ->capture_default_str()
      ->check(CLI::Range(16, 640));
  evaluate->add_option("--width", a->width, "hw_emul views are WIDTH×(3/4 WIDTH) pixels")
      ->capture_default_str()
      ->check(CLI::Range(32, 640));
  evaluate->add_option("--trees", a->options.arf.trees, "trees per forest")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  evaluate->add_option("--depth", a->options.arf.max_depth, "maximum tree depth")
      ->capture_default_str()
      ->check(CLI::Range(1, 30));
  evaluate->add_option("--tests", a->options.arf.tests_per_node, "random tests per node")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  evaluate->add_option("--divergence", a->options.arf.divergence_threshold, "t_Δ")->capture_default_str();
  evaluate->add_option("--seed", a->seed, "seed of the data and the forests")->capture_default_str();
  evaluate->add_option("--threads", a->options.arf.threads, "training threads (0: every core)")
      ->check(CLI::NonNegativeNumber);
  evaluate->add_option("--save-model", a->options.save_model, "write the trained ARF here");
  evaluate->add_option("--out", a->out,
                       "also write the table's section into this file (e.g. bench_results/arf_table1.md)");
  CLI::App* cache = app->add_subcommand("cache", "train the robot loop's forest unless its cache file exists");
  auto dir = std::make_shared<std::string>(harness::default_knowledge_cache());
  auto knowing = std::make_shared<harness::KnowledgeOptions>();
  cache->add_option("--dir", *dir, "the cache folder")->capture_default_str();
  cache->add_option("--train-instances", knowing->instances_per_class, "training garments per forest class")
      ->check(CLI::Range(1, 200))
      ->capture_default_str();
  return {app, [a, cache, dir, knowing] {
            if (!cache->parsed()) return run_evaluate(*a);
            harness::cached_knowledge(*knowing, *dir,
                                      [](const std::string& what) { std::printf("%s\n", what.c_str()); });
            return exit_ok;
          }};
}

}  // namespace weft::cli
