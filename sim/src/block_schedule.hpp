// How a frame's beams are cut into blocks of parallel work (BlockLayout) and how each block's
// points find their place in the scan, right after the block before (BlockChain, BlockTurn).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <limits>
#include <memory>

#include "granary/core/lidar_point.hpp"
#include "granary/sim/lidar_model.hpp"
#include "packet_kernel.hpp"

namespace granary::sim::detail {

// The unit of parallel work, and of placement in the scan: four generator blocks, 2048 beams, up
// to sixteen in a large frame (BlockLayout). Each handoff between threads (taking a block,
// reading where the one before ends) moves a cache line from the other core (docs/benchmarks.md,
// "Machine and load"), so fewer, larger blocks scale better.
constexpr std::size_t kBlockBeams = 4 * BeamGenerator::kBlock;
static_assert(kMaxBlockBeams % kBlockBeams == 0 && kBlockBeams % kPacket == 0 &&
              kBlockBeams % BeamGenerator::kBlock == 0);

// A frame's blocks, in scan order.
// - The bulk in blocks of 2048 beams, or on several workers of 4096 or 8192: the largest that
//   still leaves every worker 16 of them. A large frame then hands over between threads a quarter
//   as often. One worker hands nothing over and keeps 2048, a quarter of the arrays in its L2.
// - The last workers x that many beams in generator blocks of 512. The thread that takes the last
//   block keeps the others waiting until it is done; a quarter of the block is a quarter of that
//   wait.
// Every boundary is a multiple of 512, so the beams, and the scan, are the same whatever the
// layout, and so whatever the workers. What each choice gained is in docs/benchmarks.md.
struct BlockLayout {
  static constexpr std::size_t kTailBlock = BeamGenerator::kBlock;
  static constexpr std::size_t kBlocksPerWorker = 16;
  std::size_t beams, block, head, big, blocks;  // head: the beams in blocks of `block`, `big` of them
  BlockLayout(std::size_t beams_in, std::size_t workers) : beams(beams_in), block(kBlockBeams) {
    while (workers > 1 && 2 * block <= kMaxBlockBeams && beams >= 2 * block * kBlocksPerWorker * workers) block *= 2;
    head = (beams - std::min(beams, workers * block)) / kTailBlock * kTailBlock;
    big = (head + block - 1) / block;
    blocks = big + (beams - head + kTailBlock - 1) / kTailBlock;
  }
  std::size_t first(std::size_t b) const { return b < big ? b * block : head + (b - big) * kTailBlock; }
  std::size_t size(std::size_t b) const {
    return b < big ? std::min(block, head - first(b)) : std::min(kTailBlock, beams - first(b));
  }
};

// Each block's place in the scan: right after the block before it. A block that knows where its
// predecessor ends when it has counted its own points (on one thread, always) publishes its own
// end at once and writes its points in place. One that does not writes them into its own slot
// (from its first beam's first echo on, past every earlier block's place) and waits there to be
// moved into place by whichever thread first finds its predecessor's end published, itself
// included. No thread ever waits for another, and every point is written at most twice.
//
// Block b's link holds its end and whether block b + 1 waits in its slot: the thread that
// publishes b's end then checks on b + 1 in the same cache line, and the common path (in place)
// takes one lock-free read of another thread's line and one exchange on its own.
class BlockChain {
 public:
  BlockChain(const BlockLayout& layout, core::LidarPoint* points, std::size_t echoes_per_beam)
      : layout_(layout), blocks_(layout.blocks), echoes_(echoes_per_beam), points_(points), links_(new Link[blocks_]) {}
  // Where block b writes its `count` points; `in_place` tells written() which way it went.
  core::LidarPoint* place(std::size_t b, std::size_t count, bool& in_place);
  // Block b's points are written where place() said.
  void written(std::size_t b, bool in_place);
  // The line place(b) reads: the one before's link, written by another thread.
  const void* read_by_place(std::size_t b) const { return b == 0 ? nullptr : &links_[b - 1]; }
  // The points in place, once every block is written.
  std::size_t size() const { return blocks_ == 0 ? 0 : links_[blocks_ - 1].end.load(std::memory_order_acquire); }

 private:
  static constexpr std::size_t kUnknown = std::numeric_limits<std::size_t>::max();
  enum State : int { kRunning, kWaiting, kClaimed };
  struct alignas(64) Link {
    std::atomic<std::size_t> end{kUnknown};  // this block's end, once known
    std::atomic<int> next_state{kRunning};   // the next block's
    std::size_t next_count = 0;              // the next block's points, written before it waits
  };
  // Block b - 1's end is published: moves b into place if it is waiting in its slot, then its
  // successors while they are too. A block still running places itself.
  void settle_from(std::size_t b);
  std::size_t slot(std::size_t b) const { return layout_.first(b) * echoes_; }
  const BlockLayout& layout_;
  std::size_t blocks_, echoes_;
  core::LidarPoint* points_;
  std::unique_ptr<Link[]> links_;
};

// One block's turn in the chain: placer() is what the block's tracing asks where its points go,
// done() tells the chain they are written.
class BlockTurn {
 public:
  BlockTurn(BlockChain& chain, std::size_t block) : chain_(&chain), block_(block) {}
  BlockPlacer placer() { return {&BlockTurn::place, this, chain_->read_by_place(block_)}; }
  void done() { chain_->written(block_, in_place_); }

 private:
  static unsigned char* place(void* turn, std::size_t count) {
    auto* t = static_cast<BlockTurn*>(turn);
    return reinterpret_cast<unsigned char*>(t->chain_->place(t->block_, count, t->in_place_));
  }
  BlockChain* chain_;
  std::size_t block_;
  bool in_place_ = false;
};

}  // namespace granary::sim::detail
