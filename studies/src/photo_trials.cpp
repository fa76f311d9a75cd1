#include "photo_trials.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "granary/core/config_error.hpp"
#include "granary/experiment/experiment.hpp"
#include "granary/photo/photo_yaml.hpp"

namespace granary::studies {

std::string read_photo_text(core::MapReader& r, const std::string& base_dir, std::string* photo_base_dir) {
  const std::string photo = r.text("photo", "close-range");
  *photo_base_dir = base_dir;
  if (photo == "close-range" || photo == "uav") return "preset: " + photo + "\n";
  const std::filesystem::path path = std::filesystem::path(base_dir) / photo;
  if (!std::ifstream(path)) r.fail("photo", "expected close-range, uav or a readable photo experiment file, got '" + photo + "'");
  *photo_base_dir = path.parent_path().string();
  return core::read_text_file(path.string(), "photo experiment file");
}

// The seed goes into the file before it is read, so that every setting derived from it follows,
// as for `granary photo` on a file with that seed.
photo::PhotoExperiment photo_trial(YAML::Node doc, std::uint64_t seed, const std::string& cell_source,
                                   const std::string& photo_base_dir) {
  doc["seed"] = seed;
  YAML::Emitter e;
  e << doc;
  try {
    return photo::photo_experiment_from_yaml(e.c_str(), cell_source, photo_base_dir, experiment::rig_of_experiment_file);
  } catch (const core::ConfigError& error) {
    throw core::ConfigError(error.file, 0, error.field, error.message);
  }
}

}  // namespace granary::studies
