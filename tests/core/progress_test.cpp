// What a long run reports as it goes: the line a terminal shows, and the counts a stage hears
// when its items finish on several threads.
#include "granary/core/progress.hpp"

#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

namespace granary::core {
namespace {

TEST(ProgressLine, ShowsTheBarTheCountAndOnlyThenTheRateAndTheTimeLeft) {
  EXPECT_EQ(progress_line("registrations", 0, 12, 0.0), "[" + std::string(30, ' ') + "] 0/12 registrations");
  EXPECT_EQ(progress_line("registrations", 3, 12, 2.0),
            "[" + std::string(7, '#') + std::string(23, ' ') + "] 3/12 registrations, 1.50/s, ETA 6 s");
  // Finished: no time left to guess.
  EXPECT_EQ(progress_line("trials", 12, 12, 8.0), "[" + std::string(30, '#') + "] 12/12 trials");
  // A stage with nothing to do is complete.
  EXPECT_EQ(progress_line("pairs scored", 0, 0, 0.0), "[" + std::string(30, '#') + "] 0/0 pairs scored");
}

TEST(StageProgress, ReportsTheStartThenEveryItemOnceInOrderFromManyThreads) {
  struct Report {
    std::string stage;
    std::size_t done;
    std::size_t total;
  };
  std::vector<Report> reports;  // the reports are serialised: no lock needed here
  const ProgressFn record = [&](const std::string& stage, std::size_t done, std::size_t total) {
    reports.push_back({stage, done, total});
  };
  const std::size_t threads = 4, per_thread = 250, total = threads * per_thread;
  {
    StageProgress stage(record, "items", total);
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < threads; ++t) {
      pool.emplace_back([&] {
        for (std::size_t i = 0; i < per_thread; ++i) stage.tick();
      });
    }
    for (auto& t : pool) t.join();
  }
  ASSERT_EQ(reports.size(), total + 1);
  for (std::size_t k = 0; k < reports.size(); ++k) {
    EXPECT_EQ(reports[k].stage, "items");
    EXPECT_EQ(reports[k].total, total);
    EXPECT_EQ(reports[k].done, k);  // 0 at the start, then one more each time
  }
}

TEST(StageProgress, WithoutACallbackReportsNothingAndNeverCountsPastTheTotal) {
  EXPECT_NO_THROW({
    StageProgress silent(ProgressFn{}, "items", 1);
    silent.tick();
  });
  std::vector<std::size_t> done;
  StageProgress stage([&](const std::string&, std::size_t d, std::size_t) { done.push_back(d); }, "items", 2);
  for (int i = 0; i < 3; ++i) stage.tick();  // one more than announced
  EXPECT_EQ(done, (std::vector<std::size_t>{0, 1, 2, 2}));
}

}  // namespace
}  // namespace granary::core
