// The portable single-echo packet path: the physics lane by lane, then the points written four
// lanes at a time (SSE2, part of every x86-64) or one by one elsewhere.
#include <algorithm>
#include <cstddef>

#include "granary/sim/random.hpp"
#include "packet_physics.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#include <xmmintrin.h>
#endif

namespace granary::sim::detail {

namespace {

// One packet of the block: lanes [at, at + 16).
LidarPoint* packet_points(const ScanSetup& s, const PacketLanes& block, int at, LidarPoint* write) {
  const LidarPhysics& p = *s.physics;
  const int n = std::min(kPacket, block.n - at);
  const PacketLanes in{block.tfar + at,    block.ng_x + at,  block.ng_y + at,  block.ng_z + at,  block.dir_x + at,
                       block.dir_y + at,   block.dir_z + at, block.geom_id + at, block.prim_id + at, block.dx + at,
                       block.dy + at,      block.dz + at,    block.time + at,  block.ring + at,  block.first + at,
                       n};
  const float* dx = in.dx;
  const float* dy = in.dy;
  const float* dz = in.dz;
  const float* tm = in.time;
  const std::uint16_t* ring = in.ring;
  float range[kPacket] = {}, signal[kPacket], cosine[kPacket];
  int face[kPacket], advance[kPacket] = {};
  // Branch-free first, so that the compiler vectorises the square roots and divisions.
  for (int k = 0; k < kPacket; ++k) {
    cosine[k] = cos_incidence(in.ng_x[k], in.ng_y[k], in.ng_z[k], in.dir_x[k], in.dir_y[k], in.dir_z[k]);
  }
  for (int k = 0; k < n; ++k) {
    face[k] = in.geom_id[k] == kNoHit ? 0 : static_cast<int>(in.prim_id[k]);
    signal[k] = reflectivity_of(s, face[k]) * cosine[k];
  }
  for (int k = 0; k < n; ++k) {
    if (in.geom_id[k] == kNoHit) continue;
    float r = in.tfar[k];
    const float r_max_sq = std::min(s.max_range_sq_per_signal * signal[k], s.cap_sq);
    const float r_sq = r * r;
    if (r_sq > r_max_sq) continue;
    const std::uint64_t base = (in.first + k) * kSlots;
    if (p.dropout && dropout_threshold_applies(r_max_sq, r_sq) &&
        uniform01f_from_bits(counter_bits(s.seed, base + kDropout)) < half_power(r_max_sq / r_sq)) {
      continue;
    }
    if (s.noisy) r += (s.sigma0 + s.sigma_per_m * r) * fast_normalf(s.seed, base + kNoise, s.normal_pairs);
    range[k] = r;
    advance[k] = !(r < s.min_range || r > s.cap);
  }
  // Every lane writes its point; only a kept one advances (the block has a slot per beam). Lanes
  // lost above leave face 0, range 0 and signal 0, written over by the next kept lane.
#if defined(__SSE2__)
  static_assert(offsetof(LidarPoint, intensity) == 16 && offsetof(LidarPoint, ring) == 20 &&
                offsetof(LidarPoint, time) == 24 && offsetof(LidarPoint, label) == 28);
  // Four lanes at a time, transposed from the packet's SoA into points: two 16-byte stores a
  // point (x y z 1, intensity ring time label) and the plane id, instead of nine scalar stores.
  for (int q = 0; q < n; q += 4) {
    const __m128 r4 = _mm_loadu_ps(range + q);
    __m128 x = _mm_mul_ps(r4, _mm_loadu_ps(dx + q));
    __m128 y = _mm_mul_ps(r4, _mm_loadu_ps(dy + q));
    __m128 z = _mm_mul_ps(r4, _mm_loadu_ps(dz + q));
    __m128 w = _mm_set1_ps(1.0f);
    _MM_TRANSPOSE4_PS(x, y, z, w);
    const __m128i zero = _mm_setzero_si128();
    int labels[4], planes[4];
    for (int j = 0; j < 4; ++j) labels[j] = s.faces[face[q + j]].label, planes[j] = s.faces[face[q + j]].plane_id;
    __m128 intensity = _mm_mul_ps(_mm_set1_ps(100.0f), _mm_loadu_ps(signal + q));
    __m128 rings = _mm_castsi128_ps(_mm_unpacklo_epi16(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(ring + q)), zero));
    __m128 times = _mm_loadu_ps(tm + q);
    __m128 label_words = _mm_castsi128_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(labels)));
    _MM_TRANSPOSE4_PS(intensity, rings, times, label_words);
    const __m128 head[4] = {x, y, z, w};
    const __m128 truth[4] = {intensity, rings, times, label_words};
    for (int j = 0; j < 4 && q + j < n; ++j) {
      _mm_storeu_ps(write->data, head[j]);
      _mm_storeu_ps(&write->intensity, truth[j]);
      write->plane_id = planes[j];
      write += advance[q + j];
    }
  }
#else
  for (int k = 0; k < n; ++k) {
    const FaceRecord& f = s.faces[face[k]];
    LidarPoint& pt = *write;
    pt.x = range[k] * dx[k];
    pt.y = range[k] * dy[k];
    pt.z = range[k] * dz[k];
    pt.data[3] = 1.0f;
    pt.intensity = 100.0f * signal[k];
    pt.ring = ring[k];
    pt.time = tm[k];
    pt.label = f.label;
    pt.plane_id = f.plane_id;
    write += advance[k];
  }
#endif
  return write;
}

}  // namespace

unsigned char* single_echo_points(const ScanSetup& s, const PacketLanes& block, unsigned char* out) {
  auto* write = reinterpret_cast<LidarPoint*>(out);
  for (int at = 0; at < block.n; at += kPacket) write = packet_points(s, block, at, write);
  return reinterpret_cast<unsigned char*>(write);
}

// The layouts the AVX-512 path writes and reads by offset (packet_kernel.hpp).
static_assert(kNoHit == RTC_INVALID_GEOMETRY_ID && kQuantileCells == kNormalCells);
static_assert(sizeof(LidarPoint) == kPointBytes && offsetof(LidarPoint, intensity) == 16 &&
              offsetof(LidarPoint, ring) == 20 && offsetof(LidarPoint, time) == 24 &&
              offsetof(LidarPoint, label) == 28 && offsetof(LidarPoint, plane_id) == 32);
static_assert(sizeof(FaceRecord) == 8 && offsetof(FaceRecord, plane_id) == 0 && offsetof(FaceRecord, label) == 4);

#if !defined(GRANARY_AVX512_PATH)
bool avx512_path_available() { return false; }
unsigned char* single_echo_points_avx512(const ScanSetup&, const PacketLanes&, unsigned char* write) { return write; }
#endif

}  // namespace granary::sim::detail
