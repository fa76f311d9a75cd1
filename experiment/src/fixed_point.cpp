#include "fixed_point.hpp"

#include <tbb/parallel_for.h>

#include "prepared_pair.hpp"

namespace granary::experiment::detail {

void run_fixed_point(ExperimentOutcome& out, const core::ProgressFn& progress) {
  const registration::RegistrationSettings& settings = out.config.pipeline.registration;
  core::StageProgress ran(progress, "fixed-point runs", out.rows.size());
  tbb::parallel_for(std::size_t{0}, out.rows.size(), [&](std::size_t k) {
    ResultRow& row = out.rows[k];
    const registration::PairRegistration& reg = row.registration;
    const registration::PreparedPair& pair = prepared_pair(out.star, reg);
    const Eigen::Isometry3d& T_base_source_init = out.sensor(reg.source).T_base_sensor_init;
    const Eigen::Isometry3d& T_base_target_init = out.sensor(reg.target).T_base_sensor_init;
    // The methods run on base-frame clouds placed by the initial extrinsics: there the truth is
    // the correction that undoes both perturbations.
    const Eigen::Isometry3d T_target_base_source_base_gt =
        T_base_target_init * row.T_target_source_gt * T_base_source_init.inverse();
    FixedPoint fp;
    fp.result = registration::register_pair(reg.method, *pair.source_base, *pair.target_base,
                                            T_target_base_source_base_gt, settings, pair.native_models.get());
    const Eigen::Isometry3d T_target_source =
        T_base_target_init.inverse() * fp.result.T_target_source * T_base_source_init;
    fp.drift = metrics::pose_error(row.T_target_source_gt, T_target_source);
    row.fixed_point = fp;
    ran.tick();
  });
}

}  // namespace granary::experiment::detail
