// granary register: the pipeline on a user's own scans, without truth.
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cloud_argument.hpp"
#include "command.hpp"
#include "granary/core/atomic_file.hpp"
#include "granary/core/config_error.hpp"
#include "granary/core/motion.hpp"
#include "granary/core/pose.hpp"
#include "granary/core/progress.hpp"
#include "granary/experiment/cloud_registration.hpp"
#include "granary/core/extrinsics.hpp"
#include "granary/experiment/pipeline_config.hpp"
#include "thread_option.hpp"

namespace granary::apps {
namespace {

struct RegisterOptions {
  std::vector<std::string> clouds;  // NAME=FILE
  std::string init;
  std::string config;
  std::string base_frame = core::kDefaultBaseFrame;
  bool base_frame_given = false;
  std::string out = "granary-register";
  std::vector<double> velocity_mps;  // empty: not moving
  double yaw_rate_deg_s = 0.0;
  int threads = 0;
  bool quiet = false;
};

int run(const RegisterOptions& options) {
  const auto thread_limit = limit_threads(options.threads);
  if (options.base_frame.empty()) throw core::ConfigError("--base-frame", 0, "", "expected a frame name");
  std::vector<experiment::CloudInput> clouds;
  for (const auto& arg : options.clouds) clouds.push_back(parse_cloud_argument(arg));
  const core::Extrinsics initial = options.init.empty() ? experiment::identity_start(clouds, options.base_frame)
                                                              : core::read_extrinsics_yaml(options.init);
  if (options.base_frame_given && initial.base_frame != options.base_frame) {
    throw core::ConfigError("--base-frame", 0, "",
                            "expected no --base-frame, or the base frame of " + options.init + " ('" +
                                initial.base_frame + "'), got '" + options.base_frame + "'");
  }
  const experiment::PipelineConfig config =
      options.config.empty() ? experiment::default_pipeline_config() : experiment::load_pipeline_config(options.config);
  core::BaseMotion motion;
  if (!options.velocity_mps.empty()) {
    if (options.velocity_mps.size() != 3) {
      throw core::ConfigError("--velocity-mps", 0, "", "expected three numbers VX,VY,VZ (m/s, base frame)");
    }
    motion.velocity_mps = Eigen::Vector3d(options.velocity_mps[0], options.velocity_mps[1], options.velocity_mps[2]);
  }
  if (!motion.velocity_mps.allFinite()) throw core::ConfigError("--velocity-mps", 0, "", "expected finite numbers");
  if (!std::isfinite(options.yaw_rate_deg_s))
    throw core::ConfigError("--yaw-rate-deg-s", 0, "", "expected a finite number");
  motion.yaw_rate_radps = core::deg_to_rad(options.yaw_rate_deg_s);
  core::require_writable_directory(options.out, "--out");
  core::TerminalProgress terminal(!options.quiet);
  const experiment::CloudRegistrationOutcome outcome = experiment::register_clouds(
      clouds, initial, options.init.empty() ? "--init" : options.init, config, {}, motion, terminal.callback());
  experiment::write_cloud_outputs(outcome, options.out);
  std::cout << experiment::cloud_table(outcome);
  std::cout << "\nwrote " << options.out << "/extrinsics_est.yaml (+ .urdf, _static_tf.txt), " << options.out
            << "/merged.ply, " << options.out << "/top_view.png, " << options.out << "/report.json\n";
  return kExitOk;
}

}  // namespace

Command add_register_command(CLI::App& app) {
  auto options = std::make_shared<RegisterOptions>();
  CLI::App* cmd = app.add_subcommand(
      "register", "register your own clouds (no truth): estimated extrinsics, URDF, tf2, merged cloud");
  cmd->add_option("--cloud", options->clouds, "a sensor's cloud, NAME=FILE.pcd|ply (at least two)")->required();
  cmd->add_option("--init", options->init,
                  "coarse extrinsics YAML (T_base_sensor per NAME; may be omitted for two roughly aligned clouds)");
  cmd->add_option("--base-frame", options->base_frame,
                  "the robot's frame, parent of every sensor, when no --init names one")
      ->capture_default_str()
      ->each([options](const std::string&) { options->base_frame_given = true; });
  cmd->add_option("--config", options->config, "pipeline YAML (the fields of an experiment's pipeline: block)");
  cmd->add_option("--velocity-mps", options->velocity_mps,
                  "the robot's velocity during the scans, VX,VY,VZ in the base frame: deskew every scan first "
                  "(needs a per-point time field)")
      ->delimiter(',');
  cmd->add_option("--yaw-rate-deg-s", options->yaw_rate_deg_s,
                  "the robot's yaw rate during the scans (deg/s): deskew every scan first");
  cmd->add_option("--out", options->out, "output directory")->capture_default_str();
  cmd->add_flag("--quiet", options->quiet, "no progress line on a terminal's stderr");
  add_threads_option(cmd, options->threads);
  return {cmd, [options] { return run(*options); }};
}

}  // namespace granary::apps
