// A Risley-prism sensor's beams (Livox's non-repetitive patterns): two rotating wedge prisms
// deflect each emitter's beam, shot by shot; a window keeps only the beams inside it.
#include <algorithm>
#include <cmath>
#include <vector>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

#include "beam_pattern.hpp"
#include "packet_kernel.hpp"

namespace granary::sim::detail {
namespace {

// cos(x) and sin(x)/x from x^2, by their Taylor series (Horner, 11 terms): exact to ~1e-13 for
// |x| < 1.75 rad, and no sqrt or trig call in the beam loop.
constexpr int kTerms = 11;
struct TaylorCoefficients {
  double cos_c[kTerms];
  double sinc_c[kTerms];
  constexpr TaylorCoefficients() : cos_c(), sinc_c() {
    double fc = 1.0;  // 1 / (2k)!
    double fs = 1.0;  // 1 / (2k + 1)!
    for (int k = 0; k < kTerms; ++k) {
      cos_c[k] = (k % 2 ? -fc : fc);
      sinc_c[k] = (k % 2 ? -fs : fs);
      fc /= (2.0 * k + 1) * (2.0 * k + 2);
      fs /= (2.0 * k + 2) * (2.0 * k + 3);
    }
  }
};
constexpr TaylorCoefficients kTaylor;

inline void cos_sinc_of_squared(double x2, double& c, double& sinc) {
  c = kTaylor.cos_c[kTerms - 1];
  sinc = kTaylor.sinc_c[kTerms - 1];
  for (int k = kTerms - 2; k >= 0; --k) {
    c = c * x2 + kTaylor.cos_c[k];
    sinc = sinc * x2 + kTaylor.sinc_c[k];
  }
}

// The same in float with 9 terms (error < 1e-7 for |x| < 1.75 rad), for the beam loop, where
// the directions are float anyway and four lanes fit a register.
constexpr int kTermsF = 9;
inline void cos_sinc_of_squared_f(float x2, float& c, float& sinc) {
  c = static_cast<float>(kTaylor.cos_c[kTermsF - 1]);
  sinc = static_cast<float>(kTaylor.sinc_c[kTermsF - 1]);
  for (int k = kTermsF - 2; k >= 0; --k) {
    c = c * x2 + static_cast<float>(kTaylor.cos_c[k]);
    sinc = sinc * x2 + static_cast<float>(kTaylor.sinc_c[k]);
  }
}

// Pass 1 of the Risley beams: the rotating deflections (u, v), each the emitter's offset plus
// both prisms' (p, q), summed in that order; the prisms turn by one step a shot (a recurrence).
struct RisleyPass1 {
  const double* ex;  // emitter offsets
  const double* ey;
  std::size_t emitters;
  double dev1, dev2;          // the prisms' deviations
  double cw1, sw1, cw2, sw2;  // one shot's rotation of each
  double shot_dt_s;
};
struct PrismState {
  double c1, s1, c2, s2;  // cos and sin of each prism's angle at `shot`
  std::size_t shot, emitter;
};
__attribute__((always_inline)) inline void next_shot(const RisleyPass1& k, PrismState& st) {
  st.emitter = 0;
  ++st.shot;
  const double n1 = st.c1 * k.cw1 - st.s1 * k.sw1;
  st.s1 = st.s1 * k.cw1 + st.c1 * k.sw1;
  st.c1 = n1;
  const double n2 = st.c2 * k.cw2 - st.s2 * k.sw2;
  st.s2 = st.s2 * k.cw2 + st.c2 * k.sw2;
  st.c2 = n2;
}
void risley_pass1_portable(const RisleyPass1& k, PrismState& state, int m, float* u, float* v, float* time_s,
                           std::uint16_t* ring) {
  PrismState st = state;  // in registers through the loop
  double p1 = k.dev1 * st.c1, p2 = k.dev2 * st.c2, q1 = k.dev1 * st.s1, q2 = k.dev2 * st.s2;
  float t = static_cast<float>(static_cast<double>(st.shot) * k.shot_dt_s);
  for (int j = 0; j < m; ++j) {
    u[j] = static_cast<float>(k.ex[st.emitter] + p1 + p2);
    v[j] = static_cast<float>(k.ey[st.emitter] + q1 + q2);
    time_s[j] = t;
    ring[j] = static_cast<std::uint16_t>(st.emitter);
    if (++st.emitter == k.emitters) {
      next_shot(k, st);
      p1 = k.dev1 * st.c1, p2 = k.dev2 * st.c2, q1 = k.dev1 * st.s1, q2 = k.dev2 * st.s2;
      t = static_cast<float>(static_cast<double>(st.shot) * k.shot_dt_s);
    }
  }
  state = st;
}
// The same on AVX-512 for up to 8 emitters: a shot's emitters as the lanes of one vector (the
// same additions and roundings lane by lane, so the same floats).
#if defined(__x86_64__) && defined(__GNUC__)
// One shot's emitters [st.emitter, st.emitter + popcount(mask)), their offsets in x and y, into
// u, v, time_s and ring.
GRANARY_AVX512_TARGET __attribute__((always_inline)) inline void risley_shot_avx512(const RisleyPass1& k,
                                                                                    const PrismState& st, __mmask8 mask,
                                                                                    __m512d x, __m512d y, float* u,
                                                                                    float* v, float* time_s,
                                                                                    std::uint16_t* ring) {
  const double p1 = k.dev1 * st.c1, p2 = k.dev2 * st.c2, q1 = k.dev1 * st.s1, q2 = k.dev2 * st.s2;
  const float t = static_cast<float>(static_cast<double>(st.shot) * k.shot_dt_s);
  const __m512d uu = _mm512_add_pd(_mm512_add_pd(x, _mm512_set1_pd(p1)), _mm512_set1_pd(p2));
  const __m512d vv = _mm512_add_pd(_mm512_add_pd(y, _mm512_set1_pd(q1)), _mm512_set1_pd(q2));
  _mm256_mask_storeu_ps(u, mask, _mm512_maskz_cvtpd_ps(mask, uu));
  _mm256_mask_storeu_ps(v, mask, _mm512_maskz_cvtpd_ps(mask, vv));
  _mm256_mask_storeu_ps(time_s, mask, _mm256_set1_ps(t));
  const __m128i lane = _mm_setr_epi16(0, 1, 2, 3, 4, 5, 6, 7);
  _mm_mask_storeu_epi16(ring, mask, _mm_add_epi16(lane, _mm_set1_epi16(static_cast<short>(st.emitter))));
}
GRANARY_AVX512_TARGET void risley_pass1_avx512(const RisleyPass1& k, PrismState& state, int m, float* u, float* v,
                                               float* time_s, std::uint16_t* ring) {
  PrismState st = state;
  const int emitters = static_cast<int>(k.emitters);
  // A shot cut by the block's start or end, under its own mask.
  const auto partial = [&k, &st, u, v, time_s, ring](int j, int run) GRANARY_AVX512_TARGET {
    const auto mask = static_cast<__mmask8>((1u << run) - 1);
    risley_shot_avx512(k, st, mask, _mm512_maskz_loadu_pd(mask, k.ex + st.emitter),
                       _mm512_maskz_loadu_pd(mask, k.ey + st.emitter), u + j, v + j, time_s + j, ring + j);
    st.emitter += static_cast<std::size_t>(run);
    if (st.emitter == k.emitters) next_shot(k, st);
  };
  int j = 0;
  if (st.emitter != 0) {
    j = std::min(emitters - static_cast<int>(st.emitter), m);
    partial(0, j);
  }
  // Whole shots: the emitters' offsets and the mask loaded once.
  const auto whole = static_cast<__mmask8>((1u << emitters) - 1);
  const __m512d x = _mm512_maskz_loadu_pd(whole, k.ex), y = _mm512_maskz_loadu_pd(whole, k.ey);
  for (; j + emitters <= m; j += emitters) {
    risley_shot_avx512(k, st, whole, x, y, u + j, v + j, time_s + j, ring + j);
    next_shot(k, st);
  }
  if (j < m) partial(j, m - j);
  state = st;
}
#else
void risley_pass1_avx512(const RisleyPass1& k, PrismState& st, int m, float* u, float* v, float* time_s,
                         std::uint16_t* ring) {
  risley_pass1_portable(k, st, m, u, v, time_s, ring);
}
#endif

// Pass 2 of the Risley beams: unit directions from the deflections (u, v). Also built for
// AVX-512 (16 lanes a step instead of SSE2's 4) and chosen at run time: the same operations in
// the same order, and no contraction in this library, so the same floats
// (LidarSimulatorTest.TheAvx512AndPortablePathsGiveTheSameCloud).
__attribute__((always_inline)) inline void risley_directions(const float* u, const float* v, int m, float* axial,
                                                             float* across1, float* across2) {
  for (int k = 0; k < m; ++k) {
    float c, sinc;
    cos_sinc_of_squared_f(u[k] * u[k] + v[k] * v[k], c, sinc);
    axial[k] = c;
    across1[k] = sinc * u[k];
    across2[k] = sinc * v[k];
  }
}
void risley_directions_portable(const float* u, const float* v, int m, float* axial, float* across1, float* across2) {
  risley_directions(u, v, m, axial, across1, across2);
}
GRANARY_AVX512_TARGET void risley_directions_avx512(const float* u, const float* v, int m, float* axial, float* across1,
                                                    float* across2) {
  risley_directions(u, v, m, axial, across1, across2);
}

// One Risley beam, evaluated exactly (used to build tables when a window filters beams).
Eigen::Vector3d risley_direction(const RisleyPattern& r, double d1, double d2, std::size_t i) {
  const std::size_t emitters = r.emitter_offsets_rad.size();
  const double t = static_cast<double>(i / emitters) * emitters / r.point_rate_hz;
  const Eigen::Vector2d& e = r.emitter_offsets_rad[i % emitters];
  const double a1 = 2 * core::kPi * r.prism1.rate_hz * t + r.prism1.phase_rad;
  const double a2 = 2 * core::kPi * r.prism2.rate_hz * t + r.prism2.phase_rad;
  const double u = e.x() + d1 * std::cos(a1) + d2 * std::cos(a2);
  const double v = e.y() + d1 * std::sin(a1) + d2 * std::sin(a2);
  double c, sinc;
  cos_sinc_of_squared(u * u + v * v, c, sinc);
  if (r.boresight == RisleyPattern::Boresight::kX) return {c, sinc * u, sinc * v};
  return {sinc * u, sinc * v, c};
}

// Both prisms' deflections, each emitter's offset and a shot's rotation of each prism; for a
// window, the indices of the beams inside it.
class RisleyBeams final : public PatternBeams {
 public:
  RisleyBeams(const RisleyPattern& pattern, const AzimuthWindow& window, bool avx512)
      : pattern_(pattern), avx512_(avx512) {
    const auto& r = pattern;
    emitters_ = r.emitter_offsets_rad.size();
    for (const Eigen::Vector2d& e : r.emitter_offsets_rad) emitter_x_.push_back(e.x()), emitter_y_.push_back(e.y());
    shot_dt_s_ = emitters_ / r.point_rate_hz;
    dev1_ = r.prism1.deviation();
    dev2_ = r.prism2.deviation();
    const double w1 = 2 * core::kPi * r.prism1.rate_hz * shot_dt_s_;
    const double w2 = 2 * core::kPi * r.prism2.rate_hz * shot_dt_s_;
    step1_ = {std::cos(w1), std::sin(w1)};
    step2_ = {std::cos(w2), std::sin(w2)};
    const auto n = static_cast<std::size_t>(std::llround(r.point_rate_hz * r.integration_time_s));
    if (window.full()) {
      size_ = n;
      return;
    }
    // A window filters beams: tabulate the kept ones.
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d d = risley_direction(r, dev1_, dev2_, i);
      if (!window.contains(std::atan2(d.y(), d.x()))) continue;
      table_index_.push_back(i);
    }
    size_ = table_index_.size();
  }

  std::size_t size() const override { return size_; }

  void generate(std::size_t first, int count, float* dx, float* dy, float* dz, float* time_s,
                std::uint16_t* ring) const override {
    if (!table_index_.empty() || size_ == 0) {
      generate_windowed(first, count, dx, dy, dz, time_s, ring);
      return;
    }
    const RisleyPattern& r = pattern_;
    const bool z_up = r.boresight == RisleyPattern::Boresight::kZ;
    // Both prism angles exactly at the first shot of the call, then rotated shot by shot: a
    // block's beams depend only on its first index, never on which thread generates it.
    std::size_t shot = first / emitters_;
    std::size_t emitter = first % emitters_;
    const double t0 = static_cast<double>(shot) * shot_dt_s_;
    const double a1 = 2 * core::kPi * r.prism1.rate_hz * t0 + r.prism1.phase_rad;
    const double a2 = 2 * core::kPi * r.prism2.rate_hz * t0 + r.prism2.phase_rad;
    PrismState st{std::cos(a1), std::sin(a1), std::cos(a2), std::sin(a2), shot, emitter};
    const RisleyPass1 pass1{emitter_x_.data(), emitter_y_.data(), emitters_,  dev1_,      dev2_,
                            step1_.x(),        step1_.y(),        step2_.x(), step2_.y(), shot_dt_s_};
    const bool wide_pass1 = avx512_ && emitters_ >= 2 && emitters_ <= 8;  // one emitter: a lane a shot, no gain
    // Pass 1: the rotating deflections, a recurrence shot by shot (its products once a shot);
    // pass 2: the directions, independent polynomials the compiler vectorises.
    constexpr int kChunk = static_cast<int>(BeamGenerator::kBlock);
    float u[kChunk], v[kChunk];
    float* axial = z_up ? dz : dx;
    float* across1 = z_up ? dx : dy;
    float* across2 = z_up ? dy : dz;
    for (int chunk = 0; chunk < count; chunk += kChunk) {
      const int m = std::min(kChunk, count - chunk);
      (wide_pass1 ? risley_pass1_avx512 : risley_pass1_portable)(pass1, st, m, u, v, time_s + chunk, ring + chunk);
      (avx512_ ? risley_directions_avx512 : risley_directions_portable)(u, v, m, axial + chunk, across1 + chunk,
                                                                        across2 + chunk);
    }
  }

 private:
  // A window's beams, each evaluated exactly.
  void generate_windowed(std::size_t first, int count, float* dx, float* dy, float* dz, float* time_s,
                         std::uint16_t* ring) const {
    for (int k = 0; k < count; ++k) {
      const std::size_t i = table_index_[first + k];
      const Eigen::Vector3d d = risley_direction(pattern_, dev1_, dev2_, i);
      dx[k] = static_cast<float>(d.x());
      dy[k] = static_cast<float>(d.y());
      dz[k] = static_cast<float>(d.z());
      time_s[k] = static_cast<float>(static_cast<double>(i / emitters_) * shot_dt_s_);
      ring[k] = static_cast<std::uint16_t>(i % emitters_);
    }
  }

  const RisleyPattern& pattern_;
  bool avx512_;
  std::size_t size_ = 0;
  std::size_t emitters_ = 1;
  std::vector<double> emitter_x_, emitter_y_;  // the emitters' offsets (rad), for pass 1
  double shot_dt_s_ = 0.0;
  double dev1_ = 0.0, dev2_ = 0.0;
  Eigen::Vector2d step1_ = Eigen::Vector2d::UnitX(), step2_ = Eigen::Vector2d::UnitX();  // per shot
  std::vector<std::size_t> table_index_;                                                 // a window's beams
};

}  // namespace

std::unique_ptr<PatternBeams> risley_beams(const RisleyPattern& pattern, const AzimuthWindow& window, bool avx512) {
  return std::make_unique<RisleyBeams>(pattern, window, avx512);
}

}  // namespace granary::sim::detail
