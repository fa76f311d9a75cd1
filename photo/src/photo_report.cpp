#include "granary/photo/photo_report.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "granary/core/units.hpp"

namespace granary::photo {
namespace {

struct Accumulator {
  double max = 0.0, sum = 0.0, sum2 = 0.0;
  int n = 0;
  void add(double v) {
    max = std::max(max, v);
    sum += v;
    sum2 += v * v;
    ++n;
  }
  ErrorStats stats() const { return n ? ErrorStats{max, sum / n, std::sqrt(sum2 / n)} : ErrorStats{}; }
};

struct CheckSums {
  double error2 = 0.0, predicted2 = 0.0, exact_cameras2 = 0.0;  // 3D, m^2
  int count = 0;
};

// The check points' errors through CAMERAS: total and range in ground samples; the 3D sums of
// squares of the error and of its predicted sigma (COVARIANCE: of the cameras, may be empty).
CheckSums check_errors(const Network& net, const CameraSet& cameras, const CameraCovariance& covariance,
                       ErrorStats* total, ErrorStats* range) {
  Accumulator t, r;
  CheckSums sums;
  for (const TiePoint& p : net.check_points) {
    const Triangulated x = triangulate(cameras, image_points(p));
    if (!x.valid) continue;
    // The point's own ground sample: at its mean distance from the images that see it.
    Eigen::Vector3d view = Eigen::Vector3d::Zero();
    double distance_m = 0.0;
    for (const Observation& o : p.observations) {
      const Eigen::Vector3d d = p.truth_m - net.T_world_camera[o.image].translation();
      view += d.normalized();
      distance_m += d.norm() / static_cast<double>(p.observations.size());
    }
    const double gsd_m = net.camera.gsd_m(distance_m);
    const Eigen::Vector3d e = x.point_m - p.truth_m;
    t.add(e.norm() / gsd_m);
    r.add(std::abs(e.dot(view.normalized())) / gsd_m);
    const PointCovariance c =
        point_covariance(cameras, covariance, image_points(p), x.point_m, net.settings.pixel_noise_px);
    sums.error2 += e.squaredNorm();
    sums.predicted2 += c.total().trace();
    sums.exact_cameras2 += c.from_image_noise.trace();
    ++sums.count;
  }
  *total = t.stats();
  *range = r.stats();
  return sums;
}

// The RMS over the images of the EOPs' standard errors (position, attitude).
void eop_standard_errors(const CameraCovariance& c, std::size_t images, PhotoReport* r) {
  if (!c.valid() || images == 0) return;
  double a2 = 0.0, p2 = 0.0;
  for (std::size_t i = 0; i < images; ++i) {
    const auto at = static_cast<Eigen::Index>(kEopSize * i);
    a2 += c.covariance.block<3, 3>(at, at).trace();
    p2 += c.covariance.block<3, 3>(at + 3, at + 3).trace();
  }
  r->eop_predicted_attitude_rmse_rad = std::sqrt(a2 / images);
  r->eop_predicted_position_rmse_m = std::sqrt(p2 / images);
}

nlohmann::json stats_json(const ErrorStats& s) { return {{"max", s.max}, {"average", s.mean}, {"rmse", s.rmse}}; }
nlohmann::json pose_json(const PoseErrors& p) {
  return {{"position_max_m", p.position_max_m},
          {"position_rmse_m", p.position_rmse_m},
          {"attitude_max_deg", p.attitude_max_rad * 180.0 / core::kPi},
          {"attitude_rmse_deg", p.attitude_rmse_rad * 180.0 / core::kPi}};
}

}  // namespace

PoseErrors pose_errors(const Network& net, const CameraSet& cameras) {
  PoseErrors p;
  double s2 = 0.0, a2 = 0.0;
  for (std::size_t i = 0; i < net.T_world_camera.size(); ++i) {
    const Eigen::Isometry3d T_est = T_world_camera_of(cameras.eops[i]);
    const double d = (T_est.translation() - net.T_world_camera[i].translation()).norm();
    const double a = Eigen::AngleAxisd(T_est.linear().transpose() * net.T_world_camera[i].linear()).angle();
    p.position_max_m = std::max(p.position_max_m, d);
    p.attitude_max_rad = std::max(p.attitude_max_rad, a);
    s2 += d * d;
    a2 += a * a;
  }
  const double n = std::max<double>(1.0, static_cast<double>(net.T_world_camera.size()));
  p.position_rmse_m = std::sqrt(s2 / n);
  p.attitude_rmse_rad = std::sqrt(a2 / n);
  return p;
}

PhotoReport make_report(const PhotoOutcome& o) {
  const Network& net = o.network;
  PhotoReport r;
  r.preset = to_string(net.settings.preset);
  r.images = static_cast<int>(net.T_world_camera.size());
  r.tie_points = static_cast<int>(net.tie_points.size());
  r.check_points = static_cast<int>(net.check_points.size());
  r.cloud_points = o.cloud_points;
  r.reference = o.reference;
  r.reference_extrinsics = o.reference_extrinsics;
  r.reference_rig = o.reference_rig;
  r.gsd_m = net.gsd_m;
  check_errors(net, o.coarse.cameras, CameraCovariance{}, &r.coarse_total_px, &r.coarse_range_px);
  const CheckSums fine =
      check_errors(net, o.fine.estimate.cameras, o.camera_covariance, &r.fine_total_px, &r.fine_range_px);
  const int n = std::max(1, fine.count);
  r.check_rmse_m = std::sqrt(fine.error2 / n);
  r.check_predicted_rmse_m = std::sqrt(fine.predicted2 / n);
  r.check_predicted_exact_cameras_rmse_m = std::sqrt(fine.exact_cameras2 / n);
  r.camera_covariance_valid = o.camera_covariance.valid();
  eop_standard_errors(o.camera_covariance, net.T_world_camera.size(), &r);
  r.coarse_eop = pose_errors(net, o.coarse.cameras);
  r.fine_eop = pose_errors(net, o.fine.estimate.cameras);
  r.image_rmse_px = o.fine.image_rmse_px;
  r.predicted_image_rmse_px = o.fine.predicted_image_rmse_px;
  for (std::size_t t = 0; t < net.tie_points.size(); ++t) {
    const bool removed = o.fine.removed[t] != Removal::kKept;
    r.gross_injected += net.tie_points[t].gross;
    r.gross_removed += removed;
    r.gross_true_positives += removed && net.tie_points[t].gross;
    r.removed_by_normal += o.fine.removed[t] == Removal::kNormal;
    r.removed_by_residual += o.fine.removed[t] == Removal::kResidual;
  }
  if (r.gross_removed) r.gross_precision = static_cast<double>(r.gross_true_positives) / r.gross_removed;
  if (r.gross_injected) r.gross_recall = static_cast<double>(r.gross_true_positives) / r.gross_injected;
  r.rounds = o.fine.rounds;
  r.converged = o.fine.converged;
  r.reason = o.fine.reason;
  return r;
}

std::string report_json(const PhotoReport& r) {
  nlohmann::json j;
  j["kind"] = "photo";  // what granary check reads the report as
  j["preset"] = r.preset;
  j["network"] = {{"images", r.images},
                  {"tie_points", r.tie_points},
                  {"check_points", r.check_points},
                  {"cloud_points", r.cloud_points},
                  {"gsd_m", r.gsd_m}};
  j["reference"] = {{"source", r.reference}, {"extrinsics", r.reference_extrinsics}};
  if (r.reference == "rig") j["reference"]["rig"] = r.reference_rig;
  j["coarse"] = {{"total_xyz_px", stats_json(r.coarse_total_px)},
                 {"range_z_px", stats_json(r.coarse_range_px)},
                 {"eop_error", pose_json(r.coarse_eop)}};
  j["fine"] = {{"total_xyz_px", stats_json(r.fine_total_px)},
               {"range_z_px", stats_json(r.fine_range_px)},
               {"eop_error", pose_json(r.fine_eop)},
               {"image_rmse_px", r.image_rmse_px},
               {"predicted_image_rmse_px", r.predicted_image_rmse_px},
               {"check_rmse_m", r.check_rmse_m},
               {"check_predicted_rmse_m", r.check_predicted_rmse_m},
               {"check_predicted_exact_cameras_rmse_m", r.check_predicted_exact_cameras_rmse_m},
               {"camera_covariance_valid", r.camera_covariance_valid},
               {"eop_predicted_position_rmse_m", r.eop_predicted_position_rmse_m},
               {"eop_predicted_attitude_rmse_deg", r.eop_predicted_attitude_rmse_rad * 180.0 / core::kPi},
               {"rounds", r.rounds},
               {"converged", r.converged},
               {"reason", r.reason}};
  j["gross_errors"] = {{"injected", r.gross_injected},
                       {"removed", r.gross_removed},
                       {"true_positives", r.gross_true_positives},
                       {"by_normal_test", r.removed_by_normal},
                       {"by_residual_test", r.removed_by_residual},
                       {"precision", r.gross_precision},
                       {"recall", r.gross_recall}};
  j["pictures"] = r.pictures;
  j["complete"] = true;  // as a LiDAR run's report: the files it names were written with it
  return j.dump(2) + "\n";
}

std::string report_markdown(const PhotoReport& r) {
  const bool uav = r.preset == "uav";
  // Eslami & Saadatseresht 2021, Tables 3-6 (max, average, RMSE in pixels).
  const ErrorStats paper_coarse_total = uav ? ErrorStats{25.81, 20.5, 20.85} : ErrorStats{39.04, 29.67, 30.60};
  const ErrorStats paper_coarse_range = uav ? ErrorStats{25.1, 19.25, 19.81} : ErrorStats{38, 28.95, 29.89};
  const ErrorStats paper_fine_total = uav ? ErrorStats{2.57, 2.26, 2.28} : ErrorStats{2.51, 2.15, 2.25};
  const ErrorStats paper_fine_range = uav ? ErrorStats{2.14, 1.63, 1.68} : ErrorStats{2.01, 1.87, 1.88};
  std::ostringstream out;
  out << std::fixed << std::setprecision(2);
  auto row = [&](const char* name, const ErrorStats& s, const ErrorStats& p) {
    out << "| " << name << " | " << s.max << " | " << s.mean << " | " << s.rmse << " | " << p.max << " | " << p.mean
        << " | " << p.rmse << " |\n";
  };
  out << "# Imagery network fine registration: " << r.preset << "\n\n"
      << r.images << " images, " << r.tie_points << " tie points, " << r.check_points << " check points, "
      << r.cloud_points << " reference cloud points ("
      << (r.reference == "rig" ? "the LiDAR rig's merged scans at " + r.reference_extrinsics +
                                     (r.reference_rig == "default" ? "" : ", the rig of " + r.reference_rig)
                               : std::string("a survey scan"))
      << "), GSD " << r.gsd_m * 1000.0 << " mm.\n\n"
      << "Check-point errors in pixels (ground samples), granary beside the paper:\n\n"
      << "| Error type | max | average | RMSE | paper max | paper average | paper RMSE |\n"
      << "|---|---|---|---|---|---|---|\n";
  row("Coarse total (XYZ)", r.coarse_total_px, paper_coarse_total);
  row("Coarse range (Z)", r.coarse_range_px, paper_coarse_range);
  row("Fine total (XYZ)", r.fine_total_px, paper_fine_total);
  row("Fine range (Z)", r.fine_range_px, paper_fine_range);
  out << std::setprecision(4) << "\nBeyond the paper:\n\n"
      << "| Quantity | coarse | fine |\n|---|---|---|\n"
      << "| EOP position RMSE (m) | " << r.coarse_eop.position_rmse_m << " | " << r.fine_eop.position_rmse_m << " |\n"
      << "| EOP attitude RMSE (deg) | " << r.coarse_eop.attitude_rmse_rad * 180.0 / core::kPi << " | "
      << r.fine_eop.attitude_rmse_rad * 180.0 / core::kPi << " |\n\n"
      << "- image residual RMSE " << r.image_rmse_px << " px (the noise predicts " << r.predicted_image_rmse_px
      << ")\n- check-point RMSE " << r.check_rmse_m * 1000.0 << " mm (the network's covariance predicts "
      << r.check_predicted_rmse_m * 1000.0 << (r.camera_covariance_valid ? "" : ", cameras' part unavailable")
      << "; with exact cameras " << r.check_predicted_exact_cameras_rmse_m * 1000.0
      << ")\n- fine EOP standard errors (RMS): " << r.eop_predicted_position_rmse_m * 1000.0 << " mm, "
      << r.eop_predicted_attitude_rmse_rad * 180.0 / core::kPi << " deg\n- gross tie points: " << r.gross_injected << " injected, "
      << r.gross_removed << " removed (" << r.removed_by_normal << " by the normal test, " << r.removed_by_residual
      << " by the residual test); precision " << r.gross_precision << ", recall " << r.gross_recall << "\n- "
      << r.rounds << " rounds, " << (r.converged ? "converged" : "not converged") << ": " << r.reason << "\n";
  if (!r.pictures.empty()) {
    out << "\nPictures:";
    for (const std::string& p : r.pictures) out << " [" << p << "](" << p << ")";
    out << "\n";
  }
  return out.str();
}

}  // namespace granary::photo
