#include "granary/photo/fine_registration.hpp"

#include <gtest/gtest.h>

#include "granary/photo/photo_experiment.hpp"
#include "granary/photo/photo_report.hpp"
#include "granary/photo/reference_cloud.hpp"
#include "granary/scenes/scene_spec.hpp"
#include "granary/scenes/scene_yaml.hpp"

namespace granary::photo {
namespace {

const scenes::Scene& warehouse() {
  static const scenes::Scene scene = scenes::build_scene(scenes::scene_spec_from_argument("warehouse-equipment"));
  return scene;
}

PhotoExperiment small_close_range(std::uint64_t seed) {
  PhotoExperiment e = photo_experiment(NetworkPreset::kCloseRange, seed);
  e.network.tie_point_count = 150;
  e.network.check_point_count = 40;
  derive_settings(&e);
  return e;
}

TEST(NormalTest, RejectsAPerpendicularTiePlaneAndKeepsATiltedOne) {
  LocalPlane wall;
  wall.valid = true;
  wall.normal = Eigen::Vector3d::UnitY();
  EXPECT_FALSE(passes_normal_test(Eigen::Vector3d::UnitX(), wall, 15.0));
  EXPECT_FALSE(passes_normal_test(Eigen::Vector3d(0, 1, 0.5), wall, 15.0));  // 26.6 degrees
  EXPECT_TRUE(passes_normal_test(Eigen::Vector3d(0, -1, 0.1), wall, 15.0));  // a normal's sign is free
}

TEST(FineRegistration, NoiseFreeWithTheRightModelRecoversTheTrueOrientations) {
  PhotoExperiment e = small_close_range(21);
  e.network.pixel_noise_px = 0.0;
  e.network.gross_fraction = 0.0;
  e.scan.range_noise_m = 0.0;
  derive_settings(&e);
  const PhotoOutcome out = run_photo(e, warehouse());
  const PoseErrors errors = pose_errors(out.network, out.fine.estimate.cameras);
  EXPECT_TRUE(out.fine.converged) << out.fine.reason;
  EXPECT_LT(errors.position_max_m, 1e-6);
  EXPECT_LT(errors.attitude_max_rad, 1e-6);
  EXPECT_GT(pose_errors(out.network, out.coarse.cameras).position_max_m, 1e-3);  // it had work to do
}

// Round 0's step limit holds when later rounds follow, and a lone round is never cut short.
TEST(FineRegistration, TheFirstRoundsStepLimitAppliesOnlyWhenRoundsFollow) {
  const PhotoExperiment e = small_close_range(22);
  const sim::RayCaster caster(warehouse());
  const Network net = simulate_network(e.network, caster, warehouse());
  const CloudPlanes cloud(simulate_reference_scan(e.scan, caster));
  const NetworkEstimate start = coarse_start(net, e.coarse);
  const auto run = [&](int rounds, int first_round_iterations) {
    FineSettings f = e.fine;
    f.max_rounds = rounds;
    f.first_round_iterations = first_round_iterations;
    return fine_registration(net, cloud, start, f);
  };
  const FineResult lone_limited = run(1, 1), lone = run(1, 100);
  EXPECT_GT(lone.solver_iterations, 1);
  EXPECT_EQ(lone_limited.solver_iterations, lone.solver_iterations);
  EXPECT_EQ(pose_errors(net, lone_limited.estimate.cameras).position_max_m,
            pose_errors(net, lone.estimate.cameras).position_max_m);
  const FineResult limited = run(2, 1), unlimited = run(2, 100);
  EXPECT_NE(limited.solver_iterations, unlimited.solver_iterations);
}

TEST(FineRegistration, InjectedGrossTiePointsAreRemovedWithPrecisionAndRecall) {
  PhotoExperiment e = small_close_range(22);
  e.network.gross_fraction = 0.2;
  const PhotoReport r = make_report(run_photo(e, warehouse()));
  ASSERT_GT(r.gross_injected, 15);
  EXPECT_GE(r.gross_precision, 0.9) << r.gross_removed << " removed, " << r.gross_true_positives << " gross";
  EXPECT_GE(r.gross_recall, 0.9) << r.gross_injected << " injected, " << r.gross_true_positives << " removed";
}

TEST(FineRegistration, NormalTestRejectsATiePointOnTheWrongPlane) {
  PhotoExperiment e = small_close_range(23);
  e.network.gross_fraction = 0.0;
  const sim::RayCaster caster(warehouse());
  Network net = simulate_network(e.network, caster, warehouse());
  // Tie point 0's plane is turned to stand across the surface: its second direction vector runs
  // along the true normal, as a match on the wrong plane would give.
  TiePoint& wrong = net.tie_points[0];
  const double offset_m = (wrong.neighbours_truth_m[1] - wrong.truth_m).norm();
  wrong.neighbours_truth_m[1] = wrong.truth_m + offset_m * wrong.normal;
  for (Observation& o : wrong.observations)
    ASSERT_TRUE(true_pixel(net, o.image, wrong.neighbours_truth_m[1], &o.neighbours[1]));
  const CloudPlanes cloud(simulate_reference_scan(e.scan, caster));
  const FineResult fine = fine_registration(net, cloud, coarse_start(net, e.coarse), e.fine);
  EXPECT_EQ(fine.removed[0], Removal::kNormal);
  EXPECT_EQ(std::count(fine.removed.begin(), fine.removed.end(), Removal::kNormal), 1);
}

TEST(RoundStop, PlanesThatComeAndGoInTurnAreAnAlternationAndOthersAreNot) {
  const std::vector<bool> a{true, true, false, true}, b{true, true, true, true}, c{true, false, false, true};
  EXPECT_TRUE(planes_alternate(a, b, a));
  EXPECT_FALSE(planes_alternate({}, b, a));  // fewer than two rounds before
  EXPECT_FALSE(planes_alternate(a, a, a));   // settled, not alternating
  EXPECT_FALSE(planes_alternate(a, b, c));   // still changing
  EXPECT_FALSE(planes_alternate(b, a, c));
}

TEST(RoundStop, APlaneInUseIsAKeptTiePointsValidPlane) {
  std::vector<LocalPlane> planes(3);
  planes[0].valid = true;
  planes[1].valid = true;
  const std::vector<Removal> removed{Removal::kKept, Removal::kResidual, Removal::kKept};
  EXPECT_EQ(planes_in_use(planes, removed), (std::vector<bool>{true, false, false}));
}

}  // namespace
}  // namespace granary::photo
