// The part of the casting loop's packet path that its AVX-512 build shares: the scan's constants,
// one packet's lanes, and the dropout's power series. Deliberately free of Eigen, PCL and Embree
// headers: packet_physics_avx512.cpp is compiled for AVX-512, and an inline function it
// instantiated from a shared header could be the copy the linker keeps for every other file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "granary/sim/lidar_physics.hpp"

namespace granary::sim {
struct FaceRecord;
}

// Marks a function that GCC builds for AVX-512 inside a file built for baseline x86-64, to be
// called only where detail::avx512_path_available(); elsewhere it is a plain second copy, never
// chosen.
#if defined(__x86_64__) && defined(__GNUC__)
#define GRANARY_AVX512_TARGET __attribute__((target("avx512f,avx512dq,avx512bw,avx512vl")))
#else
#define GRANARY_AVX512_TARGET
#endif

namespace granary::sim::detail {

constexpr int kPacket = 16;

// Random draws per beam, each a fixed slot of the beam's counter range: a beam's randomness is a
// function of (seed, beam index) only.
constexpr std::uint64_t kSlots = 16;
enum Slot : std::uint64_t { kNoise = 0, kDropout = 3, kJitter1 = 6, kJitter2 = 7, kDustHit = 8, kDustRange = 9 };

struct ScanSetup;
struct PacketLanes;

// Where a block's points go in the scan. Called once a block, with its point count, before any
// point is written; returns where to write them (room for exactly `count` LidarPoints). Blocks
// on other threads may be writing just before and after that room.
struct BlockPlacer {
  unsigned char* (*place)(void* context, std::size_t count);
  void* context;
  const void* ahead;  // memory place() will read, or null: worth prefetching a little before
  unsigned char* operator()(std::size_t count) const { return place(context, count); }
  void prefetch() const {
    if (ahead != nullptr) __builtin_prefetch(ahead);
  }
};

// A traced block's points, written where `placer` says.
using PacketPoints = void (*)(const ScanSetup& s, const PacketLanes& lanes, const BlockPlacer& placer);

// Everything constant over one scan, precomputed for the beam loop.
struct ScanSetup {
  const LidarPhysics* physics;
  const FaceRecord* faces;
  // Reflectivity by label; entry kMaxClasses for labels beyond the classes, then padding to 32
  // (the AVX-512 path looks labels up with one two-table permute).
  alignas(64) float reflectivity[32];
  float max_range_sq_per_signal;  // max_range^2 / reference reflectivity
  float cap_sq;
  float cap;
  float min_range;
  float far;
  int subrays;
  float cone_cos, cone_sin;
  bool jitter;
  float jitter_sigma;  // rad
  bool dust;
  bool dropout;  // physics->dropout, one load away in the echo loops instead of two
  bool noisy;
  float sigma0, sigma_per_m;   // range noise sigma(r) = sigma0 + sigma_per_m * r
  int echoes_per_beam;         // output slots per beam
  bool single_echo;            // no sub-rays, no dust: the fast path
  PacketPoints packet_points;  // its implementation: single_echo_points or its AVX-512 twin
  std::uint64_t seed;
  const float* normal_pairs;  // random.hpp's normal_quantile_pairs()
};

// The dropout's loss probability 0.5^S for a signal margin S in [1, 40], in single precision:
// 2^-floor(S) times 2^-0.5 times e^y, y = -(frac(S) - 0.5) ln 2 in [-0.35, 0.35], e^y by its
// Taylor series to the 7th power (truncation below 1e-8, under the float's own rounding). Only
// multiplies and adds, so the AVX-512 path computes the same float.
namespace half_power_terms {
constexpr float kLn2 = 0.693147182f;
constexpr float kSqrtHalf = 0.707106781f;
constexpr int kDegree = 7;
inline constexpr float kInverseFactorial[kDegree + 1] = {1.0f,      1.0f,       1.0f / 2,   1.0f / 6,
                                                         1.0f / 24, 1.0f / 120, 1.0f / 720, 1.0f / 5040};
}  // namespace half_power_terms

// Dropout draws only where the signal margin (r_max / r)^2 is below this: beyond, the loss
// probability 0.5^margin is under 1e-12.
constexpr float kDropoutMarginLimit = 40.0f;

// random.hpp's kNormalCells, for the file that cannot include it (packet_physics.cpp asserts it).
constexpr int kQuantileCells = 4096;

// The most beams the casting loop hands over at once (sixteen BeamGenerator blocks, asserted there).
constexpr int kMaxBlockBeams = 8192;

// A block's scratch arrays, carved one after another out of one buffer of the thread's own (on
// the heap: at kMaxBlockBeams a block's arrays are too large for a small stack): first the
// block's beams and hits, then what its physics keeps. A block of n beams packs each array into
// n beams' worth, rounded up to a packet and a cache line, so a small block touches as few
// lines, and L2 sets, as arrays on its stack would.
class BlockCarver {
 public:
  // The carving for a block of `beams` (at most kMaxBlockBeams) out of `buffer`, `bytes` long.
  BlockCarver(unsigned char* buffer, std::size_t bytes, std::size_t beams)
      : at_(buffer), end_(buffer + bytes), lanes_((beams + kPacket - 1) / kPacket * kPacket) {}
  // The next array, 64-byte aligned: one T a beam, readable up to the next multiple of kPacket.
  template <class T>
  T* take() {
    return carve<T>(lanes_);
  }
  // The next array of one T a packet.
  template <class T>
  T* take_per_packet() {
    return carve<T>(lanes_ / kPacket);
  }
  // What is left of the buffer, for the physics' own carving.
  unsigned char* rest() const { return at_; }
  std::size_t rest_bytes() const { return static_cast<std::size_t>(end_ - at_); }
  static constexpr std::size_t bytes_for(std::size_t bytes) { return (bytes + 63) / 64 * 64; }

 private:
  template <class T>
  T* carve(std::size_t count) {
    T* array = reinterpret_cast<T*>(at_);
    at_ += bytes_for(count * sizeof(T));
    if (at_ > end_) std::abort();  // the buffer's size is wrong: a programming error
    return array;
  }
  unsigned char* at_;
  unsigned char* end_;
  std::size_t lanes_;
};

// The room a block's physics carves after its beams and hits: four 4-byte arrays a beam (the
// AVX-512 stages' signal, reach, range and face record; the portable path's range, signal, face,
// advance) and eight bytes a packet.
constexpr std::size_t kPhysicsScratchBytes =
    4 * BlockCarver::bytes_for(kMaxBlockBeams * 4) + BlockCarver::bytes_for(kMaxBlockBeams / kPacket * 8);

// A traced block of beams: Embree's lanes (SoA) and the beams' sensor-frame directions, times and
// rings, every array readable up to the next multiple of kPacket past n.
struct PacketLanes {
  const float* tfar;
  const float* ng_x;  // Embree's geometric normal of the face hit (not unit)
  const float* ng_y;
  const float* ng_z;
  const float* dir_x;  // the traced (world) direction, unit

  const float* dir_y;
  const float* dir_z;
  const unsigned* geom_id;
  const unsigned* prim_id;
  const float* dx;
  const float* dy;
  const float* dz;
  const float* time;
  const std::uint16_t* ring;
  std::size_t first;          // the block's first beam index in the scan
  int n;                      // beams, at most kMaxBlockBeams
  unsigned char* scratch;     // room for the physics' own arrays (BlockCarver), at least
  std::size_t scratch_bytes;  // kPhysicsScratchBytes long
};

// Embree's RTC_INVALID_GEOMETRY_ID (packet_physics.cpp asserts it): a lane that hit nothing.
constexpr unsigned kNoHit = 0xffffffffu;

// A LidarPoint as the AVX-512 path writes it: x y z intensity | ring time label plane_id, the
// 16-bit ring and label zero-extended to 32 bits.
constexpr std::size_t kPointBytes = 32;

// The common case (one ray and at most one echo per beam) straight from a traced block to
// points: counts the returning beams, asks `placer` where their points go, writes them there in
// beam order and nowhere else. The portable path, and the same on AVX-512 (AVX512F/DQ/BW/VL), to
// be called only where avx512_path_available().
void single_echo_points(const ScanSetup& s, const PacketLanes& lanes, const BlockPlacer& placer);
void single_echo_points_avx512(const ScanSetup& s, const PacketLanes& lanes, const BlockPlacer& placer);
// Built with the AVX-512 path and running on a CPU (and OS) that has it.
bool avx512_path_available();

}  // namespace granary::sim::detail
