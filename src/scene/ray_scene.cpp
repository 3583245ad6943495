#include "skein/scene/ray_scene.h"

#include "skein/error.h"

#include <embree3/rtcore.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>

namespace skein::scene {
namespace {

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) {
    return a;
  }
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) {
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    return a + d1 / (d1 - d3) * ab;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) {
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    return a + d2 / (d2 - d6) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  }
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

struct Object {
  std::shared_ptr<const mesh::TriangleMesh> mesh;
  RTCGeometry geometry = nullptr;  // attached to the scene with geomID == the object's id
  geometry::BoundingBox bounds;
  bool alive = false;
};

// A hit as Embree reports it: distance, unnormalised geometric normal, barycentrics, ids.
Hit toHit(const geometry::Ray& ray, float t, const std::array<float, 3>& ng, float u, float v,
          unsigned object, unsigned triangle) {
  Hit h;
  h.t = t;
  h.point = ray.at(h.t);
  h.normal = Vec3(ng[0], ng[1], ng[2]).normalized();
  h.frontFacing = h.normal.dot(ray.direction) < 0.0;
  h.object = object;
  h.triangle = triangle;
  h.barycentric = {u, v};
  return h;
}

// A hit recorded by the all-hits context filter.
struct RawHit {
  float t;
  std::array<float, 3> ng;
  float u;
  float v;
  unsigned object;
  unsigned triangle;
};

// RTCIntersectContext must be the first member: Embree passes the context pointer through.
struct CollectContext {
  RTCIntersectContext context;
  std::vector<RawHit>* hits;
};

void collectFilter(const RTCFilterFunctionNArguments* args) {
  const auto* ctx = reinterpret_cast<const CollectContext*>(args->context);
  const auto* ray = reinterpret_cast<const RTCRay*>(args->ray);
  const auto* hit = reinterpret_cast<const RTCHit*>(args->hit);
  ctx->hits->push_back(
      {ray->tfar, {hit->Ng_x, hit->Ng_y, hit->Ng_z}, hit->u, hit->v, hit->geomID, hit->primID});
  args->valid[0] = 0;  // reject, so traversal goes on and reports every hit
}

struct ClosestQuery {
  const std::vector<Object>* objects;
  Vec3 p;
  double best;  // distance of the best point so far (or the caller's maxDistance)
  float slack;  // absolute float-rounding margin for Embree's culling
  std::optional<ClosestPoint> result;
};

bool closestCallback(RTCPointQueryFunctionArguments* args) {
  auto* q = static_cast<ClosestQuery*>(args->userPtr);
  const mesh::TriangleMesh& m = *(*q->objects)[args->geomID].mesh;
  const Vec3i& tri = m.triangles[args->primID];
  const Vec3& a = m.vertices[tri[0]];
  const Vec3& b = m.vertices[tri[1]];
  const Vec3& v = m.vertices[tri[2]];
  // The distance to the triangle's box is at most the distance to the triangle: a triangle whose
  // box is farther than the best so far cannot be nearer (most of the triangles a query visits).
  // The margin, far above rounding, keeps every triangle the exact test below would take.
  const Vec3 lo = a.cwiseMin(b).cwiseMin(v);
  const Vec3 hi = a.cwiseMax(b).cwiseMax(v);
  if ((q->p - q->p.cwiseMax(lo).cwiseMin(hi)).squaredNorm() > q->best * q->best * (1.0 + 1e-9)) {
    return false;
  }
  const Vec3 c = closestOnTriangle(q->p, a, b, v);
  const double d = (c - q->p).norm();
  if (d <= q->best) {
    q->best = d;
    q->result = ClosestPoint{c, d, args->geomID, args->primID};
    args->query->radius = static_cast<float>(d) + q->slack;
    return true;
  }
  return false;
}

void fillRay(RTCRay& r, const geometry::Ray& ray, double tMax) {
  r.org_x = static_cast<float>(ray.origin.x());
  r.org_y = static_cast<float>(ray.origin.y());
  r.org_z = static_cast<float>(ray.origin.z());
  r.dir_x = static_cast<float>(ray.direction.x());
  r.dir_y = static_cast<float>(ray.direction.y());
  r.dir_z = static_cast<float>(ray.direction.z());
  r.tnear = 0.0F;
  r.tfar = std::isfinite(tMax) ? static_cast<float>(tMax) : std::numeric_limits<float>::infinity();
  r.time = 0.0F;
  r.mask = 0xFFFFFFFFU;
  r.id = 0;
  r.flags = 0;
}

}  // namespace

struct RayScene::Impl {
  RTCDevice device = nullptr;
  // One scene, one geometry per object. RTC_SCENE_FLAG_DYNAMIC makes Embree keep a BVH per
  // geometry under a small top-level BVH, so committing after an add or remove builds only the
  // new geometry's BVH and the top level (bench: AddObject), and queries skip the cost of
  // instancing.
  RTCScene top = nullptr;
  std::vector<Object> objects;
  geometry::BoundingBox bounds;  // of the live objects

  void updateBounds() {
    bounds = {};
    for (const Object& o : objects) {
      if (o.alive) {
        bounds.extend(o.bounds);
      }
    }
  }

  Impl() {
    device = rtcNewDevice(nullptr);
    if (device == nullptr) {
      throw Error("Embree: cannot create a device (error " +
                  std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
    }
    top = rtcNewScene(device);
    rtcSetSceneFlags(top, RTC_SCENE_FLAG_DYNAMIC | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
    rtcSetSceneBuildQuality(top, RTC_BUILD_QUALITY_LOW);
    rtcCommitScene(top);
  }
  ~Impl() {
    for (Object& o : objects) {
      if (o.alive) {
        rtcReleaseGeometry(o.geometry);
      }
    }
    rtcReleaseScene(top);
    rtcReleaseDevice(device);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  const Object& live(ObjectId id) const {
    if (id >= objects.size() || !objects[id].alive) {
      throw std::out_of_range("RayScene: no object with id " + std::to_string(id));
    }
    return objects[id];
  }
};

RayScene::RayScene() : impl_(std::make_unique<Impl>()) {}
RayScene::~RayScene() = default;
RayScene::RayScene(RayScene&&) noexcept = default;
RayScene& RayScene::operator=(RayScene&&) noexcept = default;

ObjectId RayScene::add(std::shared_ptr<const mesh::TriangleMesh> worldMesh) {
  if (!worldMesh) {
    throw std::invalid_argument("RayScene::add: null mesh");
  }
  const mesh::TriangleMesh& m = *worldMesh;
  constexpr double kFloatMax = std::numeric_limits<float>::max();
  for (const Vec3& v : m.vertices) {
    if (!(v.cwiseAbs().maxCoeff() < kFloatMax)) {
      throw InputError("mesh vertex coordinate " + std::to_string(v.cwiseAbs().maxCoeff()) +
                       " is beyond the range of ray queries (single precision)");
    }
  }
  if (impl_->objects.size() == impl_->objects.capacity()) {  // nothing may throw once attached
    impl_->objects.reserve(std::max<std::size_t>(8, 2 * impl_->objects.capacity()));
  }
  rtcGetDeviceError(impl_->device);  // start from a clear error state
  RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.vertices.size()));
  auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.triangles.size()));
  if (vb == nullptr || ib == nullptr) {
    rtcReleaseGeometry(geom);
    rtcGetDeviceError(impl_->device);  // read and clear it, or a later add() would report it
    throw Error("Embree: cannot allocate buffers for a mesh of " +
                std::to_string(m.triangles.size()) + " triangles");
  }
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      vb[3 * i + k] = static_cast<float>(m.vertices[i][k]);
    }
  }
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      ib[3 * i + k] = static_cast<unsigned>(m.triangles[i][k]);
    }
  }
  rtcSetGeometryBuildQuality(geom, RTC_BUILD_QUALITY_MEDIUM);
  rtcCommitGeometry(geom);
  const auto id = static_cast<ObjectId>(impl_->objects.size());
  rtcAttachGeometryByID(impl_->top, geom, id);
  rtcCommitScene(impl_->top);
  if (const RTCError error = rtcGetDeviceError(impl_->device); error != RTC_ERROR_NONE) {
    rtcDetachGeometry(impl_->top, id);
    rtcReleaseGeometry(geom);
    rtcCommitScene(impl_->top);
    throw Error("Embree: building the BVH of a mesh of " + std::to_string(m.triangles.size()) +
                " triangles failed (error " + std::to_string(static_cast<int>(error)) + ")");
  }
  impl_->objects.push_back({std::move(worldMesh), geom, m.bounds(), true});
  impl_->bounds.extend(impl_->objects.back().bounds);
  return id;
}

void RayScene::remove(ObjectId id) {
  impl_->live(id);
  Object& o = impl_->objects[id];
  rtcDetachGeometry(impl_->top, id);
  rtcCommitScene(impl_->top);
  rtcReleaseGeometry(o.geometry);
  o = Object{};
  impl_->updateBounds();
}

std::size_t RayScene::objectCount() const {
  return static_cast<std::size_t>(std::count_if(impl_->objects.begin(), impl_->objects.end(),
                                                [](const Object& o) { return o.alive; }));
}

geometry::BoundingBox RayScene::bounds() const {
  return impl_->bounds;
}

const mesh::TriangleMesh& RayScene::mesh(ObjectId id) const {
  return *impl_->live(id).mesh;
}

Hit RayScene::refine(const geometry::Ray& ray, const Hit& hit) const {
  // Moller-Trumbore on the hit triangle, in double precision.
  const mesh::TriangleMesh& m = mesh(hit.object);
  const Vec3i& tri = m.triangles.at(hit.triangle);
  const Vec3& a = m.vertices[tri[0]];
  const Vec3 e1 = m.vertices[tri[1]] - a;
  const Vec3 e2 = m.vertices[tri[2]] - a;
  Hit h = hit;
  h.normal = e1.cross(e2).normalized();
  h.frontFacing = h.normal.dot(ray.direction) < 0.0;
  const Vec3 pv = ray.direction.cross(e2);
  const double det = e1.dot(pv);
  if (std::abs(det) > 1e-300) {
    const Vec3 tv = ray.origin - a;
    const Vec3 qv = tv.cross(e1);
    h.barycentric = {tv.dot(pv) / det, ray.direction.dot(qv) / det};
    h.t = e2.dot(qv) / det;
    h.point = ray.at(h.t);
  }
  return h;
}

bool RayScene::anyHit(const geometry::Ray& ray, double tMax) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r{};
  fillRay(r, ray, tMax);
  rtcOccluded1(impl_->top, &context, &r);
  // Embree marks an occluded ray by setting tfar to -infinity.
  return r.tfar < 0.0F;
}

std::optional<Hit> RayScene::firstHit(const geometry::Ray& ray, double tMax) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  fillRay(rh.ray, ray, tMax);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->top, &context, &rh);
  // tMax was rounded to float: a hit just beyond it in double is outside the contract.
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID || rh.ray.tfar > tMax) {
    return std::nullopt;
  }
  const std::array<float, 3> ng = {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z};
  return toHit(ray, rh.ray.tfar, ng, rh.hit.u, rh.hit.v, rh.hit.geomID, rh.hit.primID);
}

std::vector<Hit> RayScene::allHits(const geometry::Ray& ray, double tMax) const {
  thread_local std::vector<RawHit> raw;  // reused: no allocation per query
  raw.clear();
  CollectContext ctx{};
  rtcInitIntersectContext(&ctx.context);
  ctx.context.filter = collectFilter;
  ctx.hits = &raw;
  RTCRayHit rh{};
  fillRay(rh.ray, ray, tMax);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->top, &ctx.context, &rh);

  std::vector<Hit> hits;
  hits.reserve(raw.size());
  for (const RawHit& r : raw) {
    if (r.t <= tMax) {  // tMax was rounded to float
      hits.push_back(toHit(ray, r.t, r.ng, r.u, r.v, r.object, r.triangle));
    }
  }
  // Sort by object, then distance, so that repeats of one crossing are adjacent: the same
  // primitive reported twice, or neighbouring triangles hit at a shared edge or vertex (the same
  // distance, facing the same way).
  std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) {
    return std::tie(a.object, a.t, a.triangle) < std::tie(b.object, b.t, b.triangle);
  });
  // Embree's distances are single precision: repeats agree to a few float ulps of the scene size.
  const double tolerance = 1e-6 * std::max(1.0, impl_->bounds.diagonal() + ray.origin.norm());
  std::vector<Hit> unique;
  unique.reserve(hits.size());
  for (const Hit& h : hits) {
    if (!unique.empty()) {
      const Hit& prev = unique.back();
      if (prev.object == h.object && h.t - prev.t <= tolerance &&
          (prev.triangle == h.triangle || prev.frontFacing == h.frontFacing)) {
        continue;
      }
    }
    unique.push_back(h);
  }
  std::stable_sort(unique.begin(), unique.end(),
                   [](const Hit& a, const Hit& b) { return a.t < b.t; });
  return unique;
}

std::optional<ClosestPoint> RayScene::closestPoint(const Vec3& p, double maxDistance) const {
  if (!allFinite(p)) {
    return std::nullopt;
  }
  // Embree culls in float: widen its radius by the rounding error of coordinates of this size.
  const geometry::BoundingBox& box = impl_->bounds;
  const double extent =
      box.empty() ? 0.0 : box.max.cwiseAbs().cwiseMax(box.min.cwiseAbs()).maxCoeff();
  const auto slack = static_cast<float>(8.0 * std::numeric_limits<float>::epsilon() *
                                        (p.cwiseAbs().maxCoeff() + extent));
  if (box.empty()) {
    return std::nullopt;
  }
  // Embree's point query does not visit the nearest nodes first, so an unbounded radius shrinks
  // only as it happens to meet closer triangles. Search within growing radii instead, from about
  // the distance to the scene's box: the first radius that holds a point holds the closest one.
  // The last radius reaches the farthest corner of the box, where every triangle lies.
  const double toBox = (p - p.cwiseMax(box.min).cwiseMin(box.max)).norm();
  const double toFarCorner = (p - box.center()).cwiseAbs().norm() + 0.5 * box.diagonal();
  const double last = std::min(maxDistance, toFarCorner);
  double radius = std::min(last, toBox + box.diagonal() / 64.0);
  for (;;) {
    ClosestQuery q{&impl_->objects, p, radius, slack, std::nullopt};
    RTCPointQuery query;
    query.x = static_cast<float>(p.x());
    query.y = static_cast<float>(p.y());
    query.z = static_cast<float>(p.z());
    query.time = 0.0F;
    query.radius = static_cast<float>(radius) + slack;
    RTCPointQueryContext context;
    rtcInitPointQueryContext(&context);
    rtcPointQuery(impl_->top, &query, &context, closestCallback, &q);
    if (q.result || radius >= last) {
      return q.result;
    }
    radius = std::min(last, 4.0 * radius);
  }
}

}  // namespace skein::scene
