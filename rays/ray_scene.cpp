// Embree 3 BVH over a TaggedMesh, and bundles of rays against it.
//
// Why the recentering: Embree works in single precision. Parts in STEP files
// often sit far from the origin (assembly coordinates), so vertices and ray
// origins are shifted by the mesh's bounding-box centre before they are
// rounded to float; distances along rays are unchanged by the shift.
#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>

#include "demold/rays.hpp"

namespace demold {
namespace {

void embree_error(void* /*user*/, RTCError code, const char* message) {
  // Embree reports misuse and out-of-memory here; these are bugs or resource
  // failures, never bad input, so they are loud.
  std::fprintf(stderr, "demold: embree error %d: %s\n", static_cast<int>(code),
               message ? message : "");
}

float min3(float a, float b, float c) { return std::min(a, std::min(b, c)); }

}  // namespace

struct RayScene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  const TaggedMesh* mesh = nullptr;
  Vec3 centre;
  bool packets8 = false;
  double coplanar_cos = 0;
  std::vector<Vec3> normals;  // unit, per triangle

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  void fill(const Ray& r, RTCRayHit& rh) const {
    const Vec3 o = r.origin - centre;
    rh.ray.org_x = static_cast<float>(o.x);
    rh.ray.org_y = static_cast<float>(o.y);
    rh.ray.org_z = static_cast<float>(o.z);
    rh.ray.dir_x = static_cast<float>(r.direction.x);
    rh.ray.dir_y = static_cast<float>(r.direction.y);
    rh.ray.dir_z = static_cast<float>(r.direction.z);
    rh.ray.tnear = r.t_near;
    rh.ray.tfar = r.t_far;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.flags = 0;
    rh.ray.time = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  }

  bool coplanar(const RayHit& h, const Ray& r) const;
  RayHit trace_past_coplanar(Ray r, RayHit h) const;

  RayHit result(unsigned geom, unsigned prim, float t, float u, float v) const {
    RayHit h;
    if (geom == RTC_INVALID_GEOMETRY_ID) return h;
    h.triangle = prim;
    h.face = mesh->triangle_face[prim];
    h.t = t;
    h.u = u;
    h.v = v;
    h.edge_closeness = min3(u, v, 1.0f - u - v);
    return h;
  }
};

RayScene::RayScene(const TaggedMesh& mesh, const SceneParams& params)
    : impl_(std::make_unique<Impl>()) {
  const auto start = std::chrono::steady_clock::now();
  impl_->mesh = &mesh;
  impl_->coplanar_cos = params.coplanar_cos;
  impl_->normals.resize(mesh.triangles.size());
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    impl_->normals[t] = mesh.triangle_normal(t);
  impl_->device = rtcNewDevice(nullptr);
  if (!impl_->device) {
    // Under an address-space cap (--max-memory) this is where memory runs
    // out first: Embree reserves its thread pool's stacks.
    if (rtcGetDeviceError(nullptr) == RTC_ERROR_OUT_OF_MEMORY)
      throw std::bad_alloc();
    throw std::runtime_error("cannot create Embree device");
  }
  rtcSetDeviceErrorFunction(impl_->device, embree_error, nullptr);
  impl_->packets8 =
      rtcGetDeviceProperty(impl_->device,
                           RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED) != 0;

  BBox box;
  for (const Vec3& p : mesh.vertices) box.add(p);
  impl_->centre = box.empty() ? Vec3{} : (box.lo + box.hi) * 0.5;

  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->scene,
                   params.robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE);
  rtcSetSceneBuildQuality(impl_->scene, params.high_quality
                                            ? RTC_BUILD_QUALITY_HIGH
                                            : RTC_BUILD_QUALITY_MEDIUM);
  if (!mesh.triangles.empty()) {
    RTCGeometry geom =
        rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* verts = static_cast<float*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
        mesh.vertices.size()));
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
      const Vec3 p = mesh.vertices[i] - impl_->centre;
      verts[3 * i + 0] = static_cast<float>(p.x);
      verts[3 * i + 1] = static_cast<float>(p.y);
      verts[3 * i + 2] = static_cast<float>(p.z);
    }
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
        mesh.triangles.size()));
    for (size_t t = 0; t < mesh.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) idx[3 * t + k] = mesh.triangles[t][k];
    rtcCommitGeometry(geom);
    rtcAttachGeometry(impl_->scene, geom);
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(impl_->scene);
  build_ms_ = std::chrono::duration<double, std::milli>(
                  std::chrono::steady_clock::now() - start)
                  .count();
}

RayScene::~RayScene() = default;

bool RayScene::Impl::coplanar(const RayHit& h, const Ray& r) const {
  return h.hit() &&
         std::abs(dot(normals[h.triangle], r.direction)) < coplanar_cos;
}

RayHit RayScene::Impl::trace_past_coplanar(Ray r, RayHit h) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  // Each skipped triangle is behind the new t_near, so this ends; the bound
  // only guards against a pathological fan of coplanar triangles.
  for (int guard = 0; guard < 64 && coplanar(h, r); ++guard) {
    r.t_near = h.t + std::max(1e-5f, 1e-6f * h.t);
    RTCRayHit rh;
    fill(r, rh);
    rtcIntersect1(scene, &ctx, &rh);
    h = result(rh.hit.geomID, rh.hit.primID, rh.ray.tfar, rh.hit.u, rh.hit.v);
  }
  return h;
}

namespace {

// What Embree accepts (RayK::valid): Debian's build asserts it and aborts
// the process on a ray with a non-finite origin or direction.
bool valid_ray(const Ray& r) {
  return std::isfinite(r.origin.x) && std::isfinite(r.origin.y) &&
         std::isfinite(r.origin.z) && std::isfinite(r.direction.x) &&
         std::isfinite(r.direction.y) && std::isfinite(r.direction.z) &&
         r.t_near >= 0 && !(r.t_far < 0) && !std::isnan(r.t_far);
}

}  // namespace

RayHit RayScene::intersect(const Ray& ray) const {
  if (!valid_ray(ray)) return RayHit{};  // no hit: nothing it could meet
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  impl_->fill(ray, rh);
  rtcIntersect1(impl_->scene, &ctx, &rh);
  const RayHit h = impl_->result(rh.hit.geomID, rh.hit.primID, rh.ray.tfar,
                                 rh.hit.u, rh.hit.v);
  return impl_->trace_past_coplanar(ray, h);
}

void RayScene::intersect(const std::vector<Ray>& rays,
                         std::vector<RayHit>& hits) const {
  hits.assign(rays.size(), RayHit{});
  const size_t packets = (rays.size() + 7) / 8;
  tbb::parallel_for(
      tbb::blocked_range<size_t>(0, packets, 64),
      [&](const tbb::blocked_range<size_t>& range) {
        RTCIntersectContext incoherent, coherent;
        rtcInitIntersectContext(&incoherent);
        rtcInitIntersectContext(&coherent);
        coherent.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        for (size_t p = range.begin(); p != range.end(); ++p) {
          const size_t first = p * 8;
          const size_t count = std::min<size_t>(8, rays.size() - first);
          // The coherent hint is only a hint for single rays, but Embree's
          // coherent packet traversal returns wrong hits when a packet mixes
          // directions (seen with +d/-d pairs): use it only for packets of
          // one direction.
          bool same_direction = true;
          for (size_t i = first + 1; i < first + count; ++i)
            same_direction &= rays[i].direction.x == rays[first].direction.x &&
                              rays[i].direction.y == rays[first].direction.y &&
                              rays[i].direction.z == rays[first].direction.z;
          RTCIntersectContext& ctx = same_direction ? coherent : incoherent;
          if (!impl_->packets8) {
            for (size_t i = first; i < first + count; ++i) {
              if (!valid_ray(rays[i])) continue;
              RTCRayHit rh;
              impl_->fill(rays[i], rh);
              rtcIntersect1(impl_->scene, &ctx, &rh);
              hits[i] = impl_->trace_past_coplanar(
                  rays[i], impl_->result(rh.hit.geomID, rh.hit.primID,
                                         rh.ray.tfar, rh.hit.u, rh.hit.v));
            }
            continue;
          }
          alignas(32) int valid[8];
          alignas(32) RTCRayHit8 packet;
          for (int k = 0; k < 8; ++k) {
            valid[k] = k < static_cast<int>(count) && valid_ray(rays[first + k])
                           ? -1
                           : 0;
            RTCRayHit rh;
            impl_->fill(rays[first + (k < static_cast<int>(count) ? k : 0)],
                        rh);
            packet.ray.org_x[k] = rh.ray.org_x;
            packet.ray.org_y[k] = rh.ray.org_y;
            packet.ray.org_z[k] = rh.ray.org_z;
            packet.ray.dir_x[k] = rh.ray.dir_x;
            packet.ray.dir_y[k] = rh.ray.dir_y;
            packet.ray.dir_z[k] = rh.ray.dir_z;
            packet.ray.tnear[k] = rh.ray.tnear;
            packet.ray.tfar[k] = rh.ray.tfar;
            packet.ray.mask[k] = rh.ray.mask;
            packet.ray.flags[k] = 0;
            packet.ray.time[k] = 0;
            packet.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
            packet.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
          }
          rtcIntersect8(valid, impl_->scene, &ctx, &packet);
          for (size_t k = 0; k < count; ++k)
            if (valid[k])
              hits[first + k] = impl_->trace_past_coplanar(
                  rays[first + k],
                  impl_->result(packet.hit.geomID[k], packet.hit.primID[k],
                                packet.ray.tfar[k], packet.hit.u[k],
                                packet.hit.v[k]));
        }
      });
}

}  // namespace demold
