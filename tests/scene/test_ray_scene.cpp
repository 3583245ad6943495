#include "skein/mesh/primitives.h"
#include "skein/scene/ray_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <thread>

namespace skein::scene {
namespace {

using geometry::Ray;

std::shared_ptr<const mesh::TriangleMesh> share(mesh::TriangleMesh m) {
  return std::make_shared<const mesh::TriangleMesh>(std::move(m));
}

// The analytic intersection distances of a ray with a sphere, if it meets it.
std::optional<std::pair<double, double>> sphereHits(const Ray& ray, const Vec3& c, double r) {
  const Vec3 oc = ray.origin - c;
  const double b = oc.dot(ray.direction);
  const double disc = b * b - (oc.squaredNorm() - r * r);
  if (disc < 0) {
    return std::nullopt;
  }
  return std::make_pair(-b - std::sqrt(disc), -b + std::sqrt(disc));
}

constexpr int kSphereResolution = 256;
// An inscribed polyhedron lies within r * (1 - cos(pi / n)) of the sphere, doubled for the rings
// (n / 2 of them over pi) and the facet centres: 2 * (1 - cos(pi / n)) is a safe bound.
const double kSphereTolerance = 4.0 * (1.0 - std::cos(std::numbers::pi / kSphereResolution));

TEST(RayScene, FirstHitOnASphereMatchesTheAnalyticSphere) {
  RayScene scene;
  scene.add(share(mesh::sphere({1.0, {0, 0, 0}, kSphereResolution})));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  int hits = 0;
  for (int i = 0; i < 500; ++i) {
    const Vec3 origin(u(rng), u(rng), 4.0);
    const Ray ray{origin, (Vec3(u(rng) * 0.3, u(rng) * 0.3, 0) - origin).normalized()};
    const auto expected = sphereHits(ray, Vec3::Zero(), 1.0);
    const auto hit = scene.firstHit(ray);
    if (!expected || (expected->second - expected->first) < 0.05) {
      continue;  // misses and grazing rays: the polyhedron may differ from the sphere
    }
    ASSERT_TRUE(hit.has_value());
    ++hits;
    EXPECT_NEAR(hit->t, expected->first, kSphereTolerance * 20.0);
    EXPECT_NEAR(hit->point.norm(), 1.0, kSphereTolerance);
    EXPECT_TRUE(hit->frontFacing);
    EXPECT_GT(hit->normal.dot(hit->point.normalized()), 0.99);
    // Refined in double precision, the point lies exactly on the hit triangle's plane.
    const Hit exact = scene.refine(ray, *hit);
    const mesh::TriangleMesh& m = scene.mesh(exact.object);
    const Vec3i& tri = m.triangles[exact.triangle];
    EXPECT_NEAR(exact.normal.dot(exact.point - m.vertices[tri[0]]), 0.0, 1e-14);
    EXPECT_NEAR(exact.t, hit->t, 1e-5);
  }
  EXPECT_GT(hits, 300);
}

TEST(RayScene, AllHitsGiveEntryAndExitInOrder) {
  RayScene scene;
  scene.add(share(mesh::sphere({1.0, {0, 0, 0}, kSphereResolution})));
  scene.add(share(mesh::sphere({0.5, {0, 0, -3}, kSphereResolution})));
  const Ray ray{{0.1, 0.05, 5.0}, Vec3(0, 0, -1)};
  const std::vector<Hit> hits = scene.allHits(ray);
  ASSERT_EQ(hits.size(), 4U);
  const auto a = *sphereHits(ray, Vec3::Zero(), 1.0);
  const auto b = *sphereHits(ray, Vec3(0, 0, -3), 0.5);
  const double expected[4] = {a.first, a.second, b.first, b.second};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(hits[i].t, expected[i], 0.5 * kSphereTolerance * 10.0) << i;
    EXPECT_EQ(hits[i].frontFacing, i % 2 == 0) << i;
  }
  EXPECT_EQ(hits[0].object, hits[1].object);
  EXPECT_NE(hits[1].object, hits[2].object);
  // tMax cuts the list; a miss gives none.
  EXPECT_EQ(scene.allHits(ray, a.second + 0.5).size(), 2U);
  EXPECT_TRUE(scene.allHits({{5, 5, 5}, Vec3(0, 0, -1)}).empty());
}

TEST(RayScene, BoxHitsAreExactAndSharedEdgesCountOnce) {
  RayScene scene;
  scene.add(share(mesh::box({{2, 2, 2}, {0, 0, 0}, 1})));
  // (0, 0) on the +z face lies on the diagonal shared by the face's two triangles.
  const Ray through{{0, 0, 5}, Vec3(0, 0, -1)};
  const std::vector<Hit> hits = scene.allHits(through);
  ASSERT_EQ(hits.size(), 2U);
  EXPECT_NEAR(hits[0].t, 4.0, 1e-6);  // single precision
  EXPECT_NEAR(hits[1].t, 6.0, 1e-6);
  EXPECT_NEAR(scene.refine(through, hits[0]).t, 4.0, 1e-14);  // exact once refined
  EXPECT_NEAR(scene.refine(through, hits[1]).t, 6.0, 1e-14);
  EXPECT_TRUE(hits[0].frontFacing);
  EXPECT_FALSE(hits[1].frontFacing);
  EXPECT_LE((hits[0].normal - Vec3(0, 0, 1)).norm(), 1e-6);
  const Ray back{{0.3, -0.2, -7}, Vec3(0, 0, 1)};
  const auto first = scene.firstHit(back);
  ASSERT_TRUE(first.has_value());
  EXPECT_NEAR(first->t, 6.0, 1e-6);
  const Hit exact = scene.refine(back, *first);
  EXPECT_LE((exact.point - Vec3(0.3, -0.2, -1)).norm(), 1e-14);
  // Barycentrics locate the point on the triangle.
  const mesh::TriangleMesh& m = scene.mesh(exact.object);
  const Vec3i& tri = m.triangles[exact.triangle];
  const Vec3 fromBary = (1 - exact.barycentric.x() - exact.barycentric.y()) * m.vertices[tri[0]] +
                        exact.barycentric.x() * m.vertices[tri[1]] +
                        exact.barycentric.y() * m.vertices[tri[2]];
  EXPECT_LE((fromBary - exact.point).norm(), 1e-14);
  EXPECT_FALSE(scene.firstHit(through, 3.9).has_value());
}

TEST(RayScene, ClosestPointOnBoxAndSphere) {
  RayScene scene;
  const ObjectId boxId = scene.add(share(mesh::box({{2, 2, 2}, {0, 0, 0}, 2})));
  const ObjectId sphereId = scene.add(share(mesh::sphere({1.0, {5, 0, 0}, kSphereResolution})));
  auto c = scene.closestPoint({2.0, 0.5, 0.25});
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->distance, 1.0, 1e-12);
  EXPECT_LE((c->point - Vec3(1.0, 0.5, 0.25)).norm(), 1e-12);
  EXPECT_EQ(c->object, boxId);
  c = scene.closestPoint({0.5, 0.1, 0.0});  // inside the box: nearest face is x = 1
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->distance, 0.5, 1e-12);
  c = scene.closestPoint({7.0, 0.0, 0.0});
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->object, sphereId);
  EXPECT_NEAR(c->distance, 1.0, kSphereTolerance);
  // A corner region: the closest point is the box corner.
  c = scene.closestPoint({2, 2, 2});
  ASSERT_TRUE(c.has_value());
  EXPECT_LE((c->point - Vec3(1, 1, 1)).norm(), 1e-12);
  EXPECT_FALSE(scene.closestPoint({2, 2, 2}, 0.5).has_value());
}

TEST(RayScene, CoincidentObjectsEachReportTheirCrossings) {
  RayScene scene;
  const auto box = share(mesh::box({{2, 2, 2}, {0, 0, 0}, 1}));
  scene.add(box);
  scene.add(box);  // the same surface twice: two objects, each crossed twice
  const std::vector<Hit> hits = scene.allHits({{0, 0, 5}, Vec3(0, 0, -1)});  // through edges
  ASSERT_EQ(hits.size(), 4U);
  EXPECT_NE(hits[0].object, hits[1].object);
  EXPECT_NEAR(hits[1].t, 4.0, 1e-6);
  EXPECT_NEAR(hits[2].t, 6.0, 1e-6);
}

TEST(RayScene, ClosestPointFarFromTheOrigin) {
  RayScene scene;
  const Vec3 far(100.0, -250.0, 75.0);
  scene.add(share(mesh::box({{2, 2, 2}, far, 4})));
  const Vec3 p = far + Vec3(1.0 + 1e-4, 0.3, -0.2);  // just outside the +x face
  const auto c = scene.closestPoint(p);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->distance, 1e-4, 1e-12);
  EXPECT_LE((c->point - (far + Vec3(1.0, 0.3, -0.2))).norm(), 1e-12);
  EXPECT_TRUE(scene.closestPoint(p, 1e-4 + 1e-12).has_value());  // within maxDistance, inclusive
  EXPECT_FALSE(scene.closestPoint(p, 0.5e-4).has_value());
}

// The distance from p to the surface of the axis-aligned box of half sizes h about c.
double boxSurfaceDistance(const Vec3& p, const Vec3& c, const Vec3& h) {
  const Vec3 q = (p - c).cwiseAbs() - h;
  const double outside = q.cwiseMax(0.0).norm();
  return outside > 0.0 ? outside : -q.maxCoeff();
}

TEST(RayScene, ClosestPointMatchesTheAnalyticDistanceNearAndFar) {
  // Two boxes 60 apart; points near either, between them, inside them and far from both (the
  // search grows its radius from the scene's box, so far points take several rounds).
  RayScene scene;
  const Vec3 a(0, 0, 0);
  const Vec3 b(60, 5, -3);
  const Vec3 ha(1.0, 0.5, 2.0);
  const Vec3 hb(3.0, 2.0, 1.0);
  scene.add(share(mesh::box({2 * ha, a, 3})));
  scene.add(share(mesh::box({2 * hb, b, 3})));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 400; ++i) {
    const double scale = i < 100 ? 3.0 : (i < 200 ? 40.0 : (i < 300 ? 400.0 : 5000.0));
    const Vec3 centre = i % 2 == 0 ? a : b;
    const Vec3 p = centre + scale * Vec3(u(rng), u(rng), u(rng));
    const double expected = std::min(boxSurfaceDistance(p, a, ha), boxSurfaceDistance(p, b, hb));
    const auto c = scene.closestPoint(p);
    ASSERT_TRUE(c.has_value()) << i;
    EXPECT_NEAR(c->distance, expected, 1e-9 * std::max(1.0, expected)) << i;
    EXPECT_NEAR((c->point - p).norm(), c->distance, 1e-9 * std::max(1.0, expected)) << i;
    // A limit just above the distance still finds it; just below, nothing.
    EXPECT_TRUE(scene.closestPoint(p, expected * (1 + 1e-9) + 1e-12).has_value()) << i;
    if (expected > 1e-6) {
      EXPECT_FALSE(scene.closestPoint(p, expected * (1 - 1e-6)).has_value()) << i;
    }
  }
  EXPECT_FALSE(RayScene().closestPoint(Vec3::Zero()).has_value());
}

TEST(RayScene, AnyHitAgreesWithTheAnalyticSphere) {
  RayScene scene;
  scene.add(share(mesh::sphere({1.0, Vec3::Zero(), kSphereResolution})));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int hits = 0;
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 origin(3.0 * u(rng), 3.0 * u(rng), 3.0 + u(rng));
    const Vec3 direction = (Vec3(0.8 * u(rng), 0.8 * u(rng), 0.0) - origin).normalized();
    const Ray ray{origin, direction};
    const double tMax = 2.0 + 3.0 * (u(rng) + 1.0);
    const auto analytic = sphereHits(ray, Vec3::Zero(), 1.0);
    // Rays that graze the sphere or end near the surface are left out (the mesh is a polyhedron).
    if (analytic &&
        (analytic->second - analytic->first < 0.05 || std::abs(analytic->first - tMax) < 0.05)) {
      continue;
    }
    const bool expected = analytic && analytic->first >= 0.0 && analytic->first <= tMax;
    EXPECT_EQ(scene.anyHit(ray, tMax), expected) << i;
    EXPECT_EQ(scene.anyHit(ray, tMax), scene.firstHit(ray, tMax).has_value()) << i;
    hits += expected ? 1 : 0;
    ++checked;
  }
  EXPECT_GT(hits, 200);
  EXPECT_LT(hits, checked - 200);
  EXPECT_FALSE(RayScene().anyHit(Ray{}));
}

TEST(RayScene, AddingAndRemovingObjectsLeavesOthersIntact) {
  RayScene scene;
  const ObjectId a = scene.add(share(mesh::sphere({1.0, {0, 0, 0}, 32})));
  const ObjectId b = scene.add(share(mesh::sphere({1.0, {0, 0, -4}, 32})));
  const Ray ray{{0, 0.1, 5}, Vec3(0, 0, -1)};
  EXPECT_EQ(scene.allHits(ray).size(), 4U);
  scene.remove(a);
  EXPECT_EQ(scene.objectCount(), 1U);
  const auto hit = scene.firstHit(ray);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->object, b);
  EXPECT_THROW(scene.remove(a), std::out_of_range);
  const ObjectId c = scene.add(share(mesh::box({{1, 1, 1}, {0, 0, 2}, 1})));
  EXPECT_NE(c, a);  // ids are not reused
  EXPECT_EQ(scene.firstHit(ray)->object, c);
  EXPECT_NEAR(scene.bounds().max.z(), 2.5, 1e-12);
}

TEST(RayScene, ConcurrentQueriesAgree) {
  RayScene scene;
  scene.add(share(mesh::torus({1.0, 0.3, {0, 0, 0}, {0, 1, 0}, 64})));
  std::vector<Ray> rays;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int i = 0; i < 2000; ++i) {
    rays.push_back({{u(rng), 3.0, u(rng)}, Vec3(0, -1, 0)});
  }
  std::vector<std::size_t> counts[2];
  auto run = [&](int k) {
    for (const Ray& r : rays) {
      counts[k].push_back(scene.allHits(r).size());
    }
  };
  std::thread t0(run, 0);
  std::thread t1(run, 1);
  t0.join();
  t1.join();
  EXPECT_EQ(counts[0], counts[1]);
  // Vertical rays cross a torus with a vertical axis 0, 2 or 4 times, never an odd number.
  for (const std::size_t n : counts[0]) {
    EXPECT_EQ(n % 2, 0U);
  }
}

}  // namespace
}  // namespace skein::scene
