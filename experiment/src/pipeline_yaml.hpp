// Internal: the `pipeline:` block of an experiment, also the whole of a `granary register
// --config` file.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "granary/core/config_reader.hpp"
#include "granary/registration/pipeline.hpp"

namespace granary::experiment::detail {

// Reads every field of the block into `settings` and `primary` (fields absent keep their value).
void read_pipeline(core::MapReader& r, registration::PipelineSettings& settings, registration::Method& primary);

// The first name in `reference` or `crop_boxes` that is none of `names` (each a `kind`:
// "sensor" of an experiment's rig, "cloud" of `granary register`): the field and what was
// expected. Nothing when every name is known.
struct UnknownName {
  std::string field;
  std::string expected;
};
std::optional<UnknownName> unknown_sensor_name(const registration::PipelineSettings& settings,
                                               const std::vector<std::string>& names, const std::string& kind);

// The names in reference and crop_boxes must be sensors of the rig.
void check_pipeline_sensors(core::MapReader& r, const registration::PipelineSettings& settings,
                            const std::vector<std::string>& sensor_names);

}  // namespace granary::experiment::detail
