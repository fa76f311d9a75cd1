// The single-echo packet path on AVX-512: the sixteen lanes of an Embree packet at once. Every
// step mirrors the scalar definition of a return's physics (return_physics.hpp, which the portable
// path packet_physics.cpp calls) in the same order and precision, lane-wise: face records and
// normal quantiles by gathers, the counter-based draws by 64-bit multiplies (AVX512DQ), the two
// outermost quantile cells (1 draw in 2048) by the same scalar function. This file, built for
// AVX-512, cannot include that header (packet_kernel.hpp says why), so each mirrored step names
// the function it mirrors and TheAvx512AndPortablePathsGiveTheSameCloud holds the two to the same
// cloud bit for bit. Like the whole library it is built with -ffp-contract=off: no multiply-add
// is fused.
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "packet_kernel.hpp"

namespace granary::sim {
double normal_tail(std::uint64_t bits);  // random.hpp, which this file does not include
}

namespace granary::sim::detail {
namespace {

// A FaceRecord is one word (embree_scene.hpp; packet_physics.cpp asserts the size): the plane id
// in its top 24 bits, the label in its low 8.
inline __m512i label_of(__m512i face_word) { return _mm512_and_si512(face_word, _mm512_set1_epi32(0xff)); }
inline __m512i plane_id_of(__m512i face_word) { return _mm512_srai_epi32(face_word, 8); }

constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ULL;

inline __m512i u64(std::uint64_t v) { return _mm512_set1_epi64(static_cast<long long>(v)); }

// splitmix64's output mix of eight states.
inline __m512i mix8(__m512i x) {
  x = _mm512_mullo_epi64(_mm512_xor_si512(x, _mm512_srli_epi64(x, 30)), u64(0xbf58476d1ce4e5b9ULL));
  x = _mm512_mullo_epi64(_mm512_xor_si512(x, _mm512_srli_epi64(x, 27)), u64(0x94d049bb133111ebULL));
  return _mm512_xor_si512(x, _mm512_srli_epi64(x, 31));
}

// Sixteen lanes' 64-bit draws as two halves of eight.
struct Bits16 {
  __m512i lo, hi;
};
// random.hpp's counter_bits for slot `slot` of the sixteen beams from `first_beam` on. Its state
// seed + (index + 1) * golden, with index = beam * kSlots + slot, is the same modulo 2^64 as
// seed + (slot + 1) * golden + beam * kSlots * golden: one scalar product a packet, and
// constant steps between lanes, instead of a 64-bit multiply a lane.
inline Bits16 counter_bits16(std::uint64_t seed, std::uint64_t first_beam, std::uint64_t slot) {
  constexpr std::uint64_t kBeamStep = kSlots * kGolden;
  const __m512i steps = _mm512_set_epi64(static_cast<long long>(7 * kBeamStep), static_cast<long long>(6 * kBeamStep),
                                         static_cast<long long>(5 * kBeamStep), static_cast<long long>(4 * kBeamStep),
                                         static_cast<long long>(3 * kBeamStep), static_cast<long long>(2 * kBeamStep),
                                         static_cast<long long>(kBeamStep), 0);
  const __m512i lo = _mm512_add_epi64(u64(seed + (slot + 1) * kGolden + first_beam * kBeamStep), steps);
  return {mix8(lo), mix8(_mm512_add_epi64(lo, u64(8 * kBeamStep)))};
}

// (bits >> shift) & mask of the sixteen lanes, as sixteen exact floats (values below 2^24).
inline __m512 field16(const Bits16& b, int shift, std::uint64_t mask) {
  const __m256i lo =
      _mm512_cvtepi64_epi32(_mm512_and_si512(_mm512_srl_epi64(b.lo, _mm_cvtsi32_si128(shift)), u64(mask)));
  const __m256i hi =
      _mm512_cvtepi64_epi32(_mm512_and_si512(_mm512_srl_epi64(b.hi, _mm_cvtsi32_si128(shift)), u64(mask)));
  return _mm512_cvtepi32_ps(_mm512_inserti64x4(_mm512_castsi256_si512(lo), hi, 1));
}

// random.hpp's uniform01f_from_bits.
inline __m512 uniform16(const Bits16& b) {
  return _mm512_mul_ps(_mm512_add_ps(field16(b, 41, (1ULL << 23) - 1), _mm512_set1_ps(0.5f)),
                       _mm512_set1_ps(1.0f / 8388608.0f));
}

// random.hpp's normalf_from_bits: one 64-bit gather of (quantile, step) per lane, the two
// outermost cells by the scalar function.
inline __m512 normal16(const Bits16& b, const float* pairs) {
  const __m512i cell_lo = _mm512_srli_epi64(b.lo, 52), cell_hi = _mm512_srli_epi64(b.hi, 52);
  const __m512 pair_lo = _mm512_castsi512_ps(_mm512_i64gather_epi64(cell_lo, pairs, 8));
  const __m512 pair_hi = _mm512_castsi512_ps(_mm512_i64gather_epi64(cell_hi, pairs, 8));
  const __m512i even = _mm512_set_epi32(30, 28, 26, 24, 22, 20, 18, 16, 14, 12, 10, 8, 6, 4, 2, 0);
  const __m512i odd = _mm512_add_epi32(even, _mm512_set1_epi32(1));
  const __m512 value = _mm512_permutex2var_ps(pair_lo, even, pair_hi);
  const __m512 step = _mm512_permutex2var_ps(pair_lo, odd, pair_hi);
  const __m512 frac = _mm512_mul_ps(_mm512_add_ps(field16(b, 29, (1ULL << 23) - 1), _mm512_set1_ps(0.5f)),
                                    _mm512_set1_ps(1.0f / 8388608.0f));
  __m512 q = _mm512_add_ps(value, _mm512_mul_ps(frac, step));
  const __mmask8 tail_lo = _mm512_cmpeq_epi64_mask(cell_lo, _mm512_setzero_si512()) |
                           _mm512_cmpeq_epi64_mask(cell_lo, u64(kQuantileCells - 1));
  const __mmask8 tail_hi = _mm512_cmpeq_epi64_mask(cell_hi, _mm512_setzero_si512()) |
                           _mm512_cmpeq_epi64_mask(cell_hi, u64(kQuantileCells - 1));
  const unsigned tail = tail_lo | (static_cast<unsigned>(tail_hi) << 8);
  if (tail != 0) {
    alignas(64) std::uint64_t bits[16];
    alignas(64) float v[16];
    _mm512_store_si512(bits, b.lo);
    _mm512_store_si512(bits + 8, b.hi);
    _mm512_store_ps(v, q);
    for (int k = 0; k < 16; ++k) {
      if (tail & (1u << k)) v[k] = static_cast<float>(normal_tail(bits[k]));
    }
    q = _mm512_load_ps(v);
  }
  return q;
}

// return_physics.hpp's half_power of sixteen margins in [1, 40].
inline __m512 half_power16(__m512 margin) {
  using namespace half_power_terms;
  const __m512 whole = _mm512_roundscale_ps(margin, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
  const __m512 y =
      _mm512_mul_ps(_mm512_sub_ps(_mm512_sub_ps(margin, whole), _mm512_set1_ps(0.5f)), _mm512_set1_ps(-kLn2));
  __m512 e = _mm512_set1_ps(kInverseFactorial[kDegree]);
  for (int k = kDegree - 1; k >= 0; --k) e = _mm512_add_ps(_mm512_mul_ps(e, y), _mm512_set1_ps(kInverseFactorial[k]));
  // 2^-whole, built from its exponent bits (whole <= 64 here: a normal float).
  const __m512i exponent = _mm512_sub_epi32(_mm512_set1_epi32(127), _mm512_cvttps_epi32(whole));
  const __m512 scale = _mm512_castsi512_ps(_mm512_slli_epi32(exponent, 23));
  return _mm512_mul_ps(_mm512_mul_ps(e, _mm512_set1_ps(kSqrtHalf)), scale);
}

// Four 16-lane fields -> in each 128-bit lane q, out[j] holds point 4q + j's four values.
inline void transpose4(__m512 a, __m512 b, __m512 c, __m512 d, __m512 out[4]) {
  const __m512 t0 = _mm512_unpacklo_ps(a, b), t1 = _mm512_unpacklo_ps(c, d);
  const __m512 t2 = _mm512_unpackhi_ps(a, b), t3 = _mm512_unpackhi_ps(c, d);
  out[0] = _mm512_shuffle_ps(t0, t1, 0x44);
  out[1] = _mm512_shuffle_ps(t0, t1, 0xEE);
  out[2] = _mm512_shuffle_ps(t2, t3, 0x44);
  out[3] = _mm512_shuffle_ps(t2, t3, 0xEE);
}

}  // namespace

bool avx512_path_available() {
  static const bool available = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                                __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl");
  return available;
}

namespace {

// What the stages of one packet hand on to the next.
struct PacketState {
  __mmask16 hit, keep, at_risk, advance;
};

static_assert(sizeof(PacketState) <= 8);  // kPhysicsScratchBytes' eight bytes a packet

// Stage 1: the face hit, cos(incidence), signal and reach; the lanes in reach and those whose
// margin puts them at risk of dropout (return_physics.hpp: cos_incidence, echo_signal, then
// surface_echo_returns' reach and dropout_threshold_applies). Keeps the faces' records for stage 3.
inline PacketState reach(const ScanSetup& s, const PacketLanes& in, int at, float* signal_out, float* r_max_sq_out,
                         int* face_word_out) {
  const int n = in.n - at;
  const __mmask16 live = n >= kPacket ? 0xffff : static_cast<__mmask16>((1u << n) - 1);
  const __m512i invalid = _mm512_set1_epi32(static_cast<int>(kNoHit));
  PacketState st{};
  st.hit = _mm512_mask_cmpneq_epi32_mask(live, _mm512_loadu_si512(in.geom_id + at), invalid);
  const __m512i face = _mm512_maskz_mov_epi32(st.hit, _mm512_loadu_si512(in.prim_id + at));
  const __m512i face_word = _mm512_mask_i32gather_epi32(_mm512_setzero_si512(), st.hit, face, s.faces, 4);
  const __m512i label = label_of(face_word);
  // cos(incidence) from Embree's normal, as return_physics.hpp's cos_incidence().
  const __m512 nx = _mm512_loadu_ps(in.ng_x + at), ny = _mm512_loadu_ps(in.ng_y + at),
               nz = _mm512_loadu_ps(in.ng_z + at);
  const __m512 norm =
      _mm512_sqrt_ps(_mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(nx, nx), _mm512_mul_ps(ny, ny)), _mm512_mul_ps(nz, nz)));
  const __m512 dot = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(nx, _mm512_loadu_ps(in.dir_x + at)),
                                                 _mm512_mul_ps(ny, _mm512_loadu_ps(in.dir_y + at))),
                                   _mm512_mul_ps(nz, _mm512_loadu_ps(in.dir_z + at)));
  const __m512 cos_incidence =
      _mm512_maskz_mov_ps(_mm512_cmp_ps_mask(norm, _mm512_setzero_ps(), _CMP_GT_OQ),
                          _mm512_min_ps(_mm512_set1_ps(1.0f), _mm512_div_ps(_mm512_abs_ps(dot), norm)));
  const __m512i class_index = _mm512_min_epu32(label, _mm512_set1_epi32(kMaxClasses));
  const __m512 rho =
      _mm512_permutex2var_ps(_mm512_load_ps(s.reflectivity), class_index, _mm512_load_ps(s.reflectivity + 16));
  const __m512 signal = _mm512_mul_ps(rho, cos_incidence);
  // std::min(a, b) is (b < a) ? b : a, which is _mm512_min_ps(b, a), NaN included.
  const __m512 r_max_sq =
      _mm512_min_ps(_mm512_set1_ps(s.cap_sq), _mm512_mul_ps(_mm512_set1_ps(s.max_range_sq_per_signal), signal));
  const __m512 r = _mm512_loadu_ps(in.tfar + at);
  const __m512 r_sq = _mm512_mul_ps(r, r);
  st.keep = _mm512_mask_cmp_ps_mask(st.hit, r_sq, r_max_sq, _CMP_NGT_UQ);
  st.at_risk =
      _mm512_mask_cmp_ps_mask(st.keep, r_max_sq, _mm512_mul_ps(_mm512_set1_ps(kDropoutMarginLimit), r_sq), _CMP_LT_OQ);
  _mm512_store_ps(signal_out, signal);
  _mm512_store_ps(r_max_sq_out, r_max_sq);
  _mm512_store_si512(face_word_out, face_word);
  return st;
}

// Stage 2: dropout and range noise, from the beams' counter-based draws; the lanes that return
// (the rest of return_physics.hpp's surface_echo_returns: dropout, noise, range gate).
inline void draw(const ScanSetup& s, const PacketLanes& in, int at, const float* r_max_sq, PacketState& st,
                 float* range_out) {
  __m512 r = _mm512_loadu_ps(in.tfar + at);
  const std::uint64_t first_beam = in.first + static_cast<std::uint64_t>(at);
  if (s.dropout && st.at_risk) {
    // Margins of lanes not at risk may be anything; clamped so their (unused) power is finite.
    const __m512 margin =
        _mm512_min_ps(_mm512_max_ps(_mm512_div_ps(_mm512_load_ps(r_max_sq), _mm512_mul_ps(r, r)), _mm512_set1_ps(1.0f)),
                      _mm512_set1_ps(64.0f));
    const __m512 u = uniform16(counter_bits16(s.seed, first_beam, kDropout));
    st.keep &= static_cast<__mmask16>(~_mm512_mask_cmp_ps_mask(st.at_risk, u, half_power16(margin), _CMP_LT_OQ));
  }
  if (s.noisy && st.keep) {
    const __m512 sigma = _mm512_add_ps(_mm512_set1_ps(s.sigma0), _mm512_mul_ps(_mm512_set1_ps(s.sigma_per_m), r));
    r = _mm512_add_ps(r, _mm512_mul_ps(sigma, normal16(counter_bits16(s.seed, first_beam, kNoise), s.normal_pairs)));
  }
  st.advance = _mm512_mask_cmp_ps_mask(st.keep, r, _mm512_set1_ps(s.min_range), _CMP_NLT_UQ) &
               _mm512_cmp_ps_mask(r, _mm512_set1_ps(s.cap), _CMP_NGT_UQ);
  _mm512_store_ps(range_out, r);
}

// Stage 3: the returning lanes, in order, become points x y z intensity | ring time label
// plane_id (32 bytes; 16 points in eight 64-byte stores). The lanes are first taken in the order
// 0 4 8 12 1 5 9 13 ..., so that the 4 x 4 transposes inside each 128-bit lane leave points
// 4r .. 4r+3 in order in vector r; one qword permute then interleaves two points' heads and
// truths into memory order.
inline unsigned char* points(const PacketLanes& in, int at, const PacketState& st, const float* range_in,
                             const float* signal_in, const int* face_word_in, unsigned char* write) {
  const int count = __builtin_popcount(st.advance);  // at least one: the caller skips the others
  const __m512i kept =
      _mm512_maskz_compress_epi32(st.advance, _mm512_set_epi32(15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0));
  const __m512i lane_order = _mm512_set_epi32(15, 11, 7, 3, 14, 10, 6, 2, 13, 9, 5, 1, 12, 8, 4, 0);
  const __m512i order = _mm512_permutexvar_epi32(lane_order, kept);
  const auto take = [order](__m512 v) { return _mm512_permutexvar_ps(order, v); };
  const __m512 range = take(_mm512_load_ps(range_in));
  __m512 head[4], truth[4];
  transpose4(_mm512_mul_ps(range, take(_mm512_loadu_ps(in.dx + at))),
             _mm512_mul_ps(range, take(_mm512_loadu_ps(in.dy + at))),
             _mm512_mul_ps(range, take(_mm512_loadu_ps(in.dz + at))),
             take(_mm512_mul_ps(_mm512_set1_ps(100.0f), _mm512_load_ps(signal_in))), head);
  const __m512i rings = _mm512_cvtepu16_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(in.ring + at)));
  const __m512i face_word = _mm512_permutexvar_epi32(order, _mm512_load_si512(face_word_in));
  transpose4(take(_mm512_castsi512_ps(rings)), take(_mm512_loadu_ps(in.time + at)),
             _mm512_castsi512_ps(label_of(face_word)), _mm512_castsi512_ps(plane_id_of(face_word)), truth);

  const int words = count * static_cast<int>(kPointBytes / 4);
  auto* out = reinterpret_cast<float*>(write);
  for (int g = 0; g < 4 && 32 * g < words; ++g) {
    const __m512i h = _mm512_castps_si512(head[g]), t = _mm512_castps_si512(truth[g]);
    // [h0 t0 h1 t1] [h2 t2 h3 t3], in 128-bit chunks of the group's four points.
    const __m512i half[2] = {_mm512_permutex2var_epi64(h, _mm512_set_epi64(11, 10, 3, 2, 9, 8, 1, 0), t),
                             _mm512_permutex2var_epi64(h, _mm512_set_epi64(15, 14, 7, 6, 13, 12, 5, 4), t)};
    for (int c = 0; c < 2; ++c) {
      const int first_word = 16 * (2 * g + c);
      const int left = words - first_word;
      if (left <= 0) break;
      if (left >= 16) {
        _mm512_storeu_si512(out + first_word, half[c]);
      } else {
        _mm512_mask_storeu_epi32(out + first_word, static_cast<__mmask16>((1u << left) - 1), half[c]);
      }
    }
  }
  return write + count * kPointBytes;
}

}  // namespace

// Stage by stage over the block's packets: each stage's packets are independent of one another,
// so the core overlaps their gathers and long chains instead of waiting on each in turn.
void single_echo_points_avx512(const ScanSetup& s, const PacketLanes& block, const BlockPlacer& placer) {
  // What the stages keep: each beam's signal, reach, range and face record; each packet's state.
  BlockCarver carve(block.scratch, block.scratch_bytes, static_cast<std::size_t>(block.n));
  float* const signal = carve.take<float>();
  float* const r_max_sq = carve.take<float>();
  float* const range = carve.take<float>();
  int* const face_word = carve.take<int>();
  PacketState* const state = carve.take_per_packet<PacketState>();
  const int packets = (block.n + kPacket - 1) / kPacket;
  for (int k = 0; k < packets; ++k) {
    const int at = k * kPacket;
    state[k] = reach(s, block, at, signal + at, r_max_sq + at, face_word + at);
  }
  for (int k = 0; k < packets; ++k) {
    const int at = k * kPacket;
    if (state[k].keep) draw(s, block, at, r_max_sq + at, state[k], range + at);
  }
  std::size_t count = 0;
  for (int k = 0; k < packets; ++k) count += static_cast<std::size_t>(__builtin_popcount(state[k].advance));
  unsigned char* write = placer(count);
  for (int k = 0; k < packets; ++k) {
    const int at = k * kPacket;
    if (state[k].advance) write = points(block, at, state[k], range + at, signal + at, face_word + at, write);
  }
}

}  // namespace granary::sim::detail
