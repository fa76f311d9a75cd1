#include "block_schedule.hpp"

#include <cstring>

namespace granary::sim::detail {

core::LidarPoint* BlockChain::place(std::size_t b, std::size_t count, bool& in_place) {
  const std::size_t start = b == 0 ? 0 : links_[b - 1].end.load(std::memory_order_seq_cst);
  in_place = start != kUnknown;
  if (!in_place) {
    links_[b - 1].next_count = count;
    return points_ + slot(b);
  }
  links_[b].end.store(start + count, std::memory_order_seq_cst);
  return points_ + start;
}

void BlockChain::written(std::size_t b, bool in_place) {
  if (in_place) {
    settle_from(b + 1);
    return;
  }
  Link& before = links_[b - 1];
  before.next_state.store(kWaiting, std::memory_order_seq_cst);
  // Its predecessor may have published its end since place(), and found b still running.
  if (before.end.load(std::memory_order_seq_cst) != kUnknown) settle_from(b);
}

void BlockChain::settle_from(std::size_t b) {
  for (; b < blocks_; ++b) {
    Link& before = links_[b - 1];
    // A plain load first: the exchange that published b - 1's end already ordered it.
    if (before.next_state.load(std::memory_order_seq_cst) != kWaiting) return;
    int expected = kWaiting;
    if (!before.next_state.compare_exchange_strong(expected, kClaimed, std::memory_order_seq_cst)) return;
    const std::size_t start = before.end.load(std::memory_order_acquire);
    if (start != slot(b)) {
      std::memmove(static_cast<void*>(points_ + start), points_ + slot(b),
                   before.next_count * sizeof(core::LidarPoint));
    }
    links_[b].end.store(start + before.next_count, std::memory_order_seq_cst);
  }
}

}  // namespace granary::sim::detail
