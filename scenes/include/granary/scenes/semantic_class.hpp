// Semantic classes carried by every scene face and, through the ray caster, by every point.
// The numeric values are written into PCD files (field `label`): do not renumber.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace granary::scenes {

enum class SemanticClass : std::uint16_t {
  kUnknown = 0,
  kGrain = 1,  // the grain surface the robot drives on
  kWall = 2,
  kRoof = 3,
  kColumn = 4,
  kEquipment = 5,  // machinery, ducts, conveyors, pipes, lights
  kStructure = 6,  // trusses, purlins, ladders, walkways
  kOpening = 7,    // doors, vents and the reveals of windows in the walls
};

// Every class, in numeric order.
const std::vector<SemanticClass>& all_semantic_classes();

std::string to_string(SemanticClass semantic);
std::optional<SemanticClass> semantic_class_from_string(const std::string& name);

}  // namespace granary::scenes
