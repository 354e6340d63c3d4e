// What the robot loop knows about garments before it runs (engine::GarmentKnowledge's storage): a forest
// trained on hw_emul's hanging garments seen the way the loop sees them, its class names and the spread-out
// templates of each type.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "weft/engine/tasks/robot_loop.hpp"

namespace weft::harness {

struct TrainedForest {
  engine::ArfModel model;
  arf::ValidForest forest;
  std::vector<std::string> names;  // per class
};

struct TrainedKnowledge {
  TrainedForest lowest_point;  // held by a lowest point: the type and the first desired point (Fig. 1b–c)
  TrainedForest second_point;  // held by the first desired point: the second (Fig. 1c–d)
  std::map<std::string, engine::Contour2> templates;
  engine::GarmentKnowledge view() const;
};

struct KnowledgeOptions {
  // Fixed seeds of the training and template garments, disjoint from every pile and trial episode (those
  // draw their garments from their own seeds through other mixes).
  std::uint64_t training_seed = 0x7472'6169'6e00ull;
  std::uint64_t template_seed = 0x6461'7461'6200ull;
  // Garments per forest class (Table I on them: bench_results/arf_table1.md, hw_emul section). 24 take
  // about 10 minutes (the lowest point's forest) and 3 (the second point's) on 2 cores.
  int instances_per_class = 24;
  int threads = 0;  // 0: every core; the knowledge does not depend on it
};

// Two ARFs (100 trees each, with action-selection nodes so the loop asks for views) trained on hw_emul's
// garments hanging at the workcell's viewing point and seen by its view camera (hw_emul_hanging_garments),
// and spread-out templates of hw_emul garments.
TrainedKnowledge train_knowledge(const KnowledgeOptions& options = {});

// The forest is cached in a file named after what it was trained from. Bump knowledge_data_version with
// any change to the training views (hw_emul_hanging_garments, the workcell, the cloth) or to training, so
// that no run uses a forest trained on views the loop no longer sees.
inline constexpr int knowledge_data_version = 6;
// The cache file of one forest: `second_point` false for the lowest point's forest, true for the other.
std::string knowledge_cache_path(const KnowledgeOptions& options, const std::string& cache_dir, bool second_point);
// $WEFT_CACHE, or the cache/ folder beside the running executable's folder (build/<preset>/cache).
std::string default_knowledge_cache();

// The cached forests when their files exist, else freshly trained ones, written there first (atomically, so
// runs that train at once do not read each other's half-written files); `say` hears which, and how long
// training took. Throws weft::Error(bad_file) for a cache file that cannot be read or written.
TrainedKnowledge cached_knowledge(const KnowledgeOptions& options, const std::string& cache_dir,
                                  const std::function<void(const std::string&)>& say = {});

}  // namespace weft::harness
