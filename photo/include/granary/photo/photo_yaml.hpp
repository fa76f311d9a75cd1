// An imagery-network experiment file (docs/photo.md, "Experiment file"): a preset and the fields
// that change it. Unknown keys and values out of range are ConfigErrors naming file and field.
#pragma once

#include <string>

#include "granary/photo/photo_experiment.hpp"

namespace granary::photo {

// Files the experiment names (reference.extrinsics) are relative to BASE_DIR: by default the
// directory of SOURCE_NAME, which is then the experiment file's path.
PhotoExperiment photo_experiment_from_yaml(const std::string& yaml_text, const std::string& source_name);
PhotoExperiment photo_experiment_from_yaml(const std::string& yaml_text, const std::string& source_name,
                                           const std::string& base_dir);
PhotoExperiment load_photo_experiment(const std::string& path);

}  // namespace granary::photo
