// The robot loop's garment knowledge (garment_knowledge.hpp).
#include "weft/harness/robot/garment_knowledge.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "weft/core/error.hpp"
#include "weft/harness/arf/arf_hw_emul_dataset.hpp"
#include "weft/harness/robot/spread_templates.hpp"

namespace weft::harness {

namespace {

engine::ArfModel train_forest(const KnowledgeOptions& options, bool second_point) {
  HwEmulArfOptions data;
  data.instances_per_class = options.instances_per_class;
  data.seed = options.training_seed + (second_point ? 1 : 0);
  data.threads = options.threads;
  data.second_point = second_point;
  const ArfDataset garments = hw_emul_hanging_garments(data);
  engine::ArfTrainingParameters p;
  p.seed = data.seed;
  p.threads = options.threads;
  return engine::train_arf(garments.garments, garments.samples, garments.classes, p);
}

TrainedForest forest_of(engine::ArfModel model, bool second_point) {
  arf::ValidForest forest(model.forest);
  HwEmulArfOptions which;
  which.second_point = second_point;
  std::vector<std::string> names;
  for (const HwEmulArfClass& c : hw_emul_classes(which)) names.push_back(c.name);
  return {std::move(model), std::move(forest), std::move(names)};
}

void validate(const KnowledgeOptions& options) {
  require(options.instances_per_class >= 1 && options.threads >= 0, ErrorCode::invalid_argument,
          "garment knowledge: needs at least one training garment per class and a thread count ≥ 0");
}

// One forest from its cache file, or trained and written there.
TrainedForest cached_forest(const KnowledgeOptions& options, const std::string& cache_dir, bool second_point,
                            const std::function<void(const std::string&)>& tell) {
  const std::string path = knowledge_cache_path(options, cache_dir, second_point);
  if (std::filesystem::exists(path)) {
    tell("forest: " + path);
    return forest_of(engine::load_arf_model(path), second_point);
  }
  tell("forest: training on " + std::to_string(options.instances_per_class) +
       " hw_emul garments per class (cached for later runs at " + path + ")");
  const auto start = std::chrono::steady_clock::now();
  engine::ArfModel model = train_forest(options, second_point);
  std::error_code error;
  std::filesystem::create_directories(cache_dir, error);
  require(!error, ErrorCode::bad_file, cache_dir + ": cannot create the forest cache (" + error.message() + ")");
  const std::string partial = path + ".partial-" + std::to_string(::getpid());
  engine::save(model, partial);
  std::filesystem::rename(partial, path, error);
  require(!error, ErrorCode::bad_file, path + ": cannot write the cached forest (" + error.message() + ")");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  char took[64];
  std::snprintf(took, sizeof took, "forest: trained in %.0f s", seconds);
  tell(took);
  return forest_of(std::move(model), second_point);
}

}  // namespace

engine::GarmentKnowledge TrainedKnowledge::view() const {
  return {&lowest_point.model,  &lowest_point.forest, lowest_point.names, &second_point.model,
          &second_point.forest, second_point.names,   templates};
}

TrainedKnowledge train_knowledge(const KnowledgeOptions& options) {
  validate(options);
  return {forest_of(train_forest(options, false), false), forest_of(train_forest(options, true), true),
          spread_templates(arf_class_names(), options.template_seed)};
}

std::string knowledge_cache_path(const KnowledgeOptions& options, const std::string& cache_dir, bool second_point) {
  char name[96];
  std::snprintf(name, sizeof name, "loop-%s-v%d-%016llx-%d.arf", second_point ? "second-point" : "forest",
                knowledge_data_version, static_cast<unsigned long long>(options.training_seed),
                options.instances_per_class);
  return (std::filesystem::path(cache_dir) / name).string();
}

std::string default_knowledge_cache() {
  if (const char* dir = std::getenv("WEFT_CACHE"); dir != nullptr && *dir != '\0') return dir;
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return ((error ? std::filesystem::current_path() : exe.parent_path().parent_path()) / "cache").string();
}

TrainedKnowledge cached_knowledge(const KnowledgeOptions& options, const std::string& cache_dir,
                                  const std::function<void(const std::string&)>& say) {
  validate(options);
  const auto tell = [&](const std::string& what) {
    if (say) say(what);
  };
  return {cached_forest(options, cache_dir, false, tell), cached_forest(options, cache_dir, true, tell),
          spread_templates(arf_class_names(), options.template_seed)};
}

}  // namespace weft::harness
