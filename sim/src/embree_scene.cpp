#include "granary/sim/embree_scene.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <limits>

namespace granary::sim {
namespace {

const char* error_name(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE:
      return "none";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
    default:
      return "unknown error";
  }
}

}  // namespace

EmbreeDevice::EmbreeDevice(const std::string& config) {
  device_ = rtcNewDevice(config.empty() ? nullptr : config.c_str());
  if (device_ == nullptr) {
    throw EmbreeError(std::string("Embree: cannot create device: ") + error_name(rtcGetDeviceError(nullptr)));
  }
  rtcSetDeviceErrorFunction(device_, &EmbreeDevice::on_error, this);
}

EmbreeDevice::~EmbreeDevice() {
  if (device_ != nullptr) rtcReleaseDevice(device_);
}

void EmbreeDevice::on_error(void* user, RTCError code, const char* message) {
  auto* self = static_cast<EmbreeDevice*>(user);
  if (self->error_ == RTC_ERROR_NONE) {  // keep the first error: later ones are usually fallout
    self->error_ = code;
    self->message_ = message != nullptr ? message : "";
  }
}

void EmbreeDevice::throw_if_error(const std::string& context) {
  if (error_ == RTC_ERROR_NONE) return;
  const std::string what = "Embree error (" + std::string(error_name(error_)) + ") in " + context +
                           (message_.empty() ? "" : ": " + message_);
  error_ = RTC_ERROR_NONE;
  message_.clear();
  throw EmbreeError(what);
}

RayCaster::RayCaster(const scenes::Scene& scene) : device_(std::make_shared<EmbreeDevice>()) {
  const auto& mesh = scene.mesh();
  if (mesh.n_faces() == 0) throw EmbreeError("RayCaster: the scene has no faces");
  RTCDevice device = device_->get();
  scene_ = rtcNewScene(device);
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), mesh.n_vertices()));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), mesh.n_faces()));
  device_->throw_if_error("RayCaster buffer allocation");
  for (const auto& v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    for (int k = 0; k < 3; ++k) vertices[3 * v.idx() + k] = static_cast<float>(p[k]);
  }
  for (const auto& f : mesh.faces()) {
    int k = 0;
    for (const auto& v : mesh.fv_range(f)) indices[3 * f.idx() + k++] = static_cast<unsigned>(v.idx());
  }
  // The Embree tutorials' order: commit the geometry, attach it, release our reference.
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene_, geometry);
  rtcReleaseGeometry(geometry);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  // A LiDAR scene is built once and traced millions of times: spend on the BVH.
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
  rtcCommitScene(scene_);
  device_->throw_if_error("RayCaster scene build");
  faces_.resize(mesh.n_faces());
  for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
    const scenes::FaceTruth truth = scene.truth(static_cast<int>(f));
    faces_[f] = FaceRecord::of(truth.plane_id, truth.semantic);
  }
}

RayCaster::~RayCaster() {
  if (scene_ != nullptr) rtcReleaseScene(scene_);
}

RayHit RayCaster::cast(const Ray& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = ray.origin.x();
  rh.ray.org_y = ray.origin.y();
  rh.ray.org_z = ray.origin.z();
  rh.ray.dir_x = ray.direction.x();
  rh.ray.dir_y = ray.direction.y();
  rh.ray.dir_z = ray.direction.z();
  rh.ray.tnear = ray.near_m;
  rh.ray.tfar = ray.far_m;
  rh.ray.time = 0.0f;
  rh.ray.mask = std::numeric_limits<unsigned>::max();
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context, &rh);

  RayHit out;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return out;
  out.hit = true;
  out.range_m = rh.ray.tfar;
  out.face = static_cast<int>(rh.hit.primID);
  Eigen::Vector3d n(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
  n.normalize();
  if (n.dot(ray.direction.cast<double>()) > 0.0) n = -n;
  out.normal = n;
  return out;
}

void RayCaster::cast(const std::vector<Ray>& rays, std::vector<RayHit>& hits) const {
  hits.resize(rays.size());
  const std::size_t packets = (rays.size() + 15) / 16;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, packets, 16), [&](const tbb::blocked_range<std::size_t>& range) {
    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[16];
    for (std::size_t p = range.begin(); p != range.end(); ++p) {
      const std::size_t first = 16 * p;
      for (int k = 0; k < 16; ++k) {
        const std::size_t i = first + k;
        valid[k] = i < rays.size() ? -1 : 0;
        const Ray& ray = rays[i < rays.size() ? i : first];
        rh.ray.org_x[k] = ray.origin.x();
        rh.ray.org_y[k] = ray.origin.y();
        rh.ray.org_z[k] = ray.origin.z();
        rh.ray.dir_x[k] = ray.direction.x();
        rh.ray.dir_y[k] = ray.direction.y();
        rh.ray.dir_z[k] = ray.direction.z();
        rh.ray.tnear[k] = ray.near_m;
        rh.ray.tfar[k] = ray.far_m;
        rh.ray.time[k] = 0.0f;
        rh.ray.mask[k] = std::numeric_limits<unsigned>::max();
        rh.ray.id[k] = static_cast<unsigned>(k);
        rh.ray.flags[k] = 0;
        rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
      }
      intersect16(valid, rh);
      for (int k = 0; k < 16 && first + k < rays.size(); ++k) {
        RayHit& out = hits[first + k];
        out = RayHit{};
        if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
        out.hit = true;
        out.range_m = rh.ray.tfar[k];
        out.face = static_cast<int>(rh.hit.primID[k]);
        Eigen::Vector3d n(rh.hit.Ng_x[k], rh.hit.Ng_y[k], rh.hit.Ng_z[k]);
        n.normalize();
        if (n.dot(rays[first + k].direction.cast<double>()) > 0.0) n = -n;
        out.normal = n;
      }
    }
  });
}

}  // namespace granary::sim
