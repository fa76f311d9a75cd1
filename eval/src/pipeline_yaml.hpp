// Internal: the `pipeline:` block of an experiment, also the whole of a `granary register
// --config` file.
#pragma once

#include <string>
#include <vector>

#include "granary/registration/pipeline.hpp"
#include "granary/core/config_reader.hpp"

namespace granary::eval::detail {

// Reads every field of the block into `settings` and `primary` (fields absent keep their value).
void read_pipeline(core::MapReader& r, registration::PipelineSettings& settings, registration::Method& primary);

// The names in reference and crop_boxes must be sensors of the rig.
void check_pipeline_sensors(core::MapReader& r, const registration::PipelineSettings& settings,
                            const std::vector<std::string>& sensor_names);

}  // namespace granary::eval::detail
