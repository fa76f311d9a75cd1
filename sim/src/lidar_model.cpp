#include "granary/sim/lidar_model.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

#include "granary/core/pose.hpp"
#include "packet_kernel.hpp"

namespace granary::sim {
namespace {

// Plain strings for the field and what it expects: a frame validates its model, and a check that
// passes builds no string.
void require(bool condition, const std::string& model, const char* field, const char* expected) {
  if (!condition) throw std::invalid_argument(model + "." + field + ": expected " + expected);
}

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

// A run of one column's lasers; the outputs never alias the tables, which lets the compiler
// vectorise it. Also built for AVX-512, as risley_directions below.
__attribute__((always_inline)) inline void spinning_column(const float* __restrict laser_cos, const float* __restrict laser_sin,
                     const std::uint16_t* __restrict laser_ring, float column_cos, float column_sin, float time, int run,
                     float* __restrict dx, float* __restrict dy, float* __restrict dz, float* __restrict time_s,
                     std::uint16_t* __restrict ring) {
  for (int i = 0; i < run; ++i) {
    dx[i] = laser_cos[i] * column_cos;
    dy[i] = laser_cos[i] * column_sin;
    dz[i] = laser_sin[i];
    time_s[i] = time;
    ring[i] = laser_ring[i];
  }
}
void spinning_column_portable(const float* laser_cos, const float* laser_sin, const std::uint16_t* laser_ring,
                              float column_cos, float column_sin, float time, int run, float* dx, float* dy, float* dz,
                              float* time_s, std::uint16_t* ring) {
  spinning_column(laser_cos, laser_sin, laser_ring, column_cos, column_sin, time, run, dx, dy, dz, time_s, ring);
}
GRANARY_AVX512_TARGET void spinning_column_avx512(const float* laser_cos, const float* laser_sin,
                                                  const std::uint16_t* laser_ring, float column_cos,
                                                  float column_sin, float time, int run, float* dx, float* dy,
                                                  float* dz, float* time_s, std::uint16_t* ring) {
  spinning_column(laser_cos, laser_sin, laser_ring, column_cos, column_sin, time, run, dx, dy, dz, time_s, ring);
}

// Pass 1 of the Risley beams: the rotating deflections (u, v), each the emitter's offset plus
// both prisms' (p, q), summed in that order; the prisms turn by one step a shot (a recurrence).
struct RisleyPass1 {
  const double* ex;  // emitter offsets
  const double* ey;
  std::size_t emitters;
  double dev1, dev2;            // the prisms' deviations
  double cw1, sw1, cw2, sw2;    // one shot's rotation of each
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
GRANARY_AVX512_TARGET __attribute__((always_inline)) inline void risley_shot_avx512(
    const RisleyPass1& k, const PrismState& st, __mmask8 mask, __m512d x, __m512d y, float* u, float* v,
    float* time_s, std::uint16_t* ring) {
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
GRANARY_AVX512_TARGET void risley_directions_avx512(const float* u, const float* v, int m, float* axial,
                                                    float* across1, float* across2) {
  risley_directions(u, v, m, axial, across1, across2);
}

}  // namespace

double RisleyPrism::deviation() const {
  if (deviation_rad > 0.0) return deviation_rad;
  // Normal incidence on the flat face, refraction out of the wedge face (Snell).
  return std::asin(refractive_index * std::sin(wedge_angle_rad)) - wedge_angle_rad;
}

void LidarPhysics::validate(const std::string& name) const {
  require(min_range_m >= 0 && max_range_m > min_range_m && std::isfinite(max_range_m), name, "max_range_m",
          "a finite range above min_range_m >= 0");
  require(max_range_reflectivity > 0 && max_range_reflectivity <= 1, name, "max_range_reflectivity",
          "a reflectivity in (0, 1]");
  require(range_cap_m >= max_range_m && std::isfinite(range_cap_m), name, "range_cap_m",
          "a finite range >= max_range_m");
  require(range_noise_sigma_m >= 0 && std::isfinite(range_noise_sigma_m), name, "range_noise_sigma_m",
          "a non-negative number");
  require(range_noise_per_m >= 0 && range_noise_per_m < 1, name, "range_noise_per_m", "a number in [0, 1)");
  require(angular_jitter_sigma_rad >= 0 && angular_jitter_sigma_rad < 0.1, name, "angular_jitter_sigma_deg",
          "a non-negative angle below 5.7 deg");
  for (double r : reflectivity) require(r >= 0 && r <= 1, name, "reflectivity", "values in [0, 1]");
  require(beam_divergence_rad >= 0 && beam_divergence_rad < 0.1, name, "beam_divergence_deg",
          "a non-negative angle below 5.7 deg");
  require(divergence_subrays >= 2 && divergence_subrays <= 16, name, "divergence_subrays",
          "between 2 and 16 sub-rays");
  require(echo_separation_m > 0, name, "echo_separation_m", "a positive distance");
  require(dust_rate_per_m >= 0 && dust_rate_per_m < 10, name, "dust_rate_per_m", "a rate in [0, 10) per metre");
  require(max_returns >= 1 && max_returns <= 3, name, "max_returns", "1, 2 or 3");
}

std::string to_string(ReturnRule rule) {
  switch (rule) {
    case ReturnRule::kFirst: return "first";
    case ReturnRule::kStrongest: return "strongest";
    default: return "mean";
  }
}

void LidarModel::validate() const {
  require(!name.empty(), "lidar", "name", "a non-empty name");
  physics.validate(name);
  if (pattern == ScanPattern::kSpinning) {
    require(!spinning.elevations_rad.empty() && spinning.elevations_rad.size() <= 65535, name,
            "elevations_deg", "between 1 and 65535 lasers");
    for (double e : spinning.elevations_rad) {
      require(std::abs(e) < core::kPi / 2, name, "elevations_deg", "angles strictly within (-90, 90)");
    }
    require(spinning.columns > 0, name, "columns", "a positive number of firings per revolution");
    require(spinning.period_s > 0, name, "period_s", "a positive revolution period");
  } else if (pattern == ScanPattern::kRisley) {
    const double d1 = risley.prism1.deviation();
    const double d2 = risley.prism2.deviation();
    require(std::isfinite(d1) && std::isfinite(d2) && d1 >= 0 && d2 >= 0, name, "prisms",
            "wedges that refract (n sin(wedge) < 1) or positive deviations");
    double widest = 0;
    for (const auto& e : risley.emitter_offsets_rad) widest = std::max(widest, e.norm());
    require(!risley.emitter_offsets_rad.empty() && d1 + d2 + widest < 1.75, name, "prisms",
            "at least one emitter and a total deflection below 100 deg");
    require(risley.point_rate_hz > 0, name, "point_rate_hz", "a positive rate");
    require(risley.integration_time_s > 0 && risley.point_rate_hz * risley.integration_time_s < 5e7, name,
            "integration_time_s", "a positive time giving fewer than 5e7 points");
  } else {
    require(!table.directions.empty() && table.directions.size() == table.time_s.size() &&
                table.rings.size() == table.directions.size(),
            name, "pattern_csv", "at least one beam");
    require(table.integration_time_s >= 0, name, "integration_time_s", "a non-negative time");
  }
}

double LidarModel::frame_time_s() const {
  if (pattern == ScanPattern::kSpinning) return spinning.period_s;
  if (pattern == ScanPattern::kRisley) return risley.integration_time_s;
  if (table.integration_time_s > 0) return table.integration_time_s;
  return table.time_s.empty() ? 0.0 : static_cast<double>(table.time_s.back());
}

bool AzimuthWindow::contains(double azimuth_rad) const {
  if (full()) return true;
  double a = std::fmod(azimuth_rad - min_rad, 2 * core::kPi);
  if (a < 0) a += 2 * core::kPi;
  return a <= max_rad - min_rad;
}

namespace {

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

}  // namespace

BeamGenerator::BeamGenerator(const LidarModel& model, const AzimuthWindow& window, bool vectorised)
    : model_(&model), avx512_(vectorised && detail::avx512_path_available()) {
  model.validate();
  if (model.pattern == ScanPattern::kSpinning) {
    const auto& s = model.spinning;
    const std::size_t lasers = s.elevations_rad.size();
    std::vector<std::size_t> order(lasers);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return s.elevations_rad[a] < s.elevations_rad[b]; });
    laser_ring_.resize(lasers);
    for (std::size_t r = 0; r < lasers; ++r) laser_ring_[order[r]] = static_cast<std::uint16_t>(r);
    laser_cos_.reserve(lasers);
    laser_sin_.reserve(lasers);
    for (double e : s.elevations_rad) {
      laser_cos_.push_back(static_cast<float>(std::cos(e)));
      laser_sin_.push_back(static_cast<float>(std::sin(e)));
    }
    if (window.full()) {  // every column: columns_ stays empty
      size_ = static_cast<std::size_t>(s.columns) * lasers;
      return;
    }
    for (int c = 0; c < s.columns; ++c) {
      const double azimuth = 2 * core::kPi * c / s.columns;
      if (!window.contains(azimuth)) continue;
      columns_.push_back(c);
    }
    size_ = columns_.size() * lasers;
    return;
  }
  if (model.pattern == ScanPattern::kRisley) {
    const auto& r = model.risley;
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
    return;
  }
  const auto& t = model.table;
  for (std::size_t i = 0; i < t.directions.size(); ++i) {
    if (t.integration_time_s > 0 && t.time_s[i] >= t.integration_time_s) continue;
    if (!window.contains(std::atan2(t.directions[i].y(), t.directions[i].x()))) continue;
    table_index_.push_back(i);
  }
  size_ = table_index_.size();
}

void BeamGenerator::generate(std::size_t first, int count, float* dx, float* dy, float* dz, float* time_s,
                             std::uint16_t* ring) const {
  const LidarModel& m = *model_;
  if (m.pattern == ScanPattern::kSpinning) {
    // Column by column: each run of lasers is a loop the compiler vectorises.
    const std::size_t lasers = laser_cos_.size();
    std::size_t column = first / lasers;
    std::size_t laser = first % lasers;
    for (int k = 0; k < count; ++column, laser = 0) {
      const int run = static_cast<int>(std::min<std::size_t>(lasers - laser, static_cast<std::size_t>(count - k)));
      // The column's angle here, not in the constructor: a frame's trigonometry then runs in its
      // blocks, on every thread, instead of before them on one.
      const int c = columns_.empty() ? static_cast<int>(column) : columns_[column];
      const double azimuth = 2 * core::kPi * c / m.spinning.columns;
      const auto cc = static_cast<float>(std::cos(azimuth)), cs = static_cast<float>(std::sin(azimuth));
      const auto t = static_cast<float>(m.spinning.period_s * c / m.spinning.columns);
      (avx512_ ? spinning_column_avx512 : spinning_column_portable)(laser_cos_.data() + laser, laser_sin_.data() + laser,
                                                                    laser_ring_.data() + laser, cc, cs, t, run, dx + k,
                                                                    dy + k, dz + k, time_s + k, ring + k);
      k += run;
    }
    return;
  }
  if (m.pattern == ScanPattern::kTable) {
    for (int k = 0; k < count; ++k) {
      const std::size_t i = table_index_[first + k];
      dx[k] = m.table.directions[i].x();
      dy[k] = m.table.directions[i].y();
      dz[k] = m.table.directions[i].z();
      time_s[k] = m.table.time_s[i];
      ring[k] = m.table.rings[i];
    }
    return;
  }
  const RisleyPattern& r = m.risley;
  const bool z_up = r.boresight == RisleyPattern::Boresight::kZ;
  if (!table_index_.empty() || size_ == 0) {  // windowed: exact per beam
    for (int k = 0; k < count; ++k) {
      const std::size_t i = table_index_[first + k];
      const Eigen::Vector3d d = risley_direction(r, dev1_, dev2_, i);
      dx[k] = static_cast<float>(d.x());
      dy[k] = static_cast<float>(d.y());
      dz[k] = static_cast<float>(d.z());
      time_s[k] = static_cast<float>(static_cast<double>(i / emitters_) * shot_dt_s_);
      ring[k] = static_cast<std::uint16_t>(i % emitters_);
    }
    return;
  }
  // Both prism angles exactly at the first shot of the call, then rotated shot by shot: a
  // block's beams depend only on its first index, never on which thread generates it.
  std::size_t shot = first / emitters_;
  std::size_t emitter = first % emitters_;
  const double t0 = static_cast<double>(shot) * shot_dt_s_;
  const double a1 = 2 * core::kPi * r.prism1.rate_hz * t0 + r.prism1.phase_rad;
  const double a2 = 2 * core::kPi * r.prism2.rate_hz * t0 + r.prism2.phase_rad;
  PrismState st{std::cos(a1), std::sin(a1), std::cos(a2), std::sin(a2), shot, emitter};
  const RisleyPass1 pass1{emitter_x_.data(), emitter_y_.data(), emitters_, dev1_, dev2_, step1_.x(), step1_.y(),
                          step2_.x(), step2_.y(), shot_dt_s_};
  const bool wide_pass1 = avx512_ && emitters_ >= 2 && emitters_ <= 8;  // one emitter: a lane a shot, no gain
  // Pass 1: the rotating deflections, a recurrence shot by shot (its products once a shot);
  // pass 2: the directions, independent polynomials the compiler vectorises.
  constexpr int kChunk = static_cast<int>(kBlock);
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

std::vector<Beam> scan_beams(const LidarModel& model, const AzimuthWindow& window) {
  const BeamGenerator gen(model, window);
  std::vector<Beam> beams(gen.size());
  std::vector<float> dx(BeamGenerator::kBlock), dy(BeamGenerator::kBlock), dz(BeamGenerator::kBlock),
      t(BeamGenerator::kBlock);
  std::vector<std::uint16_t> ring(BeamGenerator::kBlock);
  for (std::size_t i = 0; i < gen.size(); i += BeamGenerator::kBlock) {
    const int n = static_cast<int>(std::min(BeamGenerator::kBlock, gen.size() - i));
    gen.generate(i, n, dx.data(), dy.data(), dz.data(), t.data(), ring.data());
    for (int k = 0; k < n; ++k) {
      beams[i + k].direction = Eigen::Vector3d(dx[k], dy[k], dz[k]).normalized();
      beams[i + k].ring = ring[k];
      beams[i + k].time_s = t[k];
    }
  }
  return beams;
}

std::string to_string(Density density) { return density == Density::kDense ? "dense" : "sparse"; }

}  // namespace granary::sim
