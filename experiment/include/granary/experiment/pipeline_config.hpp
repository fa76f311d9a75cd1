// The registration pipeline as a user configures it for real clouds (`granary register
// --config`): the fields of an experiment's `pipeline:` block, at the top level of the file.
#pragma once

#include <string>

#include "granary/registration/pipeline.hpp"

namespace granary::experiment {

struct PipelineConfig {
  registration::PipelineSettings settings;
  registration::Method primary_method = registration::Method::kGicp;  // -> extrinsics_est.yaml
  std::string source = "<defaults>";                                  // the file it was read from
};

// The paper's parameters, reference by overlap, automatic overlap cropping.
PipelineConfig default_pipeline_config();

// Throws ConfigError naming `source_name`, the field and what was expected. Sensor names are
// checked later, against the clouds given.
PipelineConfig parse_pipeline_config(const std::string& yaml_text, const std::string& source_name);
PipelineConfig load_pipeline_config(const std::string& path);

}  // namespace granary::experiment
