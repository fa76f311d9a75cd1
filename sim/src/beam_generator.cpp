// BeamGenerator, the part every pattern shares: it validates the model, builds the pattern's own
// generator (beam_pattern.hpp) and hands each request for a block of beams to it.
#include <algorithm>
#include <vector>

#include "beam_pattern.hpp"
#include "granary/sim/lidar_model.hpp"
#include "packet_kernel.hpp"

namespace granary::sim {
namespace {

std::unique_ptr<const detail::PatternBeams> pattern_beams(const LidarModel& model, const AzimuthWindow& window,
                                                          bool avx512) {
  switch (model.pattern) {
    case ScanPattern::kSpinning:
      return detail::spinning_beams(model.spinning, window, avx512);
    case ScanPattern::kRisley:
      return detail::risley_beams(model.risley, window, avx512);
    default:
      return detail::table_beams(model.table, window);
  }
}

}  // namespace

BeamGenerator::BeamGenerator(const LidarModel& model, const AzimuthWindow& window, bool vectorised) {
  model.validate();
  pattern_ = pattern_beams(model, window, vectorised && detail::avx512_path_available());
  size_ = pattern_->size();
}

BeamGenerator::~BeamGenerator() = default;
BeamGenerator::BeamGenerator(BeamGenerator&&) noexcept = default;
BeamGenerator& BeamGenerator::operator=(BeamGenerator&&) noexcept = default;

void BeamGenerator::generate(std::size_t first, int count, float* dx, float* dy, float* dz, float* time_s,
                             std::uint16_t* ring) const {
  pattern_->generate(first, count, dx, dy, dz, time_s, ring);
}

std::vector<Beam> scan_beams(const LidarModel& model, const AzimuthWindow& window) {
  const BeamGenerator gen(model, window);
  std::vector<Beam> beams(gen.size());
  std::vector<float> dx(BeamGenerator::kBlock), dy(BeamGenerator::kBlock), dz(BeamGenerator::kBlock),
      t(BeamGenerator::kBlock);
  std::vector<std::uint16_t> ring(BeamGenerator::kBlock);
  for (std::size_t i = 0; i < gen.size(); i += BeamGenerator::kBlock) {
    const int n = static_cast<int>(std::min(BeamGenerator::kBlock, gen.size() - i));
    gen.generate(i, n, dx.data(), dy.data(), dz.data(), t.data(), ring.data());
    for (int k = 0; k < n; ++k) {
      beams[i + k].direction = Eigen::Vector3d(dx[k], dy[k], dz[k]).normalized();
      beams[i + k].ring = ring[k];
      beams[i + k].time_s = t[k];
    }
  }
  return beams;
}

}  // namespace granary::sim
