#include "granary/studies/photo_summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "granary/core/number_text.hpp"
#include "granary/studies/sweep_summary.hpp"

namespace granary::studies {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Samples {
  std::vector<double> coarse_px, fine_px, check_m, eop_m, eop_deg;
  double check_sq = 0.0, predicted_sq = 0.0, converged = 0.0;
  double precision_min = 1.0, recall_min = 1.0;
  std::size_t trials = 0;
};

double rms_ratio(const Samples& s) { return s.predicted_sq > 0.0 ? std::sqrt(s.check_sq / s.predicted_sq) : kNaN; }

struct Column {
  const char* name;
  double PhotoCellSummary::*field;
  int precision;
};

const Column kColumns[] = {
    {"converged_rate", &PhotoCellSummary::converged_rate, 2},
    {"coarse_total_rmse_px_median", &PhotoCellSummary::coarse_total_rmse_px_median, 2},
    {"fine_total_rmse_px_median", &PhotoCellSummary::fine_total_rmse_px_median, 3},
    {"fine_total_rmse_px_max", &PhotoCellSummary::fine_total_rmse_px_max, 3},
    {"check_rmse_median_m", &PhotoCellSummary::check_rmse_median_m, 5},
    {"check_ratio_pooled", &PhotoCellSummary::check_ratio_pooled, 3},
    {"eop_position_median_m", &PhotoCellSummary::eop_position_median_m, 5},
    {"eop_attitude_median_deg", &PhotoCellSummary::eop_attitude_median_deg, 4},
    {"gross_precision_min", &PhotoCellSummary::gross_precision_min, 3},
    {"gross_recall_min", &PhotoCellSummary::gross_recall_min, 3},
};

}  // namespace

double photo_report_number(const nlohmann::json& report, const std::string& dotted_path) {
  const nlohmann::json* j = &report;
  std::stringstream s(dotted_path);
  for (std::string key; std::getline(s, key, '.');) {
    if (!j->is_object() || !j->contains(key)) return kNaN;
    j = &(*j)[key];
  }
  if (j->is_boolean()) return j->get<bool>() ? 1.0 : 0.0;
  return j->is_number() ? j->get<double>() : kNaN;
}

bool is_photo_store(const ResultsStore& store) { return store.meta("kind") == "photo"; }

std::vector<PhotoCellSummary> photo_summary(const ResultsStore& store) {
  if (!is_photo_store(store)) return {};
  std::map<int, std::string> params;
  for (const auto& t : store.trials()) params[t.cell] = t.params;
  std::map<int, Samples> cells;
  for (const auto& [cell, report] : store.reports()) {
    Samples& s = cells[cell];
    ++s.trials;
    s.coarse_px.push_back(photo_report_number(report, "coarse.total_xyz_px.rmse"));
    s.fine_px.push_back(photo_report_number(report, "fine.total_xyz_px.rmse"));
    s.check_m.push_back(photo_report_number(report, "fine.check_rmse_m"));
    s.eop_m.push_back(photo_report_number(report, "fine.eop_error.position_rmse_m"));
    s.eop_deg.push_back(photo_report_number(report, "fine.eop_error.attitude_rmse_deg"));
    s.check_sq += std::pow(photo_report_number(report, "fine.check_rmse_m"), 2);
    s.predicted_sq += std::pow(photo_report_number(report, "fine.check_predicted_rmse_m"), 2);
    s.converged += photo_report_number(report, "fine.converged");
    // A trial without injected (or without removed) gross points has no defined rate: it does
    // not lower the minimum.
    if (photo_report_number(report, "gross_errors.removed") > 0)
      s.precision_min = std::min(s.precision_min, photo_report_number(report, "gross_errors.precision"));
    if (photo_report_number(report, "gross_errors.injected") > 0)
      s.recall_min = std::min(s.recall_min, photo_report_number(report, "gross_errors.recall"));
  }
  std::vector<PhotoCellSummary> rows;
  for (const auto& [cell, s] : cells) {
    PhotoCellSummary r;
    r.cell = cell;
    r.params = params[cell];
    r.trials = s.trials;
    r.converged_rate = s.converged / static_cast<double>(s.trials);
    r.coarse_total_rmse_px_median = quantile(s.coarse_px, 0.5);
    r.fine_total_rmse_px_median = quantile(s.fine_px, 0.5);
    r.fine_total_rmse_px_max = quantile(s.fine_px, 1.0);
    r.check_rmse_median_m = quantile(s.check_m, 0.5);
    r.check_ratio_pooled = rms_ratio(s);
    r.eop_position_median_m = quantile(s.eop_m, 0.5);
    r.eop_attitude_median_deg = quantile(s.eop_deg, 0.5);
    r.gross_precision_min = s.precision_min;
    r.gross_recall_min = s.recall_min;
    rows.push_back(r);
  }
  return rows;
}

double photo_metric(const PhotoCellSummary& row, const std::string& metric, bool& known) {
  for (const Column& c : kColumns) {
    if (metric == c.name) {
      known = true;
      return row.*c.field;
    }
  }
  known = false;
  return kNaN;
}

std::string photo_summary_csv(const std::vector<PhotoCellSummary>& rows) {
  std::ostringstream out;
  out << "cell,params,trials";
  for (const Column& c : kColumns) out << "," << c.name;
  out << "\n";
  for (const auto& r : rows) {
    std::string params = r.params;
    std::replace(params.begin(), params.end(), '"', '\'');
    out << r.cell << ",\"" << params << "\"," << r.trials;
    for (const Column& c : kColumns) out << "," << core::fixed_text(r.*c.field, c.precision + 2);
    out << "\n";
  }
  return out.str();
}

std::string photo_summary_markdown(const std::string& name, const std::vector<PhotoCellSummary>& rows) {
  std::ostringstream out;
  out << "# Photo study '" << name << "'\n\n"
      << "Per cell, over its seeds: the share converged; the check points' total error in ground samples "
         "(the paper's tables' figure: coarse and fine RMSE, median; fine maximum); the check points' 3D RMSE "
         "against truth (median) and pooled over the seeds against the network covariance's prediction; the "
         "fine cameras' errors against truth (median RMSE); the lowest gross-error precision and recall.\n\n"
      << "| cell | params | trials | converged | coarse px | fine px | fine px max | check mm | check / covariance "
         "| EOP mm | EOP deg | precision min | recall min |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto n = [](double v, int p) { return core::fixed_text(v, p); };
  for (const auto& r : rows) {
    out << "| " << r.cell << " | `" << r.params << "` | " << r.trials << " | " << n(r.converged_rate, 2) << " | "
        << n(r.coarse_total_rmse_px_median, 2) << " | " << n(r.fine_total_rmse_px_median, 2) << " | "
        << n(r.fine_total_rmse_px_max, 2) << " | " << n(1000.0 * r.check_rmse_median_m, 2) << " | "
        << n(r.check_ratio_pooled, 2) << " | " << n(1000.0 * r.eop_position_median_m, 1) << " | "
        << n(r.eop_attitude_median_deg, 3) << " | " << n(r.gross_precision_min, 2) << " | "
        << n(r.gross_recall_min, 2) << " |\n";
  }
  return out.str();
}

std::string photo_summary_table(const std::string& name, const std::vector<PhotoCellSummary>& rows) {
  std::ostringstream out;
  out << "photo study '" << name << "': " << rows.size() << " cells\n";
  out << "cell  trials  conv  fine_px  check_mm  check/cov  eop_mm  eop_deg  prec_min  recall_min  params\n";
  const auto n = [](double v, int p) { return core::fixed_text(v, p); };
  for (const auto& r : rows) {
    out << r.cell << "  " << r.trials << "  " << n(r.converged_rate, 2) << "  " << n(r.fine_total_rmse_px_median, 3)
        << "  " << n(1000.0 * r.check_rmse_median_m, 2) << "  " << n(r.check_ratio_pooled, 2) << "  "
        << n(1000.0 * r.eop_position_median_m, 1) << "  " << n(r.eop_attitude_median_deg, 3) << "  "
        << n(r.gross_precision_min, 2) << "  " << n(r.gross_recall_min, 2) << "  " << r.params << "\n";
  }
  return out.str();
}

}  // namespace granary::studies
