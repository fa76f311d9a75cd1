// Internal: a parallel sum whose result does not depend on the thread count. The range is cut
// into chunks of a fixed size, each chunk is summed in order, and the chunk sums are added in
// order, unlike tbb::parallel_reduce, whose split and join points depend on scheduling.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace granary::registration::detail {

inline constexpr std::size_t kSumChunk = 256;

// add(i, partial) adds item i into partial; Sum needs a value-initialised zero and +=.
template <class Sum, class Add>
Sum chunked_sum(std::size_t n, Add&& add) {
  const std::size_t chunks = (n + kSumChunk - 1) / kSumChunk;
  std::vector<Sum> partial(chunks);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1), [&](const auto& range) {
    for (std::size_t c = range.begin(); c != range.end(); ++c) {
      const std::size_t end = std::min(n, (c + 1) * kSumChunk);
      for (std::size_t i = c * kSumChunk; i < end; ++i) add(i, partial[c]);
    }
  });
  Sum total{};
  for (const Sum& p : partial) total += p;
  return total;
}

}  // namespace granary::registration::detail
