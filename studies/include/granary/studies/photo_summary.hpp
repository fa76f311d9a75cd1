// What a photo study found: per cell, over its seeds, the fine registration scored against truth
// (check points against their covariance, camera poses, gross-error removal) beside the paper's
// image-space figure, the fine total RMSE in pixels.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "granary/studies/results_store.hpp"

namespace granary::studies {

struct PhotoCellSummary {
  int cell = 0;
  std::string params;  // JSON of the swept fields
  std::size_t trials = 0;
  double converged_rate = 0.0;
  double coarse_total_rmse_px_median = 0.0;
  double fine_total_rmse_px_median = 0.0, fine_total_rmse_px_max = 0.0;
  double check_rmse_median_m = 0.0;
  // RMS over the seeds of each seed's check-point RMSE over the RMS of its covariance's
  // prediction: one seed's check points share one camera error, so the ratio is pooled.
  double check_ratio_pooled = 0.0;
  double eop_position_median_m = 0.0, eop_attitude_median_deg = 0.0;
  double gross_precision_min = 0.0, gross_recall_min = 0.0;
};

// The number at a dotted path of a photo report ("fine.total_xyz_px.rmse"; a boolean is 0 or 1);
// NaN when the path is missing or does not end at a number.
double photo_report_number(const nlohmann::json& report, const std::string& dotted_path);

// The store's photo trials (meta kind = photo), in cell order; empty for a LiDAR study.
std::vector<PhotoCellSummary> photo_summary(const ResultsStore& store);
bool is_photo_store(const ResultsStore& store);

// A column by name (the CSV header's); `known` false for no such column.
double photo_metric(const PhotoCellSummary& row, const std::string& metric, bool& known);

std::string photo_summary_table(const std::string& name, const std::vector<PhotoCellSummary>& rows);
std::string photo_summary_csv(const std::vector<PhotoCellSummary>& rows);
std::string photo_summary_markdown(const std::string& name, const std::vector<PhotoCellSummary>& rows);

}  // namespace granary::studies
