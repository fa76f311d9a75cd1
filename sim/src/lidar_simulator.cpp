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
#include <stdexcept>
#include <vector>

#include "granary/sim/random.hpp"
#include "block_schedule.hpp"
#include "return_physics.hpp"
#include "granary/core/units.hpp"

namespace granary::sim {
namespace {

using namespace detail;

constexpr int kMaxSubrays = 16;

struct Echo {
  float range_m;  // true range along the beam
  int face;       // -1: dust
  float cos_incidence;
};

// Any two unit vectors completing d to an orthonormal basis.
inline void basis_of(float dx, float dy, float dz, float e1[3], float e2[3]) {
  float ax = 0, ay = 0, az = 1;
  if (std::abs(dz) > 0.9f) ax = 1, az = 0;
  e1[0] = dy * az - dz * ay;
  e1[1] = dz * ax - dx * az;
  e1[2] = dx * ay - dy * ax;
  const float n = 1.0f / std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  e1[0] *= n, e1[1] *= n, e1[2] *= n;
  e2[0] = dy * e1[2] - dz * e1[1];
  e2[1] = dz * e1[0] - dx * e1[2];
  e2[2] = dx * e1[1] - dy * e1[0];
}

// Sub-ray hits of one beam -> its echoes, by the return rule; clusters of hits farther apart
// than echo_separation_m are separate echoes when the sensor keeps more than one.
int combine_subrays(const ScanSetup& s, const float* range, const int* face, const float* cosi, int n, Echo* out) {
  int order[kMaxSubrays];
  int hits = 0;
  for (int i = 0; i < n; ++i) {
    if (face[i] < 0) continue;
    int j = hits++;
    while (j > 0 && range[order[j - 1]] > range[i]) {
      order[j] = order[j - 1];
      --j;
    }
    order[j] = i;
  }
  if (hits == 0) return 0;
  const LidarPhysics& p = *s.physics;
  auto reduce = [&](int begin, int end) {
    int strongest = order[begin];
    double best = -1.0;
    double sum = 0.0;
    for (int j = begin; j < end; ++j) {
      const int i = order[j];
      const double power = echo_signal(s, face[i], cosi[i]) / (range[i] * range[i]);
      if (power > best) best = power, strongest = i;
      sum += range[i];
    }
    Echo e{range[strongest], face[strongest], cosi[strongest]};
    if (p.return_rule == ReturnRule::kFirst) e = {range[order[begin]], face[order[begin]], cosi[order[begin]]};
    if (p.return_rule == ReturnRule::kMean) e.range_m = static_cast<float>(sum / (end - begin));
    return e;
  };
  if (p.max_returns == 1) {
    out[0] = reduce(0, hits);
    return 1;
  }
  int starts[kMaxSubrays + 1];
  int clusters = 0;
  starts[clusters++] = 0;
  for (int j = 1; j < hits; ++j) {
    if (range[order[j]] - range[order[j - 1]] > p.echo_separation_m) starts[clusters++] = j;
  }
  starts[clusters] = hits;
  int echoes = 0;
  out[echoes++] = reduce(starts[0], starts[1]);  // first
  if (clusters >= 3 && p.max_returns >= 3) out[echoes++] = reduce(starts[1], starts[2]);
  if (clusters >= 2) out[echoes++] = reduce(starts[clusters - 1], starts[clusters]);  // last
  return echoes;
}

// A traced block's hits, kept for the single-echo path's physics (its PacketLanes).
struct BlockHits {
  float *t, *ng_x, *ng_y, *ng_z, *dir_x, *dir_y, *dir_z;
  unsigned *geom, *prim;
};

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

// Keeps the hits of the packet at beam `at` of the block.
__attribute__((always_inline)) inline void keep_hits(const RTCRayHit16& rh, BlockHits& hits, int at) {
  std::memcpy(hits.t + at, rh.ray.tfar, sizeof(rh.ray.tfar));
  std::memcpy(hits.ng_x + at, rh.hit.Ng_x, sizeof(rh.hit.Ng_x));
  std::memcpy(hits.ng_y + at, rh.hit.Ng_y, sizeof(rh.hit.Ng_y));
  std::memcpy(hits.ng_z + at, rh.hit.Ng_z, sizeof(rh.hit.Ng_z));
  std::memcpy(hits.dir_x + at, rh.ray.dir_x, sizeof(rh.ray.dir_x));
  std::memcpy(hits.dir_y + at, rh.ray.dir_y, sizeof(rh.ray.dir_y));
  std::memcpy(hits.dir_z + at, rh.ray.dir_z, sizeof(rh.ray.dir_z));
  std::memcpy(hits.geom + at, rh.hit.geomID, sizeof(rh.hit.geomID));
  std::memcpy(hits.prim + at, rh.hit.primID, sizeof(rh.hit.primID));
}

// The common case's tracing (a sensor standing still, no jitter, one ray a beam): the block's
// sensor-frame beams rotated into the world (R row-major, origin o), traced packet by packet,
// their hits kept. The rotation is the general loop's, operation for operation. Also built for
// AVX-512 (16 lanes a step instead of SSE2's 4) and chosen at run time; no contraction in this
// library, so the same floats either way.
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
GRANARY_AVX512_TARGET void trace_still_block_avx512(const RayCaster& caster, const float* R, const float* o,
                                                    float far, const float* dx, const float* dy, const float* dz,
                                                    int beams, RTCRayHit16& rh, BlockHits& hits) {
  trace_still_block(caster, R, o, far, dx, dy, dz, beams, rh, hits);
}

// Traces beams [first, first + count) and writes their returns where `placer` says.
void trace_block(const RayCaster& caster, const BeamGenerator& gen, const ScanRequest& request, const ScanSetup& s,
                 std::size_t first_beam, std::size_t beams, const BlockPlacer& placer) {
  const LidarPhysics& p = *s.physics;
  const Eigen::Matrix3f R = request.T_world_sensor.linear().cast<float>();
  const Eigen::Vector3f o = request.T_world_sensor.translation().cast<float>();
  const bool moving = request.motion.moving();
  const Eigen::Isometry3d T_sensor_base = request.T_base_sensor.inverse();

  // The block's beams (sensor frame); a packet reads its lanes in place. Lanes past the block's
  // last beam get a harmless unit direction.
  BlockCarver carve(block_scratch(), kBlockScratchBytes, beams);
  float* const block_dx = carve.take<float>();
  float* const block_dy = carve.take<float>();
  float* const block_dz = carve.take<float>();
  float* const block_tm = carve.take<float>();
  std::uint16_t* const block_ring = carve.take<std::uint16_t>();
  for (std::size_t k = 0; k < beams; k += BeamGenerator::kBlock) {  // the generator's own blocks
    gen.generate(first_beam + k, static_cast<int>(std::min(BeamGenerator::kBlock, beams - k)), block_dx + k,
                 block_dy + k, block_dz + k, block_tm + k, block_ring + k);
  }
  for (std::size_t k = beams; k % kPacket != 0; ++k) {
    block_dx[k] = 1, block_dy[k] = 0, block_dz[k] = 0, block_tm[k] = 0, block_ring[k] = 0;
  }
  // The ray fields Embree only reads once per block; tfar, geomID and the rays per packet.
  alignas(64) RTCRayHit16 rh;
  alignas(64) int valid[kPacket];
  set_read_only_ray_fields<kPacket>(rh);
  float wx[kPacket], wy[kPacket], wz[kPacket], ox[kPacket], oy[kPacket], oz[kPacket];
  float e1[kPacket][3], e2[kPacket][3];
  float hit_range[kPacket][kMaxSubrays], hit_cos[kPacket][kMaxSubrays];
  int hit_face[kPacket][kMaxSubrays];
  // The general path builds the block's points here, then copies them to their place.
  thread_local std::vector<core::LidarPoint> staged;
  if (!s.single_echo) staged.resize(beams * static_cast<std::size_t>(s.echoes_per_beam));
  core::LidarPoint* const out = staged.data();
  core::LidarPoint* write = out;
  // The single-echo path keeps each packet's hits for the block and turns them into points after
  // the block is traced: the packets' physics are independent, so the core overlaps them.
  BlockHits hits{carve.take<float>(), carve.take<float>(),    carve.take<float>(),
                 carve.take<float>(), carve.take<float>(),    carve.take<float>(),
                 carve.take<float>(), carve.take<unsigned>(), carve.take<unsigned>()};
  const auto single_echo_points = [&] {
    placer.prefetch();  // the block is traced: its place is asked for within the microsecond
    const PacketLanes block{hits.t,     hits.ng_x, hits.ng_y, hits.ng_z, hits.dir_x, hits.dir_y, hits.dir_z, hits.geom,
                            hits.prim,  block_dx,  block_dy,  block_dz,  block_tm,   block_ring, first_beam,
                            static_cast<int>(beams), carve.rest(), carve.rest_bytes()};
    s.packet_points(s, block, placer);
  };
  if (s.single_echo && !moving && !s.jitter) {
    const float rows[9] = {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)};
    const float origin[3] = {o.x(), o.y(), o.z()};
    const auto trace = request.simd == Simd::kAuto && avx512_path_available() ? trace_still_block_avx512
                                                                               : trace_still_block_portable;
    trace(caster, rows, origin, s.far, block_dx, block_dy, block_dz, static_cast<int>(beams), rh, hits);
    single_echo_points();
    return;
  }

  for (std::size_t first = first_beam; first < first_beam + beams; first += kPacket) {
    const int n = static_cast<int>(std::min<std::size_t>(kPacket, first_beam + beams - first));
    const std::size_t at = first - first_beam;
    const float* dx = block_dx + at;
    const float* dy = block_dy + at;
    const float* dz = block_dz + at;
    const float* tm = block_tm + at;
    const std::uint16_t* ring = block_ring + at;
    for (int k = 0; k < kPacket; ++k) valid[k] = k < n ? -1 : 0;

    // Beam directions and origins in the world, at each beam's firing time when moving.
    if (!moving) {
      for (int k = 0; k < kPacket; ++k) {
        wx[k] = R(0, 0) * dx[k] + R(0, 1) * dy[k] + R(0, 2) * dz[k];
        wy[k] = R(1, 0) * dx[k] + R(1, 1) * dy[k] + R(1, 2) * dz[k];
        wz[k] = R(2, 0) * dx[k] + R(2, 1) * dy[k] + R(2, 2) * dz[k];
        ox[k] = o.x(), oy[k] = o.y(), oz[k] = o.z();
      }
    } else {
      for (int k = 0; k < kPacket; ++k) {
        const Eigen::Isometry3d T_world_sensor_t =
            request.T_world_sensor * T_sensor_base * request.motion.T_base0_base(tm[k]) * request.T_base_sensor;
        const Eigen::Vector3d w = T_world_sensor_t.linear() * Eigen::Vector3d(dx[k], dy[k], dz[k]);
        wx[k] = static_cast<float>(w.x()), wy[k] = static_cast<float>(w.y()), wz[k] = static_cast<float>(w.z());
        const Eigen::Vector3d t = T_world_sensor_t.translation();
        ox[k] = static_cast<float>(t.x()), oy[k] = static_cast<float>(t.y()), oz[k] = static_cast<float>(t.z());
      }
    }
    if (s.jitter || s.subrays > 1) {
      for (int k = 0; k < kPacket; ++k) basis_of(wx[k], wy[k], wz[k], e1[k], e2[k]);
    }
    if (s.jitter) {  // the beam goes astray; the sensor still reports its nominal direction
      for (int k = 0; k < n; ++k) {
        const std::uint64_t base = (first + k) * kSlots;
        const float g1 = s.jitter_sigma * fast_normalf(s.seed, base + kJitter1, s.normal_pairs);
        const float g2 = s.jitter_sigma * fast_normalf(s.seed, base + kJitter2, s.normal_pairs);
        float x = wx[k] + g1 * e1[k][0] + g2 * e2[k][0];
        float y = wy[k] + g1 * e1[k][1] + g2 * e2[k][1];
        float z = wz[k] + g1 * e1[k][2] + g2 * e2[k][2];
        const float inv = 1.0f / std::sqrt(x * x + y * y + z * z);
        wx[k] = x * inv, wy[k] = y * inv, wz[k] = z * inv;
      }
    }

    for (int sub = 0; sub < s.subrays; ++sub) {
      float cphi = 0, sphi = 0;
      if (sub > 0) {
        const double phi = 2 * core::kPi * (sub - 1) / (s.subrays - 1);
        cphi = static_cast<float>(std::cos(phi)) * s.cone_sin;
        sphi = static_cast<float>(std::sin(phi)) * s.cone_sin;
      }
      const float cc = sub > 0 ? s.cone_cos : 1.0f;
      for (int k = 0; k < kPacket; ++k) {
        float x = wx[k], y = wy[k], z = wz[k];
        if (sub > 0) {
          x = cc * x + cphi * e1[k][0] + sphi * e2[k][0];
          y = cc * y + cphi * e1[k][1] + sphi * e2[k][1];
          z = cc * z + cphi * e1[k][2] + sphi * e2[k][2];
        }
        rh.ray.org_x[k] = ox[k];
        rh.ray.org_y[k] = oy[k];
        rh.ray.org_z[k] = oz[k];
        rh.ray.dir_x[k] = x;
        rh.ray.dir_y[k] = y;
        rh.ray.dir_z[k] = z;
        rh.ray.tfar[k] = s.far;
        rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      }
      caster.intersect16(valid, rh);
      if (s.single_echo) {  // one ray, one echo per beam: keep the hit
        keep_hits(rh, hits, static_cast<int>(at));
        continue;
      }
      for (int k = 0; k < n; ++k) {
        if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) {
          hit_face[k][sub] = -1;
          continue;
        }
        hit_face[k][sub] = static_cast<int>(rh.hit.primID[k]);
        hit_range[k][sub] = rh.ray.tfar[k];
        hit_cos[k][sub] = cos_incidence(rh.hit.Ng_x[k], rh.hit.Ng_y[k], rh.hit.Ng_z[k], rh.ray.dir_x[k],
                                        rh.ray.dir_y[k], rh.ray.dir_z[k]);
      }
    }

    if (s.single_echo) continue;
    for (int k = 0; k < n; ++k) {
      const std::uint64_t base = (first + k) * kSlots;
      Echo echoes[4];
      int count = 0;
      if (s.subrays == 1) {
        if (hit_face[k][0] >= 0) echoes[count++] = {hit_range[k][0], hit_face[k][0], hit_cos[k][0]};
      } else {
        count = combine_subrays(s, hit_range[k], hit_face[k], hit_cos[k], s.subrays, echoes);
      }
      if (s.dust) {
        const double surface = count > 0 ? echoes[0].range_m : s.cap;
        const double free_path = std::max(0.0, surface - p.min_range_m);
        if (fast_uniform01(s.seed, base + kDustHit) < -std::expm1(-p.dust_rate_per_m * free_path)) {
          const Echo dust{static_cast<float>(p.min_range_m + free_path * fast_uniform01(s.seed, base + kDustRange)),
                          -1, 1.0f};
          if (p.max_returns == 1) {
            echoes[0] = dust;
            count = 1;
          } else {
            for (int j = std::min(count, p.max_returns - 1); j > 0; --j) echoes[j] = echoes[j - 1];
            echoes[0] = dust;
            count = std::min(count + 1, p.max_returns);
          }
        }
      }
      for (int j = 0; j < count; ++j) {
        const Echo& e = echoes[j];
        float range = e.range_m;
        core::LidarPoint& pt = *write;
        if (e.face < 0) {
          pt.intensity = static_cast<float>(p.dust_intensity);
          pt.label = kDustLabel;
          pt.plane_id = -1;
        } else {
          const float signal = echo_signal(s, e.face, e.cos_incidence);
          if (!surface_echo_returns(s, signal, base + j, range)) continue;
          pt.intensity = 100.0f * signal;
          pt.label = s.faces[e.face].label();
          pt.plane_id = s.faces[e.face].plane_id();
        }
        if (e.face < 0 && range < s.min_range) continue;
        pt.x = range * dx[k];
        pt.y = range * dy[k];
        pt.z = range * dz[k];
        pt.ring = ring[k];
        pt.time = tm[k];
        ++write;
      }
    }
  }
  if (s.single_echo) {
    single_echo_points();
    return;
  }
  const auto count = static_cast<std::size_t>(write - out);
  std::memcpy(static_cast<void*>(placer(count)), out, count * sizeof(core::LidarPoint));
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
  tbb::parallel_for(tbb::blocked_range<int>(0, workers, 1), [&](const tbb::blocked_range<int>&) {
    for (std::size_t b = next_block.fetch_add(1); b < layout.blocks; b = next_block.fetch_add(1)) {
      BlockTurn turn(chain, b);
      trace_block(caster, gen, request, s, layout.first(b), layout.size(b), turn.placer());
      turn.done();
    }
  }, tbb::simple_partitioner());
  const std::size_t size = chain.size();
  scan.points.resize(size);
  scan.width = static_cast<std::uint32_t>(size);
  scan.height = 1;
  scan.is_dense = true;
}

}  // namespace granary::sim
