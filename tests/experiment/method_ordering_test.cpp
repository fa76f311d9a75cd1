// End to end over ten seeds of the default experiment: the ordering of the paper's result table
// (Wu et al. 2026, point-to-plane error per method) in the sparse-dense and the sparse-sparse
// pair, on the mean over the seeds of the symmetric point-to-plane error.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "granary/experiment/experiment.hpp"
#include "granary/experiment/experiment_runner.hpp"

namespace granary::experiment {
namespace {

using registration::Method;

TEST(MethodOrderingTest, PaperOrderingOfPointToPlaneErrorOverTenSeeds) {
  // pair kind -> method -> sums over seeds
  std::map<std::string, std::map<Method, double>> p2pl;
  std::map<std::string, std::map<Method, double>> rotation_deg;
  constexpr int kSeeds = 10;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    ExperimentConfig config = default_experiment();
    config.seed = static_cast<std::uint64_t>(seed);
    const ExperimentOutcome o = run_experiment(config);
    for (const auto& row : o.rows) {
      ASSERT_TRUE(std::isfinite(row.point_to_plane.symmetric.mean_m)) << "seed " << seed;
      p2pl[row.pair_kind][row.registration.method] += row.point_to_plane.symmetric.mean_m / kSeeds;
      rotation_deg[row.pair_kind][row.registration.method] += row.error.rotation_deg() / kSeeds;
    }
  }
  ASSERT_EQ(p2pl.size(), 2u);
  for (const auto& [kind, mean] : p2pl) {
    std::printf(
        "%-14s p2pl (m) ICP %.4f  P2Pl-ICP %.4f  NDT %.4f  GICP %.4f | rot (deg) ICP %.3f  P2Pl-ICP %.3f  "
        "NDT %.3f  GICP %.3f\n",
        kind.c_str(), mean.at(Method::kIcp), mean.at(Method::kPointToPlaneIcp), mean.at(Method::kNdt),
        mean.at(Method::kGicp), rotation_deg[kind].at(Method::kIcp), rotation_deg[kind].at(Method::kPointToPlaneIcp),
        rotation_deg[kind].at(Method::kNdt), rotation_deg[kind].at(Method::kGicp));
    // As in the paper: GICP below point-to-plane ICP and below NDT, and those two clearly below
    // ICP, in both pairs (the symmetric error, docs/metrics.md).
    EXPECT_LT(mean.at(Method::kGicp), mean.at(Method::kPointToPlaneIcp)) << kind;
    EXPECT_LT(mean.at(Method::kGicp), mean.at(Method::kNdt)) << kind;
    EXPECT_LT(mean.at(Method::kPointToPlaneIcp), 0.9 * mean.at(Method::kIcp)) << kind;
    EXPECT_LT(mean.at(Method::kNdt), 0.9 * mean.at(Method::kIcp)) << kind;
    // The truth agrees: GICP's rotation is the most accurate of the four.
    for (Method m : {Method::kIcp, Method::kPointToPlaneIcp, Method::kNdt}) {
      EXPECT_LT(rotation_deg[kind].at(Method::kGicp), rotation_deg[kind].at(m)) << kind << " " << to_string(m);
    }
  }
}

}  // namespace
}  // namespace granary::experiment
