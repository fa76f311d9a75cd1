// The portable single-echo packet path: the physics lane by lane, then the points written four
// lanes at a time (SSE2, part of every x86-64) or one by one elsewhere.
#include <algorithm>
#include <cstddef>

#include "granary/core/lidar_point.hpp"
#include "return_physics.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#include <xmmintrin.h>
#endif

namespace granary::sim::detail {

namespace {

// What the physics leaves of each beam of a block for its point.
struct BlockReturns {
  float* range;
  float* signal;
  int* face;
  int* advance;  // 1: the beam returns a point
};

// The physics of one packet of the block, lanes [at, at + 16): return_physics.hpp's, lane by lane.
void packet_physics(const ScanSetup& s, const PacketLanes& block, int at, const BlockReturns& out) {
  const int n = std::min(kPacket, block.n - at);
  float* range = out.range + at;
  float* signal = out.signal + at;
  int* face = out.face + at;
  int* advance = out.advance + at;
  float cosine[kPacket];
  for (int k = 0; k < kPacket; ++k) {  // every lane: a missed one's is never read
    cosine[k] = cos_incidence(block.ng_x[at + k], block.ng_y[at + k], block.ng_z[at + k], block.dir_x[at + k],
                              block.dir_y[at + k], block.dir_z[at + k]);
  }
  for (int k = 0; k < n; ++k) {
    range[k] = 0.0f;
    advance[k] = 0;
    face[k] = block.geom_id[at + k] == kNoHit ? 0 : static_cast<int>(block.prim_id[at + k]);
    signal[k] = echo_signal(s, face[k], cosine[k]);
  }
  for (int k = 0; k < n; ++k) {
    if (block.geom_id[at + k] == kNoHit) continue;
    float r = block.tfar[at + k];
    advance[k] = surface_echo_returns(s, signal[k], (block.first + at + k) * kSlots, r);
    range[k] = r;
  }
}

// The returning beams' points, in beam order, at write .. end. Every beam up to the last return
// writes its point and only a returning one advances: a lost beam's point (face 0, range 0,
// signal 0) is written over by the next returning one.
void write_points(const ScanSetup& s, const PacketLanes& block, const BlockReturns& in, core::LidarPoint* write,
                  const core::LidarPoint* end) {
  const float* dx = block.dx;
  const float* dy = block.dy;
  const float* dz = block.dz;
  const float* tm = block.time;
  const std::uint16_t* ring = block.ring;
#if defined(__SSE2__)
  // Four beams at a time, transposed from the block's SoA into points: two 16-byte stores a
  // point (x y z intensity, ring time label plane_id; ring and label zero-extended, so the
  // padding is zero) instead of eight scalar stores. The arrays are readable to the next
  // multiple of 4 past n; lanes past n never advance.
  for (int q = 0; q < block.n && write != end; q += 4) {
    const __m128 r4 = _mm_loadu_ps(in.range + q);
    __m128 x = _mm_mul_ps(r4, _mm_loadu_ps(dx + q));
    __m128 y = _mm_mul_ps(r4, _mm_loadu_ps(dy + q));
    __m128 z = _mm_mul_ps(r4, _mm_loadu_ps(dz + q));
    __m128 intensity = _mm_mul_ps(_mm_set1_ps(100.0f), _mm_loadu_ps(in.signal + q));
    _MM_TRANSPOSE4_PS(x, y, z, intensity);
    const __m128i zero = _mm_setzero_si128();
    const int lanes = std::min(4, block.n - q);
    // Lanes past n take face 0. Built in registers: four scalar stores read back as one vector
    // would stall on store forwarding.
    const FaceRecord& f0 = s.faces[in.face[q]];
    const FaceRecord& f1 = s.faces[lanes > 1 ? in.face[q + 1] : 0];
    const FaceRecord& f2 = s.faces[lanes > 2 ? in.face[q + 2] : 0];
    const FaceRecord& f3 = s.faces[lanes > 3 ? in.face[q + 3] : 0];
    __m128 rings =
        _mm_castsi128_ps(_mm_unpacklo_epi16(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(ring + q)), zero));
    __m128 times = _mm_loadu_ps(tm + q);
    const __m128i words = _mm_set_epi32(static_cast<int>(f3.word), static_cast<int>(f2.word), static_cast<int>(f1.word),
                                        static_cast<int>(f0.word));
    __m128 label_words = _mm_castsi128_ps(_mm_and_si128(words, _mm_set1_epi32(0xff)));
    __m128 plane_words = _mm_castsi128_ps(_mm_srai_epi32(words, 8));
    _MM_TRANSPOSE4_PS(rings, times, label_words, plane_words);
    const __m128 head[4] = {x, y, z, intensity};
    const __m128 truth[4] = {rings, times, label_words, plane_words};
    for (int j = 0; j < lanes && write != end; ++j) {
      _mm_storeu_ps(&write->x, head[j]);
      _mm_storeu_ps(reinterpret_cast<float*>(&write->ring), truth[j]);
      write += in.advance[q + j];
    }
  }
#else
  for (int k = 0; k < block.n && write != end; ++k) {
    const FaceRecord& f = s.faces[in.face[k]];
    core::LidarPoint& pt = *write;
    pt = core::LidarPoint{};  // zero padding, as the vector paths write it
    pt.x = in.range[k] * dx[k];
    pt.y = in.range[k] * dy[k];
    pt.z = in.range[k] * dz[k];
    pt.intensity = 100.0f * in.signal[k];
    pt.ring = ring[k];
    pt.time = tm[k];
    pt.label = f.label();
    pt.plane_id = f.plane_id();
    write += in.advance[k];
  }
#endif
}

}  // namespace

void single_echo_points(const ScanSetup& s, const PacketLanes& block, const BlockPlacer& placer) {
  // Lanes past n: read by the SSE groups, never written out.
  BlockCarver carve(block.scratch, block.scratch_bytes, static_cast<std::size_t>(block.n));
  const BlockReturns returns{carve.take<float>(), carve.take<float>(), carve.take<int>(), carve.take<int>()};
  for (int at = 0; at < block.n; at += kPacket) packet_physics(s, block, at, returns);
  std::size_t count = 0;
  for (int k = 0; k < block.n; ++k) count += static_cast<std::size_t>(returns.advance[k]);
  auto* write = reinterpret_cast<core::LidarPoint*>(placer(count));
  write_points(s, block, returns, write, write + count);
}

// The layouts the AVX-512 path writes and reads by offset (packet_kernel.hpp).
static_assert(kNoHit == RTC_INVALID_GEOMETRY_ID && kQuantileCells == kNormalCells);
static_assert(sizeof(core::LidarPoint) == kPointBytes && offsetof(core::LidarPoint, intensity) == 12 &&
              offsetof(core::LidarPoint, ring) == 16 && offsetof(core::LidarPoint, time) == 20 &&
              offsetof(core::LidarPoint, label) == 24 && offsetof(core::LidarPoint, plane_id) == 28);
static_assert(sizeof(FaceRecord) == 4);

#if !defined(GRANARY_AVX512_PATH)
bool avx512_path_available() { return false; }
void single_echo_points_avx512(const ScanSetup&, const PacketLanes&, const BlockPlacer&) {}
#endif

}  // namespace granary::sim::detail
