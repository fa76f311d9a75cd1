// Simulating with a lens the adjusted model lacks (network.truth_k4, an r^8 radial term): what
// the fine registration shows of it, seeds < 1000 (docs/photo.md, "Another lens than the model").
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "granary/photo/photo_report.hpp"
#include "granary/scenes/scene_spec.hpp"
#include "granary/scenes/scene_yaml.hpp"

namespace granary::photo {
namespace {

const scenes::Scene& warehouse() {
  static const scenes::Scene scene = scenes::build_scene(scenes::scene_spec_from_argument("warehouse-equipment"));
  return scene;
}

struct LensOutcome {
  double image_ratio;  // fine image RMSE over the noise's prediction
  double k_z[3];       // K1, K2, K3 adjusted minus true, over their standard errors
  double check_ratio;  // check-point RMSE over the covariance's prediction
};

LensOutcome run_lens(NetworkPreset preset, std::uint64_t seed, double truth_k4) {
  PhotoExperiment e = photo_experiment(preset, seed);
  e.network.truth_k4 = truth_k4;
  const PhotoOutcome out = run_photo(e, warehouse());
  const PhotoReport r = make_report(out);
  LensOutcome o{r.image_rmse_px / r.predicted_image_rmse_px, {0, 0, 0}, r.check_rmse_m / r.check_predicted_rmse_m};
  const IopBlock truth = iop_block_of(out.network.camera);
  const auto at = static_cast<Eigen::Index>(kEopSize * out.network.T_world_camera.size());
  for (int k = 0; k < 3; ++k) {
    const double sigma = std::sqrt(out.camera_covariance.covariance(at + 3 + k, at + 3 + k));
    o.k_z[k] = (out.fine.estimate.cameras.iop[3 + k] - truth[3 + k]) / sigma;
  }
  std::cout << to_string(preset) << " seed " << seed << " k4 " << truth_k4 << ": image " << o.image_ratio << " K z "
            << o.k_z[0] << " " << o.k_z[1] << " " << o.k_z[2] << " check " << o.check_ratio << "\n";
  return o;
}

// Bands from seeds 1000-1002 (close range k4 0.5, uav 0.005: K3 14-35 standard errors off, the
// image RMSE within 6% of its prediction; without the term every |z| below 1.8), then run here.
class TruthModel : public ::testing::TestWithParam<std::pair<NetworkPreset, double>> {};

TEST_P(TruthModel, TheAdjustedLensAbsorbsAnR8TermTheResidualsDoNotShow) {
  const auto [preset, k4] = GetParam();
  const std::uint64_t seed = preset == NetworkPreset::kUav ? 651 : 650;
  const LensOutcome same = run_lens(preset, seed, 0.0);
  const LensOutcome other = run_lens(preset, seed, k4);
  // The image residuals do not reveal the wrong model: both at the noise's prediction.
  EXPECT_NEAR(same.image_ratio, 1.0, 0.1);
  EXPECT_NEAR(other.image_ratio, 1.0, 0.1);
  // The radial coefficients do: they absorb the r^8 term, far beyond their standard errors.
  for (double z : same.k_z) EXPECT_LT(std::abs(z), 4.0);
  EXPECT_GT(std::abs(other.k_z[2]), 10.0);
}

INSTANTIATE_TEST_SUITE_P(Presets, TruthModel,
                         ::testing::Values(std::make_pair(NetworkPreset::kCloseRange, 0.5),
                                           std::make_pair(NetworkPreset::kUav, 0.005)),
                         [](const auto& info) { return info.param.first == NetworkPreset::kUav ? "uav" : "close_range"; });

}  // namespace
}  // namespace granary::photo
