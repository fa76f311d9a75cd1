// The whole loop on both presets against truth: the "Done when" claims, seeds < 1000.
#include <gtest/gtest.h>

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

PhotoReport run(PhotoExperiment e) {
  const PhotoReport r = make_report(run_photo(e, warehouse()));
  std::cout << report_markdown(r);
  return r;
}

TEST(PhotoPipeline, CloseRangeWithNoiseScoresLikeItsPrediction) {
  PhotoExperiment e = photo_experiment(NetworkPreset::kCloseRange, 7);
  const PhotoReport r = run(e);
  EXPECT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(r.image_rmse_px, r.predicted_image_rmse_px, 0.2 * r.predicted_image_rmse_px);
  EXPECT_GE(r.coarse_total_px.rmse, 10.0 * r.fine_total_px.rmse);
  EXPECT_NEAR(r.check_rmse_m, r.check_predicted_rmse_m, 0.2 * r.check_predicted_rmse_m);
  EXPECT_GE(r.gross_precision, 0.9);
  EXPECT_GE(r.gross_recall, 0.9);
}

// The shape of the paper's tables: coarse errors of tens of pixels, fine errors of a few.
TEST(PhotoPipeline, UavCoarseErrorsAreTensOfPixelsAndFineOnesAFew) {
  // Convergence is not asserted: in the sparse mobile-mapping cloud each round's new neighbours move
  // the planes by more than the paper's 0.01 GSD stop (docs/photo.md).
  const PhotoReport r = run(photo_experiment(NetworkPreset::kUav, 8));
  EXPECT_GE(r.coarse_total_px.rmse, 10.0);
  EXPECT_LE(r.coarse_total_px.rmse, 100.0);
  EXPECT_LE(r.fine_total_px.rmse, 5.0);
}

TEST(PhotoPipeline, CloseRangeCoarseErrorsAreTensOfPixelsAndFineOnesAFew) {
  const PhotoReport r = run(photo_experiment(NetworkPreset::kCloseRange, 9));
  EXPECT_GE(r.coarse_total_px.rmse, 10.0);
  EXPECT_LE(r.coarse_total_px.rmse, 100.0);
  EXPECT_LE(r.fine_total_px.rmse, 5.0);
}

}  // namespace
}  // namespace granary::photo
