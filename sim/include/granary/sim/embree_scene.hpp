// RAII wrappers around an Embree 3 device and scene, and the ray caster built on them.
// Embree errors reach the device's error callback, are recorded there and surface as exceptions.
#pragma once

#include <embree3/rtcore.h>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "granary/scenes/scene.hpp"

namespace granary::sim {

class EmbreeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class EmbreeDevice {
 public:
  explicit EmbreeDevice(const std::string& config = "");
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDevice get() const { return device_; }
  // Throws EmbreeError if any Embree call on this device reported an error since the last check.
  void throw_if_error(const std::string& context);

 private:
  static void on_error(void* user, RTCError code, const char* message);
  RTCDevice device_ = nullptr;
  RTCError error_ = RTC_ERROR_NONE;
  std::string message_;
};

struct RayHit {
  bool hit = false;
  double range_m = 0.0;                              // distance along the unit direction
  int face = -1;                                     // face index in the scene mesh
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit geometric normal, facing the ray
};

// The truth the casting loop writes into a point of a hit face, by Embree primitive id (the face's
// normal comes with the hit): the plane id (24 bits, two's complement; scenes::kMaxPlanes) and
// the class (8 bits) in one word, so that one load, or one gather of a packet's sixteen lanes,
// fetches both.
struct FaceRecord {
  std::uint32_t word;  // plane_id << 8 | label

  static FaceRecord of(int plane_id, scenes::SemanticClass label) {
    return {static_cast<std::uint32_t>(plane_id) << 8 | static_cast<std::uint32_t>(label)};
  }
  std::int32_t plane_id() const { return static_cast<std::int32_t>(word) >> 8; }    // -1 if none
  std::uint16_t label() const { return static_cast<std::uint16_t>(word & 0xffu); }  // scenes::SemanticClass
};
static_assert(sizeof(FaceRecord) == 4);

// Sets the fields of an N-ray Embree packet that a trace only reads (tnear 0, time 0, every mask
// bit, lane ids, no flags, no instance). rtcIntersect1/8/16 write only tfar and the hit, so a
// packet reused trace after trace needs them once; tfar, geomID and the rays per trace.
template <int N, class Packet>
void set_read_only_ray_fields(Packet& packet) {
  for (int k = 0; k < N; ++k) {
    packet.ray.tnear[k] = 0.0f;
    packet.ray.time[k] = 0.0f;
    packet.ray.mask[k] = 0xffffffffu;
    packet.ray.id[k] = static_cast<unsigned>(k);
    packet.ray.flags[k] = 0;
    packet.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
  }
}

struct Ray {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  Eigen::Vector3f direction = Eigen::Vector3f::UnitX();  // unit length
  float near_m = 0.0f;
  float far_m = 1e30f;
};

// Owns an Embree scene of one granary Scene's triangles; primitive id == mesh face index.
class RayCaster {
 public:
  explicit RayCaster(const scenes::Scene& scene);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  RayHit cast(const Ray& ray) const;
  // Casts all rays, in parallel, in coherent packets of 16; hits[i] answers rays[i].
  void cast(const std::vector<Ray>& rays, std::vector<RayHit>& hits) const;

  // One coherent packet of 16 (rtcIntersect16; valid[k] = -1 for live lanes, 0 otherwise): the
  // fastest of rtcIntersect1 / 8 / 16 / 1M on this machine (docs/benchmarks.md).
  void intersect16(const int* valid, RTCRayHit16& packet) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect16(valid, scene_, &context, &packet);
  }
  // The truth of each face, by Embree primitive id, for the casting loop.
  const std::vector<FaceRecord>& faces() const { return faces_; }
  RTCScene handle() const { return scene_; }

 private:
  std::shared_ptr<EmbreeDevice> device_;
  RTCScene scene_ = nullptr;
  std::vector<FaceRecord> faces_;
};

}  // namespace granary::sim
