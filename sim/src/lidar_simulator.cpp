#include "granary/sim/lidar_simulator.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <memory>
#include <vector>

#include "block_schedule.hpp"
#include "block_trace.hpp"
#include "general_echo_path.hpp"
#include "granary/sim/random.hpp"

namespace granary::sim {
namespace {

using namespace detail;

// The thread's buffer for its blocks: their beams (dx dy dz time, ring), hits (nine arrays) and
// physics, about 570 KB at 8192 beams. Made on the thread's first block and kept for the next.
constexpr std::size_t kBlockScratchBytes =
    13 * BlockCarver::bytes_for(kMaxBlockBeams * 4) + BlockCarver::bytes_for(kMaxBlockBeams * 2) + kPhysicsScratchBytes;
unsigned char* block_scratch() {
  struct alignas(64) Buffer {
    unsigned char bytes[kBlockScratchBytes];
  };
  thread_local std::unique_ptr<Buffer> buffer;
  if (!buffer) buffer.reset(new Buffer);  // uninitialised: every array is written before it is read
  return buffer->bytes;
}

// The common case's tracing (a sensor standing still, no jitter, one ray a beam): the block's
// sensor-frame beams rotated into the world (R row-major, origin o), traced packet by packet,
// their hits kept. The rotation is the general echo path's (world_rays), operation for
// operation. Also built for AVX-512 (16 lanes a step instead of SSE2's 4) and chosen at run time;
// no contraction in this library, so the same floats either way.
__attribute__((always_inline)) inline void trace_still_block(const RayCaster& caster, const float* R, const float* o,
                                                             float far, const float* __restrict dx,
                                                             const float* __restrict dy, const float* __restrict dz,
                                                             int beams, RTCRayHit16& rh, BlockHits& hits) {
  // In locals: the packet's stores could otherwise alias them, which would keep the loop scalar.
  const float r00 = R[0], r01 = R[1], r02 = R[2], r10 = R[3], r11 = R[4], r12 = R[5], r20 = R[6], r21 = R[7],
              r22 = R[8];
  const float ox = o[0], oy = o[1], oz = o[2];
  for (int at = 0; at < beams; at += kPacket) {
    alignas(64) int valid[kPacket];
    alignas(64) float wx[kPacket], wy[kPacket], wz[kPacket];
    for (int k = 0; k < kPacket; ++k) {
      valid[k] = at + k < beams ? -1 : 0;
      wx[k] = r00 * dx[at + k] + r01 * dy[at + k] + r02 * dz[at + k];
      wy[k] = r10 * dx[at + k] + r11 * dy[at + k] + r12 * dz[at + k];
      wz[k] = r20 * dx[at + k] + r21 * dy[at + k] + r22 * dz[at + k];
    }
    for (int k = 0; k < kPacket; ++k) {
      rh.ray.org_x[k] = ox;
      rh.ray.org_y[k] = oy;
      rh.ray.org_z[k] = oz;
      rh.ray.dir_x[k] = wx[k];
      rh.ray.dir_y[k] = wy[k];
      rh.ray.dir_z[k] = wz[k];
      rh.ray.tfar[k] = far;
      rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
    }
    caster.intersect16(valid, rh);
    keep_hits(rh, hits, at);
  }
}
void trace_still_block_portable(const RayCaster& caster, const float* R, const float* o, float far, const float* dx,
                                const float* dy, const float* dz, int beams, RTCRayHit16& rh, BlockHits& hits) {
  trace_still_block(caster, R, o, far, dx, dy, dz, beams, rh, hits);
}
GRANARY_AVX512_TARGET void trace_still_block_avx512(const RayCaster& caster, const float* R, const float* o, float far,
                                                    const float* dx, const float* dy, const float* dz, int beams,
                                                    RTCRayHit16& rh, BlockHits& hits) {
  trace_still_block(caster, R, o, far, dx, dy, dz, beams, rh, hits);
}

// The block's beams (sensor frame), carved from `carve` and generated in the generator's own
// blocks; lanes past the last beam take a harmless unit direction.
BlockBeams generate_block_beams(const BeamGenerator& gen, std::size_t first_beam, std::size_t beams,
                                BlockCarver& carve) {
  const BlockBeams block{carve.take<float>(), carve.take<float>(), carve.take<float>(), carve.take<float>(),
                         carve.take<std::uint16_t>()};
  for (std::size_t k = 0; k < beams; k += BeamGenerator::kBlock) {
    gen.generate(first_beam + k, static_cast<int>(std::min(BeamGenerator::kBlock, beams - k)), block.dx + k,
                 block.dy + k, block.dz + k, block.time + k, block.ring + k);
  }
  for (std::size_t k = beams; k % kPacket != 0; ++k) {
    block.dx[k] = 1, block.dy[k] = 0, block.dz[k] = 0, block.time[k] = 0, block.ring[k] = 0;
  }
  return block;
}

// The still-sensor fast path's tracing, on AVX-512 where the request and the CPU allow.
void trace_still(const RayCaster& caster, const ScanRequest& request, const ScanSetup& s, const BlockBeams& block,
                 std::size_t beams, RTCRayHit16& rh, BlockHits& hits) {
  const Eigen::Matrix3f R = request.T_world_sensor.linear().cast<float>();
  const Eigen::Vector3f o = request.T_world_sensor.translation().cast<float>();
  const float rows[9] = {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)};
  const float origin[3] = {o.x(), o.y(), o.z()};
  const auto trace =
      request.simd == Simd::kAuto && avx512_path_available() ? trace_still_block_avx512 : trace_still_block_portable;
  trace(caster, rows, origin, s.far, block.dx, block.dy, block.dz, static_cast<int>(beams), rh, hits);
}

// A single-echo block's points, from its kept hits by the scan's packet path (packet_kernel.hpp).
void single_echo_block_points(const ScanSetup& s, const BlockBeams& block, const BlockHits& hits,
                              std::size_t first_beam, std::size_t beams, const BlockCarver& carve,
                              const BlockPlacer& placer) {
  placer.prefetch();  // the block is traced: its place is asked for within the microsecond
  const PacketLanes lanes{hits.t,       hits.ng_x,         hits.ng_y,  hits.ng_z,
                          hits.dir_x,   hits.dir_y,        hits.dir_z, hits.geom,
                          hits.prim,    block.dx,          block.dy,   block.dz,
                          block.time,   block.ring,        first_beam, static_cast<int>(beams),
                          carve.rest(), carve.rest_bytes()};
  s.packet_points(s, lanes, placer);
}

// Traces beams [first_beam, first_beam + beams) and writes their returns where `placer` says: by
// the still-sensor fast path (one ray and one echo a beam, no motion, no jitter) or the general
// echo path.
void trace_block(const RayCaster& caster, const BeamGenerator& gen, const ScanRequest& request, const ScanSetup& s,
                 std::size_t first_beam, std::size_t beams, const BlockPlacer& placer) {
  BlockCarver carve(block_scratch(), kBlockScratchBytes, beams);
  const BlockBeams block = generate_block_beams(gen, first_beam, beams, carve);
  // The ray fields Embree only reads once per block; tfar, geomID and the rays per packet.
  alignas(64) RTCRayHit16 rh;
  set_read_only_ray_fields<kPacket>(rh);
  // The single-echo path keeps each packet's hits for the block and turns them into points after
  // the block is traced: the packets' physics are independent, so the core overlaps them.
  BlockHits hits{carve.take<float>(), carve.take<float>(),    carve.take<float>(),
                 carve.take<float>(), carve.take<float>(),    carve.take<float>(),
                 carve.take<float>(), carve.take<unsigned>(), carve.take<unsigned>()};
  if (!s.single_echo) {
    // The general path builds the block's points here, then copies them to their place.
    thread_local std::vector<core::LidarPoint> staged;
    staged.resize(beams * static_cast<std::size_t>(s.echoes_per_beam));
    const std::size_t count =
        trace_general_block(caster, request, s, block, first_beam, beams, rh, hits, staged.data());
    std::memcpy(static_cast<void*>(placer(count)), staged.data(), count * sizeof(core::LidarPoint));
    return;
  }
  if (!request.motion.moving() && !s.jitter) {
    trace_still(caster, request, s, block, beams, rh, hits);
  } else {
    trace_general_block(caster, request, s, block, first_beam, beams, rh, hits, nullptr);
  }
  single_echo_block_points(s, block, hits, first_beam, beams, carve, placer);
}

}  // namespace

bool avx512_available() { return avx512_path_available(); }

core::Scan simulate_scan(const RayCaster& caster, const scenes::Scene& scene, const ScanRequest& request) {
  core::Scan scan;
  simulate_scan_into(caster, scene, request, scan);
  return scan;
}

void simulate_scan_into(const RayCaster& caster, const scenes::Scene& /*scene*/, const ScanRequest& request,
                        core::Scan& scan) {
  const LidarModel& model = request.model;
  const BeamGenerator gen(model, request.window, request.simd == Simd::kAuto);  // validates the model
  const LidarPhysics& p = model.physics;

  ScanSetup s;
  s.physics = &p;
  s.faces = caster.faces().data();
  std::fill(std::begin(s.reflectivity), std::end(s.reflectivity), 0.5f);  // labels beyond the classes
  for (int c = 0; c < kMaxClasses; ++c) s.reflectivity[c] = static_cast<float>(p.reflectivity[c]);
  s.max_range_sq_per_signal = static_cast<float>(p.max_range_m * p.max_range_m / p.max_range_reflectivity);
  s.cap = static_cast<float>(p.range_cap_m);
  s.cap_sq = s.cap * s.cap;
  s.min_range = static_cast<float>(p.min_range_m);
  s.noisy = p.range_noise_sigma_m > 0 || p.range_noise_per_m > 0;
  s.sigma0 = static_cast<float>(p.range_noise_sigma_m);
  s.sigma_per_m = static_cast<float>(p.range_noise_per_m);
  s.jitter_sigma = static_cast<float>(p.angular_jitter_sigma_rad);
  const double sigma_cap = p.range_noise_sigma_m + p.range_noise_per_m * p.range_cap_m;
  s.far = static_cast<float>(p.range_cap_m + 5.0 * sigma_cap);  // noise may bring a return back inside
  s.subrays = p.beam_divergence_rad > 0 ? p.divergence_subrays : 1;
  s.cone_cos = static_cast<float>(std::cos(p.beam_divergence_rad / 2));
  s.cone_sin = static_cast<float>(std::sin(p.beam_divergence_rad / 2));
  s.jitter = p.angular_jitter_sigma_rad > 0;
  s.dust = p.dust_rate_per_m > 0;
  s.dropout = p.dropout;
  s.echoes_per_beam = (s.subrays > 1 || s.dust) ? p.max_returns : 1;
  s.single_echo = s.subrays == 1 && !s.dust;
  s.packet_points =
      request.simd == Simd::kAuto && avx512_path_available() ? single_echo_points_avx512 : single_echo_points;
  s.seed = request.noise_seed;
  s.normal_pairs = normal_quantile_pairs();

  const std::size_t beams = caster.faces().empty() ? 0 : gen.size();  // an empty scene: nothing to hit
  const int workers = std::max(1, tbb::this_task_arena::max_concurrency());
  const BlockLayout layout(beams, static_cast<std::size_t>(workers));
  // Growing from the previous frame's size initialises only the new tail.
  scan.points.resize(beams * s.echoes_per_beam);
  // Blocks are taken in scan order, one at a time, by as many workers as the arena has.
  BlockChain chain(layout, scan.points.data(), s.echoes_per_beam);
  std::atomic<std::size_t> next_block{0};
  tbb::parallel_for(
      tbb::blocked_range<int>(0, workers, 1),
      [&](const tbb::blocked_range<int>&) {
        for (std::size_t b = next_block.fetch_add(1); b < layout.blocks; b = next_block.fetch_add(1)) {
          BlockTurn turn(chain, b);
          trace_block(caster, gen, request, s, layout.first(b), layout.size(b), turn.placer());
          turn.done();
        }
      },
      tbb::simple_partitioner());
  const std::size_t size = chain.size();
  scan.points.resize(size);
  scan.width = static_cast<std::uint32_t>(size);
  scan.height = 1;
  scan.is_dense = true;
}

}  // namespace granary::sim
