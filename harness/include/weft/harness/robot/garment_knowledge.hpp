// What the robot loop knows about garments before it runs (engine::GarmentKnowledge's storage): a forest
// trained on procedural hanging garments, its class names and the spread-out templates of each type.
#pragma once

#include <cstdint>

#include "weft/engine/tasks/robot_loop.hpp"

namespace weft::harness {

struct TrainedKnowledge {
  engine::ArfModel model;
  arf::ValidForest forest;
  std::vector<std::string> names;
  std::map<std::string, engine::Contour2> templates;
  engine::GarmentKnowledge view() const { return {&model, &forest, names, templates}; }
};

// A small forest (20 trees, with action-selection nodes so the loop asks for views) trained on
// `training_seed`'s procedural garments, and templates from `template_seed`'s hw_emul garments.
TrainedKnowledge train_knowledge(std::uint64_t training_seed, std::uint64_t template_seed);

}  // namespace weft::harness
