// The estimated rig against truth in one sensor's frame: for every method and every ordered
// pair of sensors, the error of T_frame_sensor. The reference's initial extrinsic cancels, so
// these errors compare one rig's estimates under different reference rules.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "granary/experiment/experiment_runner.hpp"

namespace granary::experiment {

struct RigError {
  std::string method;
  std::string frame;   // the common frame: a sensor of the rig
  std::string sensor;  // the error is that of the estimated T_frame_sensor
  int pairs = 0;       // registrations composed between the two along the tree
  metrics::PoseError error;
  bool success = false;  // within the experiment's success thresholds
};

// Every method, every frame, every other sensor, in the rig's and the methods' order.
std::vector<RigError> rig_errors(const ExperimentOutcome& outcome);

// report.json's `rig_errors` (docs/report.md).
nlohmann::json rig_errors_json(const std::vector<RigError>& errors);

}  // namespace granary::experiment
