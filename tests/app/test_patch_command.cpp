// The app's "Make patch" button: make_patch of the drawing layer's curves outside a patch when
// they close one loop, else the reason (loopOf's message).
#include "app/patch_command.h"
#include "skein/error.h"

#include <gtest/gtest.h>

namespace skein::app {
namespace {

// The unit square's sides as four curves c1..c4 on layer "sketch", end to end, at height y.
document::Document squareDocument(double y = 0.0) {
  document::Document doc;
  document::Layer& layer = doc.addLayer("sketch");
  const std::vector<Vec3> corners = {{0, y, 0}, {1, y, 0}, {1, y, 1}, {0, y, 1}};
  for (std::size_t k = 0; k < 4; ++k) {
    document::Curve c;
    c.id = "c" + std::to_string(k + 1);
    const Vec3& a = corners[k];
    const Vec3& b = corners[(k + 1) % 4];
    for (int i = 0; i <= 8; ++i) {
      c.points.push_back(a + (b - a) * i / 8.0);
    }
    layer.curves.push_back(std::move(c));
  }
  return doc;
}

TEST(PatchCommand, ACurveLoopGivesMakePatchOfItsCurves) {
  const PatchCommand patch = layerPatchCommand(squareDocument(), "sketch");
  ASSERT_TRUE(patch.event) << patch.reason;
  EXPECT_EQ(patch.event->name, "make_patch");
  EXPECT_EQ(patch.event->args.at("curves"), nlohmann::json({"c1", "c2", "c3", "c4"}));
  EXPECT_TRUE(patch.reason.empty());
}

TEST(PatchCommand, CurvesThatBoundASurfaceAreLeftOut) {
  document::Document doc = squareDocument();
  document::Surface s;
  s.id = "s1";
  s.boundary = {"c1", "c2", "c3", "c4"};
  doc.layer("sketch").surfaces.push_back(s);
  PatchCommand patch = layerPatchCommand(doc, "sketch");
  EXPECT_FALSE(patch.event);
  EXPECT_TRUE(patch.curves.empty());
  EXPECT_NE(patch.reason.find("no curves"), std::string::npos) << patch.reason;
  // A surface bounded by two of them: the other two are an open chain, and the reason says so.
  doc.layer("sketch").surfaces[0].boundary = {"c1", "c2"};
  patch = layerPatchCommand(doc, "sketch");
  EXPECT_FALSE(patch.event);
  EXPECT_EQ(patch.curves, (std::vector<document::Id>{"c3", "c4"}));
  EXPECT_NE(patch.reason.find("meets no other curve"), std::string::npos) << patch.reason;
}

TEST(PatchCommand, AnUnknownLayerIsAnError) {
  EXPECT_THROW(layerPatchCommand(squareDocument(), "nope"), InputError);
}

}  // namespace
}  // namespace skein::app
