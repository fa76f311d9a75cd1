// A table's beams (a pattern read from a CSV): the rows inside the integration time and window.
#include <cmath>
#include <vector>

#include "beam_pattern.hpp"

namespace granary::sim::detail {
namespace {

class TableBeams final : public PatternBeams {
 public:
  TableBeams(const TablePattern& pattern, const AzimuthWindow& window) : pattern_(pattern) {
    const auto& t = pattern;
    for (std::size_t i = 0; i < t.directions.size(); ++i) {
      if (t.integration_time_s > 0 && t.time_s[i] >= t.integration_time_s) continue;
      if (!window.contains(std::atan2(t.directions[i].y(), t.directions[i].x()))) continue;
      index_.push_back(i);
    }
  }

  std::size_t size() const override { return index_.size(); }

  void generate(std::size_t first, int count, float* dx, float* dy, float* dz, float* time_s,
                std::uint16_t* ring) const override {
    for (int k = 0; k < count; ++k) {
      const std::size_t i = index_[first + k];
      dx[k] = pattern_.directions[i].x();
      dy[k] = pattern_.directions[i].y();
      dz[k] = pattern_.directions[i].z();
      time_s[k] = pattern_.time_s[i];
      ring[k] = pattern_.rings[i];
    }
  }

 private:
  const TablePattern& pattern_;
  std::vector<std::size_t> index_;  // the rows kept, in table order
};

}  // namespace

std::unique_ptr<PatternBeams> table_beams(const TablePattern& pattern, const AzimuthWindow& window) {
  return std::make_unique<TableBeams>(pattern, window);
}

}  // namespace granary::sim::detail
