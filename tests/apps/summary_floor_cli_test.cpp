// A small real study, summarised: summary.csv gives each cell's paper one-way point-to-plane
// error, its truth floor and the excess, as the medians of what the trials' reports hold; rig.csv
// gives every sensor's error in the other's frame.
#include <sstream>

#include "granary/studies/results_store.hpp"
#include "granary/studies/sweep_summary.hpp"
#include "quick_study.hpp"

namespace {

using namespace granary::testing;
using granary::studies::quantile;
using granary::studies::ResultsStore;
using granary::studies::StoreAccess;

class SummaryFloorCliTest : public QuickStudyTest {};

// The CSV row whose first cells are "0," and sensor, method; split at the commas.
std::vector<std::string> csv_row(const std::string& csv, const std::string& sensor_method) {
  std::istringstream in(csv);
  std::string header, line;
  std::getline(in, header);
  while (std::getline(in, line)) {
    if (line.find("," + sensor_method + ",") == std::string::npos) continue;
    std::vector<std::string> cells;
    std::istringstream cut(line);
    for (std::string c; std::getline(cut, c, ',');) cells.push_back(c);
    return cells;
  }
  return {};
}

int column(const std::string& csv, const std::string& name) {
  std::istringstream head(csv.substr(0, csv.find('\n')));
  int k = 0;
  for (std::string c; std::getline(head, c, ','); ++k) {
    if (c == name) return k;
  }
  return -1;
}

TEST_F(SummaryFloorCliTest, SummaryCsvHoldsTheOneWayErrorItsFloorAndExcessOfTheReports) {
  const Outcome s = sweep(path("study"));
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const Outcome sum = granary("summarize " + path("study"));
  ASSERT_EQ(sum.exit_code, 0) << sum.err;
  EXPECT_NE(sum.out.find("1-way med"), std::string::npos) << sum.out;

  std::vector<double> one_way, floor, excess;
  {
    ResultsStore store(path("study") + "/results.sqlite", StoreAccess::kReadOnly);
    for (const auto& [cell, report] : store.reports()) {
      for (const auto& r : report["results"]) {
        one_way.push_back(r["point_to_plane_source_to_target_m"].get<double>());
        floor.push_back(r["point_to_plane_source_to_target_truth_m"].get<double>());
        excess.push_back(r["point_to_plane_source_to_target_excess_m"].get<double>());
      }
    }
  }
  ASSERT_EQ(one_way.size(), 2u);  // two seeds, one pair, one method
  EXPECT_GT(floor[0], 0.0);      // range noise leaves the truth a score above zero

  const std::string csv = slurp(dir / "study" / "summary.csv");
  const std::vector<std::string> row = csv_row(csv, "front,icp");
  ASSERT_FALSE(row.empty()) << csv;
  const auto value = [&](const std::string& name) {
    const int k = column(csv, name);
    EXPECT_GE(k, 0) << name;
    return k >= 0 && k < static_cast<int>(row.size()) ? std::stod(row[k]) : -1.0;
  };
  EXPECT_NEAR(value("one_way_median_m"), quantile(one_way, 0.5), 1e-6);
  EXPECT_NEAR(value("one_way_truth_median_m"), quantile(floor, 0.5), 1e-6);
  EXPECT_NEAR(value("one_way_excess_median_m"), quantile(excess, 0.5), 1e-6);

  const std::string rig = slurp(dir / "study" / "rig.csv");
  EXPECT_NE(rig.find(",top,front,icp,1,1,2,"), std::string::npos) << rig;
  EXPECT_NE(rig.find(",front,top,icp,1,1,2,"), std::string::npos) << rig;
  EXPECT_NE(rig.find(",top,all,icp,1,1,2,"), std::string::npos) << rig;
}

}  // namespace
