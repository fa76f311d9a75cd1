// granary photo: simulate an imagery network in a warehouse scene, register it to a reference
// cloud (the paper's fine registration) and score it against truth: report.json, report.md and
// two pictures: the residuals on one image and the network over the scene (docs/photo.md).
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "command.hpp"
#include "granary/core/atomic_file.hpp"
#include "granary/experiment/experiment.hpp"
#include "granary/photo/network_image.hpp"
#include "granary/photo/photo_report.hpp"
#include "granary/photo/photo_yaml.hpp"
#include "granary/photo/residual_image.hpp"
#include "granary/scenes/scene_spec.hpp"
#include "granary/scenes/scene_yaml.hpp"

namespace granary::apps {
namespace {

struct PhotoOptions {
  std::string experiment;  // empty: the built-in close-range preset
  std::string out = "photo-out";
  std::optional<std::uint64_t> seed;
};

int photo_run(const PhotoOptions& options) {
  photo::PhotoExperiment e = options.experiment.empty() ? photo::photo_experiment(photo::NetworkPreset::kCloseRange)
                                                        : photo::load_photo_experiment(options.experiment,
                                                                                       experiment::rig_of_experiment_file);
  if (options.seed) {
    const photo::CoarseSettings coarse = e.coarse;
    e.network.seed = *options.seed;
    photo::derive_settings(&e);
    e.coarse.datum_position_sigma_m = coarse.datum_position_sigma_m;
    e.coarse.datum_attitude_sigma_deg = coarse.datum_attitude_sigma_deg;
    e.coarse.position_sigma_m = coarse.position_sigma_m;
    e.coarse.attitude_sigma_deg = coarse.attitude_sigma_deg;
  }
  core::require_writable_directory(options.out, "--out");
  std::cerr << "granary: photo " << photo::to_string(e.network.preset) << " in " << e.scene << ", seed "
            << e.network.seed << "\n";
  const scenes::Scene scene = scenes::build_scene(scenes::scene_spec_from_argument(e.scene));
  const photo::PhotoOutcome outcome = photo::run_photo(e, scene);
  photo::PhotoReport report = photo::make_report(outcome);
  report.pictures = {"residuals.png", "network.png"};

  std::filesystem::create_directories(options.out);
  core::OutputFiles files(options.out);
  core::write_file_atomically(files.path("report.json"), photo::report_json(report));
  const std::string markdown = photo::report_markdown(report);
  core::write_file_atomically(files.path("report.md"), markdown);
  const core::RgbImage residuals = photo::residual_image(outcome);
  core::write_file_atomically(files.path("residuals.png"),
                              [&](const std::string& temp) { core::write_png(temp, residuals); });
  const core::RgbImage network = photo::network_image(outcome, scene);
  core::write_file_atomically(files.path("network.png"),
                              [&](const std::string& temp) { core::write_png(temp, network); });
  files.commit();
  std::cout << markdown << "wrote " << options.out << "/report.json, report.md, residuals.png, network.png\n";
  return kExitOk;
}

}  // namespace

Command add_photo_command(CLI::App& app) {
  auto options = std::make_shared<PhotoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "photo", "simulate an imagery network, register it to a reference cloud, score it against truth");
  cmd->add_option("experiment", options->experiment, "photo experiment YAML (default: the close-range preset)");
  cmd->add_option("--out", options->out, "output directory (default photo-out)");
  cmd->add_option("--seed", options->seed, "override the experiment's seed");
  return {cmd, [options] { return photo_run(*options); }};
}

}  // namespace granary::apps
