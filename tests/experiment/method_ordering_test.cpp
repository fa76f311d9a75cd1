// End to end over ten held-back seeds (300-309, which no study and no other test uses) of the
// default experiment: the paper's four methods judged against truth, by success rate and by the
// medians of the rotation and translation errors. Each assertion is one that held first on
// tuning seeds 1000-1009 (docs/registration.md#the-four-methods-against-truth); none uses a
// point-to-plane error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <vector>

#include "granary/experiment/experiment.hpp"
#include "granary/experiment/experiment_runner.hpp"

namespace granary::experiment {
namespace {

using registration::Method;

struct Tally {
  int successes = 0;
  std::vector<double> rotation_deg;
  std::vector<double> translation_m;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

TEST(MethodOrderingTest, TruthRanksThePaperMethodsOnHeldBackSeeds) {
  std::map<std::string, std::map<Method, Tally>> tally;  // pair kind -> method
  EvaluationSet pose_only;
  pose_only.point_to_plane = pose_only.accuracy_bound = pose_only.planar_consistency = pose_only.map_quality = false;
  constexpr int kSeeds = 10;
  for (int seed = 300; seed < 300 + kSeeds; ++seed) {
    ExperimentConfig config = default_experiment();
    config.seed = static_cast<std::uint64_t>(seed);
    config.pipeline.methods = {Method::kIcp, Method::kPointToPlaneIcp, Method::kNdt, Method::kGicp};
    const ExperimentOutcome o = run_experiment(config, pose_only);
    for (const auto& row : o.rows) {
      Tally& t = tally[row.pair_kind][row.registration.method];
      t.successes += row.success;
      t.rotation_deg.push_back(row.error.rotation_deg());
      t.translation_m.push_back(row.error.translation_m);
    }
  }
  ASSERT_EQ(tally.size(), 2u);
  for (auto& entry : tally) {
    // Named, not a structured binding: C++17 lambdas cannot capture those (clang refuses).
    const std::string& kind = entry.first;
    auto& by_method = entry.second;
    const auto rot = [&](Method m) { return median(by_method.at(m).rotation_deg); };
    const auto trans = [&](Method m) { return median(by_method.at(m).translation_m); };
    const auto wins = [&](Method m) { return by_method.at(m).successes; };
    std::printf(
        "%-14s success of %d: ICP %d  P2Pl-ICP %d  NDT %d  GICP %d | median rot (deg) %.3f %.3f %.3f %.3f | "
        "median trans (m) %.4f %.4f %.4f %.4f\n",
        kind.c_str(), kSeeds, wins(Method::kIcp), wins(Method::kPointToPlaneIcp), wins(Method::kNdt),
        wins(Method::kGicp), rot(Method::kIcp), rot(Method::kPointToPlaneIcp), rot(Method::kNdt), rot(Method::kGicp),
        trans(Method::kIcp), trans(Method::kPointToPlaneIcp), trans(Method::kNdt), trans(Method::kGicp));
    // GICP and point-to-plane ICP nearly always succeed from the default initial error; ICP
    // rarely does, and NDT no less often than ICP.
    EXPECT_GE(wins(Method::kGicp), kSeeds - 1) << kind;
    EXPECT_GE(wins(Method::kPointToPlaneIcp), kSeeds - 1) << kind;
    EXPECT_LE(wins(Method::kIcp), 2) << kind;
    EXPECT_GE(wins(Method::kNdt), wins(Method::kIcp)) << kind;
    // Rotation: every other method's median below ICP's, GICP's below point-to-plane ICP's.
    for (Method m : {Method::kPointToPlaneIcp, Method::kNdt, Method::kGicp}) {
      EXPECT_LT(rot(m), rot(Method::kIcp)) << kind << " " << to_string(m);
    }
    EXPECT_LT(rot(Method::kGicp), rot(Method::kPointToPlaneIcp)) << kind;
  }
  // Translation in the sparse-dense pair: point-to-plane ICP's median below GICP's (GICP's bias,
  // docs/registration.md).
  const auto& sd = tally.at("sparse-dense");
  EXPECT_LT(median(sd.at(Method::kPointToPlaneIcp).translation_m), median(sd.at(Method::kGicp).translation_m));
}

}  // namespace
}  // namespace granary::experiment
