// The named scenes every regression run can ask for by name (`weft scene NAME`).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "weft/hw_emul/scene.hpp"

namespace weft::hw_emul {

struct NamedScene {
  std::string name;
  std::string description;
};

std::vector<NamedScene> named_scenes();

// Builds a named scene; the seed varies the garments, their placement and their crumpling. Throws
// weft::Error for an unknown name.
Scene make_named_scene(const std::string& name, std::uint64_t seed);

}  // namespace weft::hw_emul
