// What an experiment leaves behind: report.json (schema and stable field names in
// docs/report.md), the paper-layout table, the extrinsics YAML files and the simulated clouds.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "granary/experiment/experiment_runner.hpp"
#include "granary/core/extrinsics.hpp"

namespace granary::experiment {

nlohmann::json pose_json(const Eigen::Isometry3d& T);
nlohmann::json report_json(const ExperimentOutcome& outcome);

// Adds the star's `overlaps` (every pair) and `tree` (source -> target edges) to a report.
void add_topology_json(const registration::StarResult& star, nlohmann::json& report);

// The sections of report.json for the metrics that also run on real clouds (docs/report.md);
// a number that could not be computed is null.
nlohmann::json planes_json(const std::vector<metrics::PlaneConsistency>& planes);
nlohmann::json map_quality_json(const metrics::MapQuality& quality);
nlohmann::json map_quality_settings_json(const metrics::MapQualitySettings& settings);
nlohmann::json accuracy_bound_json(const metrics::AccuracyBound& bound);
// |error| over the bound: per axis and for the whole rotation / translation; null if no bound.
nlohmann::json bound_ratio_json(const metrics::PoseError& error, const metrics::AccuracyBound& bound);

// report.md: the paper's two tables, the truth table, the bound, map quality and the top views.
std::string report_markdown(const ExperimentOutcome& outcome);

// Methods as rows; per pair a column group of point-to-plane error, time, rotation and
// translation error (the layout of the paper's result table plus the truth columns).
std::string paper_table(const ExperimentOutcome& outcome);

// Writes report.json, report.md, top_view_{before,after}.png, clouds/<sensor>.pcd,
// extrinsics_gt.yaml, extrinsics_init.yaml and extrinsics_est.yaml (the primary method; with its
// URDF joints and tf2 commands beside it) into
// `dir`, creating it.
void write_outputs(const ExperimentOutcome& outcome, const std::string& dir);

}  // namespace granary::experiment
