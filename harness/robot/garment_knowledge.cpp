// The robot loop's garment knowledge (garment_knowledge.hpp).
#include "weft/harness/robot/garment_knowledge.hpp"

#include "weft/harness/arf/arf_dataset.hpp"
#include "weft/harness/robot/spread_templates.hpp"

namespace weft::harness {

TrainedKnowledge train_knowledge(std::uint64_t training_seed, std::uint64_t template_seed) {
  ArfDatasetOptions data;
  data.instances_per_class = 3;
  data.seed = training_seed;
  const ArfDataset garments = synthetic_hanging_garments(data);
  engine::ArfTrainingParameters p;
  p.trees = 20;
  p.tests_per_node = 40;
  p.seed = training_seed;
  engine::ArfModel model = engine::train_arf(garments.garments, garments.samples, garments.classes, p);
  arf::ValidForest forest(model.forest);
  std::vector<std::string> names = arf_class_names();
  std::map<std::string, engine::Contour2> templates = spread_templates(names, template_seed);
  return {std::move(model), std::move(forest), std::move(names), std::move(templates)};
}

}  // namespace weft::harness
