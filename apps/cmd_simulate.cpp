// granary simulate: the clouds of an experiment's rig (binary PCD, each in its sensor's frame)
// with the true and the initial (perturbed) extrinsics, and no registration.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "granary/core/atomic_file.hpp"
#include "granary/core/cloud_file.hpp"
#include "granary/experiment/experiment.hpp"
#include "granary/experiment/report.hpp"
#include "granary/scenes/scene_spec.hpp"
#include "granary/sim/embree_scene.hpp"
#include "granary/sim/lidar_simulator.hpp"
#include "granary/sim/random.hpp"
#include "seed_option.hpp"

namespace granary::apps {
namespace {

struct SimulateOptions {
  std::string experiment;
  std::string out;
  std::optional<std::uint64_t> seed;
};

int simulate(const SimulateOptions& options) {
  namespace fs = std::filesystem;
  experiment::ExperimentConfig config = experiment::load_experiment(options.experiment);
  if (options.seed) config.seed = *options.seed;
  core::require_writable_directory(options.out, "--out");
  std::cout << "granary: simulating '" << config.name << "' (" << config.source << "), seed " << config.seed << "\n"
            << std::flush;

  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> warnings;
  const scenes::Scene scene = scenes::build_scene(config.scene, &warnings);
  for (const auto& w : warnings) std::cerr << "granary: warning: " << w << "\n";
  const std::vector<experiment::SimulatedSensor> sensors = experiment::simulate_sensors(config, scene);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  fs::create_directories(fs::path(options.out) / "clouds");
  core::OutputFiles files(options.out);
  core::Extrinsics gt;
  core::Extrinsics init;
  for (const auto& s : sensors) {
    core::write_scan_pcd(files.path("clouds/" + s.mount.name + ".pcd"), s.scan);
    std::cout << s.mount.name << ": " << s.scan.size() << " points\n";
    gt.sensors.push_back({s.mount.name, s.mount.T_base_sensor});
    init.sensors.push_back({s.mount.name, s.T_base_sensor_init});
  }
  core::write_extrinsics_yaml(files.path("extrinsics_gt.yaml"), gt,
                                    "granary: true T_base_sensor of the simulated rig");
  core::write_extrinsics_yaml(files.path("extrinsics_init.yaml"), init,
                                    "granary: initial T_base_sensor (truth perturbed: the mechanical measurement)");
  files.commit();
  std::cout << "simulated in " << ms << " ms; wrote " << options.out << "/clouds/*.pcd, " << options.out
            << "/extrinsics_{gt,init}.yaml\n";
  return kExitOk;
}

}  // namespace

Command add_simulate_command(CLI::App& app) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* cmd =
      app.add_subcommand("simulate", "simulate an experiment's rig: clouds and extrinsics, no registration");
  cmd->add_option("experiment", options->experiment, "experiment YAML")->required();
  cmd->add_option("--out", options->out, "output directory")->required();
  add_seed_option(cmd, options->seed);
  return {cmd, [options] { return simulate(*options); }};
}

}  // namespace granary::apps
