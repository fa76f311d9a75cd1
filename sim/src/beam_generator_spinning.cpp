// A spinning sensor's beams: one column of lasers a firing, the columns around the circle.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "beam_pattern.hpp"
#include "packet_kernel.hpp"

namespace granary::sim::detail {
namespace {

// A run of one column's lasers; the outputs never alias the tables, which lets the compiler
// vectorise it. Also built for AVX-512, as the Risley directions are.
__attribute__((always_inline)) inline void spinning_column(const float* __restrict laser_cos,
                                                           const float* __restrict laser_sin,
                                                           const std::uint16_t* __restrict laser_ring, float column_cos,
                                                           float column_sin, float time, int run, float* __restrict dx,
                                                           float* __restrict dy, float* __restrict dz,
                                                           float* __restrict time_s, std::uint16_t* __restrict ring) {
  for (int i = 0; i < run; ++i) {
    dx[i] = laser_cos[i] * column_cos;
    dy[i] = laser_cos[i] * column_sin;
    dz[i] = laser_sin[i];
    time_s[i] = time;
    ring[i] = laser_ring[i];
  }
}
void spinning_column_portable(const float* laser_cos, const float* laser_sin, const std::uint16_t* laser_ring,
                              float column_cos, float column_sin, float time, int run, float* dx, float* dy, float* dz,
                              float* time_s, std::uint16_t* ring) {
  spinning_column(laser_cos, laser_sin, laser_ring, column_cos, column_sin, time, run, dx, dy, dz, time_s, ring);
}
GRANARY_AVX512_TARGET void spinning_column_avx512(const float* laser_cos, const float* laser_sin,
                                                  const std::uint16_t* laser_ring, float column_cos, float column_sin,
                                                  float time, int run, float* dx, float* dy, float* dz, float* time_s,
                                                  std::uint16_t* ring) {
  spinning_column(laser_cos, laser_sin, laser_ring, column_cos, column_sin, time, run, dx, dy, dz, time_s, ring);
}

// Per-laser tables (cos and sin of the elevation, ring by elevation) and the columns in the window.
class SpinningBeams final : public PatternBeams {
 public:
  SpinningBeams(const SpinningPattern& pattern, const AzimuthWindow& window, bool avx512)
      : pattern_(pattern), avx512_(avx512) {
    const std::size_t lasers = pattern.elevations_rad.size();
    std::vector<std::size_t> order(lasers);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return pattern.elevations_rad[a] < pattern.elevations_rad[b];
    });
    laser_ring_.resize(lasers);
    for (std::size_t r = 0; r < lasers; ++r) laser_ring_[order[r]] = static_cast<std::uint16_t>(r);
    laser_cos_.reserve(lasers);
    laser_sin_.reserve(lasers);
    for (double e : pattern.elevations_rad) {
      laser_cos_.push_back(static_cast<float>(std::cos(e)));
      laser_sin_.push_back(static_cast<float>(std::sin(e)));
    }
    if (window.full()) {  // every column: columns_ stays empty
      size_ = static_cast<std::size_t>(pattern.columns) * lasers;
      return;
    }
    for (int c = 0; c < pattern.columns; ++c) {
      const double azimuth = 2 * core::kPi * c / pattern.columns;
      if (!window.contains(azimuth)) continue;
      columns_.push_back(c);
    }
    size_ = columns_.size() * lasers;
  }

  std::size_t size() const override { return size_; }

  // Column by column: each run of lasers is a loop the compiler vectorises.
  void generate(std::size_t first, int count, float* dx, float* dy, float* dz, float* time_s,
                std::uint16_t* ring) const override {
    const std::size_t lasers = laser_cos_.size();
    std::size_t column = first / lasers;
    std::size_t laser = first % lasers;
    for (int k = 0; k < count; ++column, laser = 0) {
      const int run = static_cast<int>(std::min<std::size_t>(lasers - laser, static_cast<std::size_t>(count - k)));
      // The column's angle here, not in the constructor: a frame's trigonometry then runs in its
      // blocks, on every thread, instead of before them on one.
      const int c = columns_.empty() ? static_cast<int>(column) : columns_[column];
      const double azimuth = 2 * core::kPi * c / pattern_.columns;
      const auto cc = static_cast<float>(std::cos(azimuth)), cs = static_cast<float>(std::sin(azimuth));
      const auto t = static_cast<float>(pattern_.period_s * c / pattern_.columns);
      const auto column_beams = avx512_ ? spinning_column_avx512 : spinning_column_portable;
      column_beams(laser_cos_.data() + laser, laser_sin_.data() + laser, laser_ring_.data() + laser, cc, cs, t, run,
                   dx + k, dy + k, dz + k, time_s + k, ring + k);
      k += run;
    }
  }

 private:
  const SpinningPattern& pattern_;
  bool avx512_;
  std::size_t size_ = 0;
  std::vector<int> columns_;  // the columns in the window; empty for the full circle: every column
  std::vector<float> laser_cos_, laser_sin_;
  std::vector<std::uint16_t> laser_ring_;
};

}  // namespace

std::unique_ptr<PatternBeams> spinning_beams(const SpinningPattern& pattern, const AzimuthWindow& window, bool avx512) {
  return std::make_unique<SpinningBeams>(pattern, window, avx512);
}

}  // namespace granary::sim::detail
