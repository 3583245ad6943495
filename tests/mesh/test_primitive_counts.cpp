#include "skein/error.h"
#include "skein/mesh/primitives.h"

#include <gtest/gtest.h>

namespace skein::mesh {
namespace {

TEST(PrimitiveCounts, MatchTheBuiltMeshesExactly) {
  for (const int r : {3, 4, 5, 7, 8, 32, 33, 100}) {
    SCOPED_TRACE(r);
    EXPECT_EQ(sphereTriangleCount({1.0, Vec3::Zero(), r}),
              sphere({1.0, Vec3::Zero(), r}).triangles.size());
    const TorusOptions t{1.0, 0.25, Vec3::Zero(), Vec3::UnitY(), r};
    EXPECT_EQ(torusTriangleCount(t), torus(t).triangles.size());
    const CylinderOptions c{0.5, 2.0, Vec3::Zero(), Vec3::UnitY(), r};
    EXPECT_EQ(cylinderTriangleCount(c), cylinder(c).triangles.size());
    EXPECT_EQ(capsuleTriangleCount(c), capsule(c).triangles.size());
    const BoxOptions b{Vec3::Ones(), Vec3::Zero(), r};
    EXPECT_EQ(boxTriangleCount(b), box(b).triangles.size());
    const PlaneOptions p{2.0, Vec3::Zero(), Vec3::UnitY(), r};
    EXPECT_EQ(planeTriangleCount(p), plane(p).triangles.size());
  }
}

TEST(PrimitiveCounts, AreCheapAtTheMaximumResolutionAndCheckItsRange) {
  EXPECT_EQ(sphereTriangleCount({1.0, Vec3::Zero(), 4096}), 2U * 4096 * 2047);
  EXPECT_EQ(boxTriangleCount({Vec3::Ones(), Vec3::Zero(), 1024}), 12U * 1024 * 1024);
  EXPECT_THROW(sphereTriangleCount({1.0, Vec3::Zero(), 4097}), InputError);
  EXPECT_THROW(planeTriangleCount({2.0, Vec3::Zero(), Vec3::UnitY(), 0}), InputError);
}

}  // namespace
}  // namespace skein::mesh
