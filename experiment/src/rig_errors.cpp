#include "granary/experiment/rig_errors.hpp"

#include <map>

#include "report_text.hpp"

namespace granary::experiment {
namespace {

// Each sensor's chain of tree parents up to the reference (itself first).
std::map<std::string, std::vector<std::string>> chains_to_reference(const registration::StarResult& star) {
  std::map<std::string, std::string> parent;
  for (const auto& e : star.edges) parent[e.source] = e.target;
  std::map<std::string, std::vector<std::string>> chains;
  chains[star.reference.sensor] = {star.reference.sensor};
  for (const auto& e : star.edges) {  // breadth-first: a target's chain is known before its sources'
    std::vector<std::string> chain = {e.source};
    const auto& up = chains.at(e.target);
    chain.insert(chain.end(), up.begin(), up.end());
    chains[e.source] = chain;
  }
  return chains;
}

// Registrations between a and b along the tree: up from each to their lowest common ancestor.
int pairs_between(const std::vector<std::string>& chain_a, const std::vector<std::string>& chain_b) {
  for (std::size_t i = 0; i < chain_a.size(); ++i) {
    for (std::size_t j = 0; j < chain_b.size(); ++j) {
      if (chain_a[i] == chain_b[j]) return static_cast<int>(i + j);
    }
  }
  return -1;  // not in one tree: cannot happen for a registered star
}

nlohmann::json vector_json(const Eigen::Vector3d& v) {
  return {detail::number_or_null(v.x()), detail::number_or_null(v.y()), detail::number_or_null(v.z())};
}

}  // namespace

std::vector<RigError> rig_errors(const ExperimentOutcome& o) {
  const auto chains = chains_to_reference(o.star);
  std::vector<RigError> out;
  for (auto method : o.config.pipeline.methods) {
    // The method's T_base_sensor of every sensor; the reference keeps its initial extrinsic.
    std::map<std::string, Eigen::Isometry3d> T_base_est;
    T_base_est[o.star.reference.sensor] = o.sensor(o.star.reference.sensor).T_base_sensor_init;
    for (const auto& row : o.rows) {
      if (row.registration.method == method) T_base_est[row.registration.source] = row.registration.T_base_source;
    }
    for (const auto& frame : o.sensors) {
      for (const auto& sensor : o.sensors) {
        const std::string& f = frame.mount.name;
        const std::string& s = sensor.mount.name;
        if (f == s || !T_base_est.count(f) || !T_base_est.count(s)) continue;
        RigError e;
        e.method = registration::to_string(method);
        e.frame = f;
        e.sensor = s;
        e.pairs = pairs_between(chains.at(f), chains.at(s));
        e.error = metrics::pose_error(frame.mount.T_base_sensor.inverse() * sensor.mount.T_base_sensor,
                                      T_base_est.at(f).inverse() * T_base_est.at(s));
        e.success = e.error.rotation_rad <= o.config.success.max_rotation_rad &&
                    e.error.translation_m <= o.config.success.max_translation_m;
        out.push_back(e);
      }
    }
  }
  return out;
}

nlohmann::json rig_errors_json(const std::vector<RigError>& errors) {
  using detail::number_or_null;
  nlohmann::json out = nlohmann::json::array();
  for (const auto& e : errors) {
    out.push_back({{"method", e.method},
                   {"frame", e.frame},
                   {"sensor", e.sensor},
                   {"pairs", e.pairs},
                   {"success", e.success},
                   {"rotation_error_deg", number_or_null(e.error.rotation_deg())},
                   {"translation_error_m", number_or_null(e.error.translation_m)},
                   {"rotation_error_rpy_deg", vector_json(e.error.rpy_deg())},
                   {"translation_error_xyz_m", vector_json(e.error.xyz_m)}});
  }
  return out;
}

}  // namespace granary::experiment
