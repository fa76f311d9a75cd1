#include "general_echo_path.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "granary/core/units.hpp"
#include "granary/sim/random.hpp"
#include "return_physics.hpp"

namespace granary::sim::detail {
namespace {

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

// The sensor's pose over a block: at the scan's start (in float, as the rays use it) and what a
// moving sensor needs for each beam's own pose at its firing time.
struct BlockPose {
  Eigen::Matrix3f R_world_sensor;
  Eigen::Vector3f t_world_sensor;
  bool moving;
  Eigen::Isometry3d T_sensor_base;
};

// One packet's rays in the world: directions, origins and, for jitter and sub-rays, two unit
// vectors completing each direction to an orthonormal basis.
struct PacketRays {
  float wx[kPacket], wy[kPacket], wz[kPacket], ox[kPacket], oy[kPacket], oz[kPacket];
  float e1[kPacket][3], e2[kPacket][3];
};

// One packet's hits, sub-ray by sub-ray: each beam's range, face (-1: no hit) and cos(incidence).
struct SubrayHits {
  float range[kPacket][kMaxSubrays], cos_incidence[kPacket][kMaxSubrays];
  int face[kPacket][kMaxSubrays];
};

// The steps below run once a packet or once a beam inside trace_general_block's loop: forced
// inline, so that the compiler sees the loop as one function (its arrays on one stack, no calls).

// The packet's beam directions and origins in the world, at each beam's firing time when moving;
// then each direction's basis when jitter or sub-rays need it.
__attribute__((always_inline)) inline void world_rays(const ScanRequest& request, const ScanSetup& s,
                                                      const BlockPose& pose, const float* dx, const float* dy,
                                                      const float* dz, const float* tm, PacketRays& rays) {
  if (!pose.moving) {
    const Eigen::Matrix3f& R = pose.R_world_sensor;
    const Eigen::Vector3f& o = pose.t_world_sensor;
    for (int k = 0; k < kPacket; ++k) {
      rays.wx[k] = R(0, 0) * dx[k] + R(0, 1) * dy[k] + R(0, 2) * dz[k];
      rays.wy[k] = R(1, 0) * dx[k] + R(1, 1) * dy[k] + R(1, 2) * dz[k];
      rays.wz[k] = R(2, 0) * dx[k] + R(2, 1) * dy[k] + R(2, 2) * dz[k];
      rays.ox[k] = o.x(), rays.oy[k] = o.y(), rays.oz[k] = o.z();
    }
  } else {
    for (int k = 0; k < kPacket; ++k) {
      const Eigen::Isometry3d T_world_sensor_t =
          request.T_world_sensor * pose.T_sensor_base * request.motion.T_base0_base(tm[k]) * request.T_base_sensor;
      const Eigen::Vector3d w = T_world_sensor_t.linear() * Eigen::Vector3d(dx[k], dy[k], dz[k]);
      rays.wx[k] = static_cast<float>(w.x()), rays.wy[k] = static_cast<float>(w.y());
      rays.wz[k] = static_cast<float>(w.z());
      const Eigen::Vector3d t = T_world_sensor_t.translation();
      rays.ox[k] = static_cast<float>(t.x()), rays.oy[k] = static_cast<float>(t.y());
      rays.oz[k] = static_cast<float>(t.z());
    }
  }
  if (s.jitter || s.subrays > 1) {
    for (int k = 0; k < kPacket; ++k) basis_of(rays.wx[k], rays.wy[k], rays.wz[k], rays.e1[k], rays.e2[k]);
  }
}

// Angular jitter: each of the packet's n beams (from beam `first` on) goes astray by its own
// draws; the sensor still reports its nominal direction.
__attribute__((always_inline)) inline void jitter_rays(const ScanSetup& s, std::size_t first, int n, PacketRays& rays) {
  for (int k = 0; k < n; ++k) {
    const std::uint64_t base = (first + k) * kSlots;
    const float g1 = s.jitter_sigma * fast_normalf(s.seed, base + kJitter1, s.normal_pairs);
    const float g2 = s.jitter_sigma * fast_normalf(s.seed, base + kJitter2, s.normal_pairs);
    float x = rays.wx[k] + g1 * rays.e1[k][0] + g2 * rays.e2[k][0];
    float y = rays.wy[k] + g1 * rays.e1[k][1] + g2 * rays.e2[k][1];
    float z = rays.wz[k] + g1 * rays.e1[k][2] + g2 * rays.e2[k][2];
    const float inv = 1.0f / std::sqrt(x * x + y * y + z * z);
    rays.wx[k] = x * inv, rays.wy[k] = y * inv, rays.wz[k] = z * inv;
  }
}

// Traces the packet: each beam's ray, or for a divergent beam its sub-rays (the axis, then a ring
// on the beam's cone). A single-echo scan keeps the hits in `hits` at beam `at` of the block; any
// other gathers them per beam in `out`.
__attribute__((always_inline)) inline void trace_packet(const RayCaster& caster, const ScanSetup& s,
                                                        const PacketRays& rays, const int* valid, int n,
                                                        RTCRayHit16& rh, BlockHits& hits, int at, SubrayHits& out) {
  for (int sub = 0; sub < s.subrays; ++sub) {
    float cphi = 0, sphi = 0;
    if (sub > 0) {
      const double phi = 2 * core::kPi * (sub - 1) / (s.subrays - 1);
      cphi = static_cast<float>(std::cos(phi)) * s.cone_sin;
      sphi = static_cast<float>(std::sin(phi)) * s.cone_sin;
    }
    const float cc = sub > 0 ? s.cone_cos : 1.0f;
    for (int k = 0; k < kPacket; ++k) {
      float x = rays.wx[k], y = rays.wy[k], z = rays.wz[k];
      if (sub > 0) {
        x = cc * x + cphi * rays.e1[k][0] + sphi * rays.e2[k][0];
        y = cc * y + cphi * rays.e1[k][1] + sphi * rays.e2[k][1];
        z = cc * z + cphi * rays.e1[k][2] + sphi * rays.e2[k][2];
      }
      rh.ray.org_x[k] = rays.ox[k];
      rh.ray.org_y[k] = rays.oy[k];
      rh.ray.org_z[k] = rays.oz[k];
      rh.ray.dir_x[k] = x;
      rh.ray.dir_y[k] = y;
      rh.ray.dir_z[k] = z;
      rh.ray.tfar[k] = s.far;
      rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
    }
    caster.intersect16(valid, rh);
    if (s.single_echo) {  // one ray, one echo per beam: keep the hit
      keep_hits(rh, hits, at);
      continue;
    }
    for (int k = 0; k < n; ++k) {
      if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) {
        out.face[k][sub] = -1;
        continue;
      }
      out.face[k][sub] = static_cast<int>(rh.hit.primID[k]);
      out.range[k][sub] = rh.ray.tfar[k];
      out.cos_incidence[k][sub] = cos_incidence(rh.hit.Ng_x[k], rh.hit.Ng_y[k], rh.hit.Ng_z[k], rh.ray.dir_x[k],
                                                rh.ray.dir_y[k], rh.ray.dir_z[k]);
    }
  }
}

// Dust in the air before the first surface (or the range cap): with probability
// 1 - exp(-rate x free path) an echo at a uniform range along it, ahead of the surface's echoes
// and as many of them as the sensor still keeps. Returns the beam's echoes.
__attribute__((always_inline)) inline int add_dust_echo(const ScanSetup& s, const LidarPhysics& p, std::uint64_t base,
                                                        Echo* echoes, int count) {
  const double surface = count > 0 ? echoes[0].range_m : s.cap;
  const double free_path = std::max(0.0, surface - p.min_range_m);
  if (!(fast_uniform01(s.seed, base + kDustHit) < -std::expm1(-p.dust_rate_per_m * free_path))) return count;
  const Echo dust{static_cast<float>(p.min_range_m + free_path * fast_uniform01(s.seed, base + kDustRange)), -1, 1.0f};
  if (p.max_returns == 1) {
    echoes[0] = dust;
    return 1;
  }
  for (int j = std::min(count, p.max_returns - 1); j > 0; --j) echoes[j] = echoes[j - 1];
  echoes[0] = dust;
  return std::min(count + 1, p.max_returns);
}

// Beam k's echoes (at most max_returns, and so 3) from its sub-rays' hits, by the return rule,
// then the dust's; `base` is its draws' counter.
__attribute__((always_inline)) inline int beam_echoes(const ScanSetup& s, const LidarPhysics& p, const SubrayHits& hits,
                                                      int k, std::uint64_t base, Echo* echoes) {
  int count = 0;
  if (s.subrays == 1) {
    if (hits.face[k][0] >= 0) echoes[count++] = {hits.range[k][0], hits.face[k][0], hits.cos_incidence[k][0]};
  } else {
    count = combine_subrays(s, hits.range[k], hits.face[k], hits.cos_incidence[k], s.subrays, echoes);
  }
  if (s.dust) count = add_dust_echo(s, p, base, echoes, count);
  return count;
}

// The points of beam i's echoes that return (a surface echo by return_physics.hpp, a dust echo
// when beyond min_range), at `write` on, along the beam's sensor-frame direction. Returns where
// the next point goes.
__attribute__((always_inline)) inline core::LidarPoint* write_echo_points(const ScanSetup& s, const LidarPhysics& p,
                                                                          const Echo* echoes, int count,
                                                                          std::uint64_t base, const BlockBeams& beams,
                                                                          std::size_t i, core::LidarPoint* write) {
  for (int j = 0; j < count; ++j) {
    const Echo& e = echoes[j];
    float range = e.range_m;
    core::LidarPoint& pt = *write;
    if (e.face < 0) {
      if (range < s.min_range) continue;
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
    pt.x = range * beams.dx[i];
    pt.y = range * beams.dy[i];
    pt.z = range * beams.dz[i];
    pt.ring = beams.ring[i];
    pt.time = beams.time[i];
    ++write;
  }
  return write;
}

}  // namespace

std::size_t trace_general_block(const RayCaster& caster, const ScanRequest& request, const ScanSetup& s,
                                const BlockBeams& beams, std::size_t first_beam, std::size_t count, RTCRayHit16& rh,
                                BlockHits& hits, core::LidarPoint* out) {
  const LidarPhysics& p = *s.physics;
  const BlockPose pose{request.T_world_sensor.linear().cast<float>(),
                       request.T_world_sensor.translation().cast<float>(), request.motion.moving(),
                       request.T_base_sensor.inverse()};
  alignas(64) int valid[kPacket];
  PacketRays rays;
  SubrayHits sub;
  core::LidarPoint* write = out;
  for (std::size_t first = first_beam; first < first_beam + count; first += kPacket) {
    const int n = static_cast<int>(std::min<std::size_t>(kPacket, first_beam + count - first));
    const std::size_t at = first - first_beam;
    for (int k = 0; k < kPacket; ++k) valid[k] = k < n ? -1 : 0;
    world_rays(request, s, pose, beams.dx + at, beams.dy + at, beams.dz + at, beams.time + at, rays);
    if (s.jitter) jitter_rays(s, first, n, rays);
    trace_packet(caster, s, rays, valid, n, rh, hits, static_cast<int>(at), sub);
    if (s.single_echo) continue;
    for (int k = 0; k < n; ++k) {
      const std::uint64_t base = (first + k) * kSlots;
      Echo echoes[4];
      const int echo_count = beam_echoes(s, p, sub, k, base, echoes);
      write = write_echo_points(s, p, echoes, echo_count, base, beams, at + k, write);
    }
  }
  return static_cast<std::size_t>(write - out);
}

}  // namespace granary::sim::detail
