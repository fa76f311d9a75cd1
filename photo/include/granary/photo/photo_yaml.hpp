// An imagery-network experiment file (docs/photo.md, "Experiment file"): a preset and the fields
// that change it. Unknown keys and values out of range are ConfigErrors naming file and field.
#pragma once

#include <functional>
#include <string>

#include "granary/photo/photo_experiment.hpp"

namespace granary::photo {

// Reads the rig of a LiDAR experiment file (reference.rig). The photo layer sits below the
// experiment layer, so the commands that read photo files hand it in
// (experiment::rig_of_experiment_file); without one, a file naming a rig is refused.
using RigLoader = std::function<sim::Rig(const std::string& experiment_path)>;

// Files the experiment names (reference.extrinsics, reference.rig, a scene file) are relative
// to BASE_DIR: by default the directory of SOURCE_NAME, which is then the experiment file's path.
PhotoExperiment photo_experiment_from_yaml(const std::string& yaml_text, const std::string& source_name,
                                           const RigLoader& load_rig = {});
PhotoExperiment photo_experiment_from_yaml(const std::string& yaml_text, const std::string& source_name,
                                           const std::string& base_dir, const RigLoader& load_rig = {});
PhotoExperiment load_photo_experiment(const std::string& path, const RigLoader& load_rig = {});

}  // namespace granary::photo
