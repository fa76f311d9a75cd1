// granary evaluate: score given clouds under given extrinsics, truth-free (and against truth when
// --truth is given); writes report.json, report.md and top_view.png.

#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cloud_argument.hpp"
#include "command.hpp"
#include "granary/core/atomic_file.hpp"
#include "granary/core/cloud_file.hpp"
#include "granary/core/config_error.hpp"
#include "granary/experiment/cloud_registration.hpp"
#include "granary/experiment/cloud_report.hpp"
#include "granary/experiment/report.hpp"
#include "granary/experiment/top_view.hpp"
#include "granary/metrics/cloud_evaluation.hpp"

namespace granary::apps {
namespace {

struct EvaluateOptions {
  std::vector<std::string> clouds;  // NAME=FILE.pcd
  std::string extrinsics;
  std::string reference;
  std::string truth;
  std::string out = "granary-eval";
};

std::map<std::string, Eigen::Isometry3d> extrinsics_map(const std::string& path) {
  std::map<std::string, Eigen::Isometry3d> out;
  for (const auto& e : core::read_extrinsics_yaml(path).sensors) out[e.sensor] = e.T_base_sensor;
  return out;
}

int evaluate(const EvaluateOptions& o) {
  namespace fs = std::filesystem;
  std::vector<metrics::NamedCloud> clouds;
  for (const auto& arg : o.clouds) {
    const experiment::CloudInput input = parse_cloud_argument(arg);
    for (const auto& c : clouds) {
      if (c.name == input.name) {
        throw core::ConfigError("--cloud", 0, "", "expected each sensor name once, got '" + input.name + "' twice");
      }
    }
    clouds.push_back({input.name, core::load_cloud(input.path)});
  }
  const auto est = extrinsics_map(o.extrinsics);
  const std::string reference = o.reference.empty() ? clouds.front().name : o.reference;
  bool reference_found = false;
  for (const auto& c : clouds) {
    reference_found |= c.name == reference;
    if (!est.count(c.name))
      throw core::ConfigError(o.extrinsics, 0, "sensors." + c.name, "expected an entry for cloud '" + c.name + "'");
  }
  if (!reference_found)
    throw core::ConfigError("--reference", 0, "", "expected the name of a --cloud, got '" + reference + "'");
  std::map<std::string, Eigen::Isometry3d> gt;
  if (!o.truth.empty()) {
    gt = extrinsics_map(o.truth);
    for (const auto& c : clouds) {
      if (!gt.count(c.name))
        throw core::ConfigError(o.truth, 0, "sensors." + c.name, "expected an entry for cloud '" + c.name + "'");
    }
  }

  core::require_writable_directory(o.out, "--out");
  const metrics::CloudEvaluationSettings settings;
  std::cerr << "granary: evaluating " << clouds.size() << " clouds against '" << reference << "'\n";
  const metrics::CloudEvaluation e =
      metrics::evaluate_clouds(clouds, est, reference, o.truth.empty() ? nullptr : &gt, settings);
  nlohmann::json j = experiment::cloud_evaluation_json(e, settings);
  j["extrinsics_file"] = o.extrinsics;
  j["truth_file"] = o.truth;
  j["clouds"] = nlohmann::json::array();
  for (std::size_t i = 0; i < clouds.size(); ++i) {
    j["clouds"].push_back({{"name", clouds[i].name},
                           {"file", o.clouds[i].substr(o.clouds[i].find('=') + 1)},
                           {"points", clouds[i].cloud->size()}});
  }
  fs::create_directories(o.out);
  // The completion marker goes first and comes back last: an evaluation that fails leaves none.
  fs::remove(fs::path(o.out) / "report.json");
  core::OutputFiles files(o.out);
  const std::string md = experiment::cloud_evaluation_markdown(e, o.extrinsics, "granary evaluate");
  core::write_file_atomically(files.path("report.md"), md);
  experiment::write_top_view_png(files.path("top_view.png"), *e.merged, e.merged_sensor_index);
  j["complete"] = true;
  core::write_file_atomically(files.path("report.json"), j.dump(2) + "\n");
  files.commit();
  std::cout << md << "\nwrote " << o.out << "/report.json, " << o.out << "/report.md, " << o.out << "/top_view.png\n";
  return kExitOk;
}

}  // namespace

Command add_evaluate_command(CLI::App& app) {
  auto options = std::make_shared<EvaluateOptions>();
  CLI::App* cmd =
      app.add_subcommand("evaluate", "score clouds under given extrinsics (truth-free; against truth with --truth)");
  cmd->add_option("--cloud", options->clouds, "NAME=FILE.pcd, one per sensor (x y z in the sensor's frame)")
      ->required();
  cmd->add_option("--extrinsics", options->extrinsics, "T_base_sensor per sensor (the extrinsics YAML of granary)")
      ->required();
  cmd->add_option("--reference", options->reference,
                  "the sensor the others are scored against (default: the first --cloud)");
  cmd->add_option("--truth", options->truth, "true T_base_sensor per sensor: adds the pose errors");
  cmd->add_option("--out", options->out, "output directory")->capture_default_str();
  return {cmd, [options] { return evaluate(*options); }};
}

}  // namespace granary::apps
