// The report of a truth-free (or truth-scored) evaluation of clouds under given extrinsics:
// `granary evaluate` and `granary register` write it as report.json and report.md.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "granary/metrics/cloud_evaluation.hpp"

namespace granary::experiment {

// report.json / report.md of an evaluation (docs/report.md#granary-evaluate).
nlohmann::json cloud_evaluation_json(const metrics::CloudEvaluation& evaluation,
                                     const metrics::CloudEvaluationSettings& settings);
std::string cloud_evaluation_markdown(const metrics::CloudEvaluation& evaluation, const std::string& extrinsics_file,
                                      const std::string& title);

}  // namespace granary::experiment
