// One scan pattern's beams by index, behind BeamGenerator: a generator per pattern
// (beam_generator_spinning.cpp, beam_generator_risley.cpp, beam_generator_table.cpp), each
// built once a frame and asked for one block of beams at a time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "granary/sim/lidar_model.hpp"

namespace granary::sim::detail {

class PatternBeams {
 public:
  virtual ~PatternBeams() = default;
  // The beams the pattern fires in the window, in scan order.
  virtual std::size_t size() const = 0;
  // Beams [first, first + count) into SoA arrays, as BeamGenerator::generate.
  virtual void generate(std::size_t first, int count, float* dx, float* dy, float* dz, float* time_s,
                        std::uint16_t* ring) const = 0;
};

// The generators, for a model that validates; `avx512`: their AVX-512 builds where they have
// one (the same floats as without). Each keeps a reference to its pattern, which must outlive it.
std::unique_ptr<PatternBeams> spinning_beams(const SpinningPattern& pattern, const AzimuthWindow& window, bool avx512);
std::unique_ptr<PatternBeams> risley_beams(const RisleyPattern& pattern, const AzimuthWindow& window, bool avx512);
std::unique_ptr<PatternBeams> table_beams(const TablePattern& pattern, const AzimuthWindow& window);

}  // namespace granary::sim::detail
