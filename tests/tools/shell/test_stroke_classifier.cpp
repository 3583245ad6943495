// SecondSkin stroke classification (stroke_classifier.h, shell_scene.h): the labelled suite
// (strokes made from known 3D curves of each type over five base models, labelled with the type a
// viewer sees; agreement >= 95 %, the paper's 39 of 40), then one test per rule of Fig. 4 and bad
// input.

#include "shell_test_models.h"
#include "skein/cache/derived_cache.h"
#include "skein/document/document.h"
#include "skein/error.h"
#include "skein/tools/shell/shell_scene.h"
#include "skein/tools/shell/stroke_classifier.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace skein::tools::shell {
namespace {

using namespace testing;

struct Labelled {
  std::string name;
  Polyline2 pixels;
  CurveType label;
  bool feature = false;  // a shell contour that must match a feature curve (else a contour)
};

// Pixel curves for the generators.
std::function<Vec2(double)> loopAt(const Vec2& c, double r) {
  return [c, r](double t) -> Vec2 {
    return c + r * Vec2(std::cos(2 * std::numbers::pi * t), std::sin(2 * std::numbers::pi * t));
  };
}
std::function<Vec2(double)> waveBetween(const Vec2& a, const Vec2& b, double amplitude,
                                        double periods) {
  return [a, b, amplitude, periods](double t) -> Vec2 {
    const Vec2 d = b - a;
    const Vec2 n(-d.y() / d.norm(), d.x() / d.norm());
    return a + t * d + amplitude * std::sin(2 * std::numbers::pi * periods * t) * n;
  };
}
std::function<Vec2(double)> arcAt(const Vec2& c, double r, double fromDeg, double toDeg) {
  return [c, r, fromDeg, toDeg](double t) -> Vec2 {
    const double a = (fromDeg + t * (toDeg - fromDeg)) * std::numbers::pi / 180.0;
    return c + r * Vec2(std::cos(a), std::sin(a));
  };
}
// A view-plane curve at the depth of `depthPoint` under a pixel curve (a stroke drawn in the air).
Polyline3 inTheAir(const view::Camera& camera, const std::function<Vec2(double)>& pixels,
                   const Vec3& depthPoint) {
  const double depth = camera.viewDepth(depthPoint);
  return sampleCurve([&](double t) -> Vec3 { return camera.unproject(pixels(t), depth); }, 200);
}
Vec3 dir(double x, double y, double z) {
  return Vec3(x, y, z).normalized();
}

// The strokes over one model, each from its known 3D curve.
std::vector<Labelled> sphereStrokes(const BaseModel& m, Jitter& rng) {
  const view::Camera& cam = m.camera;
  const Vec2 c = pixelOf(cam, Vec3::Zero());
  std::vector<Labelled> s;
  const auto add = [&](const std::string& name, const Polyline3& curve, CurveType label) {
    s.push_back({m.name + "/" + name, penStroke(cam, curve, rng), label});
  };
  add("offset silhouette right", offsetContour(m, pixelOf(cam, Vec3(1, 0, 0)), 120, 0.05),
      CurveType::ShellContour);
  add("offset silhouette top", offsetContour(m, pixelOf(cam, Vec3(0, 1, 0)), 80, 0.1),
      CurveType::ShellContour);
  add("offset silhouette lower left", offsetContour(m, pixelOf(cam, dir(-1, -1, 0)), 140, 0.03),
      CurveType::ShellContour);
  add("far shell outline", offsetContour(m, pixelOf(cam, Vec3(-1, 0, 0)), 100, 0.5),
      CurveType::ShellContour);
  add("stroke in the air",
      inTheAir(cam, waveBetween(c + Vec2(320, -250), c + Vec2(420, 200), 15, 1.5), Vec3::Zero()),
      CurveType::ShellContour);
  add("loop on the front", onOffsetSurface(m, loopAt(c + Vec2(-40, -30), 26), 0.05),
      CurveType::ShellProjection);
  add("wave across",
      onOffsetSurface(m, waveBetween(c + Vec2(-150, 40), c + Vec2(150, 60), 20, 3.5), 0.05),
      CurveType::ShellProjection);
  add("hook", onOffsetSurface(m, arcAt(c + Vec2(60, 60), 32, -90, 120), 0.08),
      CurveType::ShellProjection);
  add("tangent line through the middle", tangentLine(m, c, Vec2(1, 0.2), 0.8, 0.05),
      CurveType::TangentPlane);
  add("tangent line upper right", tangentLine(m, c + Vec2(80, -90), Vec2(1, 1), 0.6, 0.1),
      CurveType::TangentPlane);
  add("tangent line left", tangentLine(m, c + Vec2(-100, 60), Vec2(0.3, -1), 0.5, 0.05),
      CurveType::TangentPlane);
  add("normal spike right", normalCurve(m, pixelOf(cam, dir(0.8, 0.35, 0.5)), 0.9, 0.1),
      CurveType::NormalPlane);
  add("normal spike lower left",
      normalCurve(m, pixelOf(cam, dir(-0.6, -0.45, 0.65)), 0.8, 0.15, Vec2(-1, 0)),
      CurveType::NormalPlane);
  add("handle",
      handleCurve(m, pixelOf(cam, dir(0.75, 0.45, 0.5)), pixelOf(cam, dir(0.75, -0.2, 0.62)), 0.5),
      CurveType::NormalPlane);
  return s;
}

std::vector<Labelled> blobStrokes(const BaseModel& m, Jitter& rng) {
  const view::Camera& cam = m.camera;
  std::vector<Labelled> s;
  const auto add = [&](const std::string& name, const Polyline3& curve, CurveType label) {
    s.push_back({m.name + "/" + name, penStroke(cam, curve, rng), label});
  };
  const Vec2 body = pixelOf(cam, Vec3(0.1, 0.25, 0.95));  // about the middle of its image
  add("offset silhouette left", offsetContour(m, pixelOf(cam, Vec3(-1.2, -0.1, 0)), 90, 0.05),
      CurveType::ShellContour);
  add("offset silhouette bottom", offsetContour(m, pixelOf(cam, Vec3(0, -0.9, 0)), 80, 0.06),
      CurveType::ShellContour);
  add("far shell outline", offsetContour(m, pixelOf(cam, Vec3(-1.2, -0.1, 0)), 70, 0.5),
      CurveType::ShellContour);
  add("loop on the belly", onOffsetSurface(m, loopAt(body + Vec2(-30, 20), 24), 0.05),
      CurveType::ShellProjection);
  add("wave on the belly",
      onOffsetSurface(m, waveBetween(body + Vec2(-110, 50), body + Vec2(60, 70), 12, 2.5), 0.05),
      CurveType::ShellProjection);
  add("tangent line", tangentLine(m, body + Vec2(-20, -10), Vec2(1, 0.1), 0.7, 0.05),
      CurveType::TangentPlane);
  add("tangent line low", tangentLine(m, body + Vec2(-40, 40), Vec2(1, -0.5), 0.5, 0.08),
      CurveType::TangentPlane);
  add("normal spike left", normalCurve(m, pixelOf(cam, Vec3(-0.8, -0.25, 0.5)), 0.9, 0.1),
      CurveType::NormalPlane);
  add("normal spike bottom",
      normalCurve(m, pixelOf(cam, Vec3(-0.2, -0.7, 0.55)), 0.8, 0.1, Vec2(-1, 0)),
      CurveType::NormalPlane);
  return s;
}

std::vector<Labelled> characterStrokes(const BaseModel& m, Jitter& rng) {
  const view::Camera& cam = m.camera;
  std::vector<Labelled> s;
  const auto add = [&](const std::string& name, const Polyline3& curve, CurveType label) {
    s.push_back({m.name + "/" + name, penStroke(cam, curve, rng), label});
  };
  add("offset torso side", offsetContour(m, pixelOf(cam, Vec3(-0.45, -0.1, 0)), 45, 0.04),
      CurveType::ShellContour);
  add("offset head top", offsetContour(m, pixelOf(cam, Vec3(0, 1.68, 0)), 60, 0.05),
      CurveType::ShellContour);
  add("far leg outline", offsetContour(m, pixelOf(cam, Vec3(0.43, -1.3, 0)), 60, 0.5),
      CurveType::ShellContour);
  const Vec2 chest = pixelOf(cam, Vec3(0, 0.3, 0.45));
  add("loop on the chest", onOffsetSurface(m, loopAt(chest, 22), 0.04), CurveType::ShellProjection);
  add("wave on the belly",
      onOffsetSurface(m,
                      waveBetween(pixelOf(cam, Vec3(-0.3, -0.2, 0.4)),
                                  pixelOf(cam, Vec3(0.3, -0.2, 0.4)), 10, 1.5),
                      0.04),
      CurveType::ShellProjection);
  add("tangent line on the chest",
      tangentLine(m, pixelOf(cam, Vec3(0, 0.55, 0.45)), Vec2(1, 0.1), 0.5, 0.04),
      CurveType::TangentPlane);
  add("tangent line on the head",
      tangentLine(m, pixelOf(cam, Vec3(0.05, 1.4, 0.3)), Vec2(1, -0.3), 0.35, 0.03),
      CurveType::TangentPlane);
  add("normal spike from the hip",
      normalCurve(m, pixelOf(cam, Vec3(0.4, -0.3, 0.2)), 0.8, 0.1, Vec2(0, 1)),
      CurveType::NormalPlane);
  add("normal spike from the head", normalCurve(m, pixelOf(cam, Vec3(-0.22, 1.5, 0.18)), 0.6, 0.05),
      CurveType::NormalPlane);
  return s;
}

std::vector<Labelled> limbStrokes(const BaseModel& m, Jitter& rng) {
  const view::Camera& cam = m.camera;
  std::vector<Labelled> s;
  const auto add = [&](const std::string& name, const Polyline3& curve, CurveType label) {
    s.push_back({m.name + "/" + name, penStroke(cam, curve, rng), label});
  };
  add("offset top edge", offsetContour(m, pixelOf(cam, Vec3(0, 0.45, 0)), 150, 0.06),
      CurveType::ShellContour);
  add("offset bottom edge", offsetContour(m, pixelOf(cam, Vec3(0.5, -0.45, 0)), 100, 0.1),
      CurveType::ShellContour);
  add("far outline below", offsetContour(m, pixelOf(cam, Vec3(-0.5, -0.45, 0)), 100, 0.5),
      CurveType::ShellContour);
  add("wave along the limb",
      onOffsetSurface(
          m,
          waveBetween(pixelOf(cam, Vec3(-0.7, 0, 0.45)), pixelOf(cam, Vec3(0.7, 0, 0.45)), 22, 4),
          0.05),
      CurveType::ShellProjection);
  add("loop on the limb", onOffsetSurface(m, loopAt(pixelOf(cam, Vec3(-0.6, 0, 0.45)), 30), 0.05),
      CurveType::ShellProjection);
  add("tangent line along", tangentLine(m, pixelOf(cam, Vec3(0, 0.1, 0.44)), Vec2(1, 0), 1.5, 0.05),
      CurveType::TangentPlane);
  add("tangent line across",
      tangentLine(m, pixelOf(cam, Vec3(0.7, 0, 0.45)), Vec2(1, -0.6), 0.5, 0.05),
      CurveType::TangentPlane);
  add("normal spike up", normalCurve(m, pixelOf(cam, Vec3(0.3, 0.35, 0.28)), 0.7, 0.1, Vec2(1, 0)),
      CurveType::NormalPlane);
  add("normal spike down",
      normalCurve(m, pixelOf(cam, Vec3(-0.8, -0.3, 0.34)), 0.7, 0.1, Vec2(-1, 0)),
      CurveType::NormalPlane);
  return s;
}

// The two-layer case: a sphere on layer "body", a belt curve on layer "armour" (0.08 above the
// sphere, in a tilted plane through its centre), a curve on a passive layer "above"; the base
// layer is "armour". Built as a document, through shellScene() and the session's cache.
struct TwoLayer {
  document::Document doc;
  scene::RayScene rays;
  cache::DerivedCache cache;
  view::Camera camera = testCamera(Vec3::Zero(), 5.0);
  Vec3 beltNormal = dir(0, 1, 0.35);
  double beltHeight = 0.08;

  // The belt (a great circle of the sphere of radius 1 + height) at angle t (radians).
  Vec3 belt(double t, double height) const {
    const Vec3 a = Vec3::UnitX();
    const Vec3 b = beltNormal.cross(a).normalized();
    return (1.0 + height) * (std::cos(t) * a + std::sin(t) * b);
  }

  TwoLayer() {
    auto sphere = std::make_shared<const mesh::TriangleMesh>(mesh::sphere({1.0, Vec3::Zero(), 96}));
    document::Layer& body = doc.addLayer("body");
    body.meshes.push_back(
        {doc.allocateId(document::ItemKind::Mesh), "builtin:sphere", sphere, rays.add(sphere)});
    document::Curve beltCurve;
    beltCurve.id = doc.allocateId(document::ItemKind::Curve);
    for (int i = 0; i <= 720; ++i) {
      beltCurve.points.push_back(belt(2 * std::numbers::pi * i / 720.0, beltHeight));
    }
    beltCurve.closed = true;
    beltCurve.data.set("shell.height", document::makeData("shell.height", beltHeight));
    doc.addLayer("armour").curves.push_back(beltCurve);
    document::Curve other;
    other.id = doc.allocateId(document::ItemKind::Curve);
    other.points = {Vec3(-2, 2, 0), Vec3(2, 2, 0)};
    doc.addLayer("above").curves.push_back(other);
  }

  ShellScene scene() {
    const ToolContext context{doc, rays, camera, cache};
    return shellScene(context, "armour");
  }
};

std::vector<Labelled> twoLayerStrokes(const TwoLayer& t, Jitter& rng) {
  const view::Camera& cam = t.camera;
  std::vector<Labelled> s;
  const auto add = [&](const std::string& name, const Polyline3& curve, CurveType label,
                       bool feature) {
    s.push_back({"two layers/" + name, penStroke(cam, curve, rng), label, feature});
  };
  // Which belt angles face the eye: the front half, around the angle nearest the eye.
  const auto beltStretch = [&t](double from, double to, double height) {
    return sampleCurve([&](double u) -> Vec3 { return t.belt(from + u * (to - from), height); },
                       200);
  };
  // The belt's front is where belt(t) . eye is largest; pick stretches around it.
  double front = 0.0;
  double best = -1e9;
  for (int i = 0; i < 360; ++i) {
    const double a = 2 * std::numbers::pi * i / 360.0;
    if (t.belt(a, 0).dot(cam.eye) > best) {
      best = t.belt(a, 0).dot(cam.eye);
      front = a;
    }
  }
  add("trace of the belt", beltStretch(front - 0.5, front + 0.3, 0.11), CurveType::ShellContour,
      true);
  add("trace of the belt, short", beltStretch(front + 0.1, front + 0.6, 0.1),
      CurveType::ShellContour, true);
  add("trace of the belt, reversed", beltStretch(front + 0.2, front - 0.7, 0.12),
      CurveType::ShellContour, true);
  return s;
}

const char* shortName(CurveType type) {
  switch (type) {
    case CurveType::ShellContour:
      return "contour";
    case CurveType::ShellProjection:
      return "projection";
    case CurveType::TangentPlane:
      return "tangent";
    case CurveType::NormalPlane:
      return "normal";
    case CurveType::PlanarFallback:
      return "fallback";
  }
  return "?";
}

// The type covering most of the stroke's arc length.
CurveType dominantType(const Classification& c, const Polyline2& pixels) {
  const std::vector<double> arc = geometry::cumulativeArcLength(pixels);
  std::map<CurveType, double> length;
  for (const StrokePiece& p : c.pieces) {
    length[p.type] += arc[p.last] - arc[p.first];
  }
  CurveType best = c.pieces.front().type;
  for (const auto& [type, len] : length) {
    if (len > length[best]) {
      best = type;
    }
  }
  return best;
}

TEST(StrokeClassifier, LabelledSuiteAgreesWithTheViewer) {
  Jitter rng(8);
  std::vector<std::unique_ptr<BaseModel>> models;
  models.push_back(sphereModel());
  models.push_back(blobModel());
  models.push_back(characterModel());
  models.push_back(limbModel());
  struct Case {
    Labelled stroke;
    const ShellScene* scene;
  };
  std::vector<Case> cases;
  const std::array<std::function<std::vector<Labelled>(const BaseModel&, Jitter&)>, 4> makers = {
      sphereStrokes, blobStrokes, characterStrokes, limbStrokes};
  for (std::size_t k = 0; k < models.size(); ++k) {
    for (Labelled& l : makers[k](*models[k], rng)) {
      cases.push_back({std::move(l), &models[k]->shell});
    }
  }
  TwoLayer two;
  const ShellScene twoScene = two.scene();
  ASSERT_EQ(twoScene.features.size(), 1U);  // the sphere layer has none, armour the belt
  for (Labelled& l : twoLayerStrokes(two, rng)) {
    cases.push_back({std::move(l), &twoScene});
  }
  // The two-layer case's other strokes, over the sphere with the belt as a feature curve.
  {
    const Vec2 c = pixelOf(two.camera, Vec3::Zero());
    const BaseModel& sphere = *models[0];
    cases.push_back(
        {{"two layers/loop",
          penStroke(two.camera, onOffsetSurface(sphere, loopAt(c + Vec2(60, -120), 25), 0.05), rng),
          CurveType::ShellProjection},
         &twoScene});
    cases.push_back(
        {{"two layers/tangent line",
          penStroke(two.camera, tangentLine(sphere, c + Vec2(-60, -110), Vec2(0.2, 1), 0.5, 0.05),
                    rng),
          CurveType::TangentPlane},
         &twoScene});
  }
  ASSERT_GE(cases.size(), 40U);

  std::map<std::pair<CurveType, CurveType>, int> confusion;
  int agree = 0;
  int single = 0;
  std::ostringstream misses;
  for (const Case& k : cases) {
    ASSERT_GE(k.stroke.pixels.size(), 3U) << k.stroke.name;
    const Classification c = classifyStroke(k.stroke.pixels, *k.scene);
    ASSERT_FALSE(c.pieces.empty());
    const CurveType got = dominantType(c, k.stroke.pixels);
    ++confusion[{k.stroke.label, got}];
    bool ok = got == k.stroke.label;
    if (ok && got == CurveType::ShellContour && k.stroke.feature) {
      ok = c.pieces.front().match && c.pieces.front().match->feature;
    }
    agree += ok ? 1 : 0;
    single += c.pieces.size() == 1 ? 1 : 0;
    if (!ok || c.pieces.size() != 1) {
      misses << "  " << k.stroke.name << ": labelled " << shortName(k.stroke.label) << ", pieces";
      for (const StrokePiece& p : c.pieces) {
        misses << " [" << p.first << "-" << p.last << " " << shortName(p.type)
               << (p.match ? " matched" : "") << " k=" << p.meanCurvature;
        if (p.match) {
          misses << " mid=" << p.match->midpointDistance << " mean=" << p.match->meanDistance
                 << (p.match->feature ? " feature" : " contour") << p.match->index;
        }
        misses << "]";
      }
      misses << "\n";
    }
  }
  std::ostringstream table;
  table << "labelled \\ classified";
  const std::array<CurveType, 4> types = {CurveType::ShellContour, CurveType::ShellProjection,
                                          CurveType::TangentPlane, CurveType::NormalPlane};
  for (const CurveType t : types) {
    table << std::setw(12) << shortName(t);
  }
  table << "\n";
  for (const CurveType l : types) {
    table << std::setw(21) << shortName(l);
    for (const CurveType t : types) {
      table << std::setw(12) << confusion[{l, t}];
    }
    table << "\n";
  }
  const double rate = static_cast<double>(agree) / static_cast<double>(cases.size());
  std::cout << "Labelled suite: " << agree << " of " << cases.size() << " agree ("
            << std::setprecision(3) << 100.0 * rate << " %), " << single << " read as one piece\n"
            << table.str() << misses.str();
  EXPECT_GE(rate, 0.95);
}

// How far p is from the silhouette circle of the unit sphere at the origin seen from `eye`:
// |p| = 1 and p . e = 1 / |eye| with e = eye / |eye| (the tangent cone's circle of contact). A
// mesh contour follows edges, so it zigzags about the circle by up to a ring's spacing (the
// sphere of resolution 96 has 48 rings: pi / 48 ~ 0.065).
constexpr double kRing = 0.07;
double silhouetteError(const Vec3& p, const Vec3& eye) {
  const double d = eye.norm();
  return std::max(std::abs(p.norm() - 1.0), std::abs(p.dot(eye / d) - 1.0 / d));
}

Polyline2 straightPixels(const Vec2& a, const Vec2& b, double spacing = 2.5) {
  const auto n = static_cast<std::size_t>(std::ceil((b - a).norm() / spacing)) + 1;
  Polyline2 out;
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(a + (b - a) * (static_cast<double>(i) / static_cast<double>(n - 1)));
  }
  return out;
}

Polyline2 rotatedAboutMiddle(const Polyline2& s, double degrees) {
  const Vec2 mid = s[s.size() / 2];
  const double a = degrees * std::numbers::pi / 180.0;
  Polyline2 out;
  for (const Vec2& p : s) {
    const Vec2 d = p - mid;
    out.push_back(mid + Vec2(std::cos(a) * d.x() - std::sin(a) * d.y(),
                             std::sin(a) * d.x() + std::cos(a) * d.y()));
  }
  return out;
}

TEST(StrokeClassifier, OffsetSilhouetteMatchesTheSegmentBetweenTheNearestContourPoints) {
  const auto m = sphereModel();
  Jitter rng(1);
  const Polyline2 stroke =
      penStroke(m->camera, offsetContour(*m, pixelOf(m->camera, Vec3(1, 0, 0)), 120, 0.05), rng);
  const Classification c = classifyStroke(stroke, m->shell);
  ASSERT_EQ(c.pieces.size(), 1U);
  const StrokePiece& p = c.pieces.front();
  EXPECT_EQ(p.type, CurveType::ShellContour);
  ASSERT_TRUE(p.match.has_value());
  EXPECT_FALSE(p.match->feature);
  EXPECT_EQ(p.first, 0U);
  EXPECT_EQ(p.last, stroke.size() - 1);
  ASSERT_GE(p.match->segment.size(), 2U);
  // The segment lies on the sphere's (mesh) silhouette and runs
  // from beside the stroke's start to beside its end (the offset is 0.05 units ~ 11 px).
  for (const Vec3& q : p.match->segment) {
    EXPECT_LT(silhouetteError(q, m->camera.eye), kRing);
  }
  EXPECT_LT((pixelOf(m->camera, p.match->segment.front()) - stroke.front()).norm(), 16.0);
  EXPECT_LT((pixelOf(m->camera, p.match->segment.back()) - stroke.back()).norm(), 16.0);
  EXPECT_LT(p.match->midpointDistance, 1280.0 / 25);
  EXPECT_LE(p.match->meanDistance, 1280.0 / 160);
  EXPECT_FALSE(p.startOn);
  EXPECT_FALSE(p.endOn);
}

TEST(StrokeClassifier, ShapeMatchingThresholds) {
  const auto m = sphereModel();
  Jitter rng(2);
  const Vec2 anchor = pixelOf(m->camera, Vec3(1, 0, 0));
  // About 224 px per unit at the silhouette: 0.13 -> ~29 px off (< δmid = 51.2 px), 0.3 -> ~67.
  const Polyline2 near = penStroke(m->camera, offsetContour(*m, anchor, 120, 0.13), rng);
  const Polyline2 far = penStroke(m->camera, offsetContour(*m, anchor, 120, 0.3), rng);
  const Classification cn = classifyStroke(near, m->shell);
  const Classification cf = classifyStroke(far, m->shell);
  ASSERT_EQ(cn.pieces.size(), 1U);
  EXPECT_TRUE(cn.pieces.front().match.has_value());
  ASSERT_EQ(cf.pieces.size(), 1U);
  EXPECT_FALSE(cf.pieces.front().match.has_value());
  EXPECT_EQ(cf.pieces.front().type, CurveType::ShellContour);  // all off: unmatched contour
  // The near stroke turned by 60 degrees about its middle no longer matches (little or no global
  // rotation).
  const Polyline2 turned = rotatedAboutMiddle(near, 60.0);
  for (const StrokePiece& p : classifyStroke(turned, m->shell).pieces) {
    EXPECT_FALSE(p.match.has_value());
  }
  // A wiggle along the contour fails the mean distance test (δavg = 8 px) though its midpoint
  // is close: the offset silhouette plus a 20 px sine across it.
  Polyline2 wiggly = near;
  const std::vector<double> arc = geometry::cumulativeArcLength(wiggly);
  for (std::size_t i = 1; i + 1 < wiggly.size(); ++i) {
    const Vec2 d = (near[i + 1] - near[i - 1]).normalized();
    wiggly[i] +=
        20.0 * std::sin(2 * std::numbers::pi * 3 * arc[i] / arc.back()) * Vec2(-d.y(), d.x());
  }
  for (const StrokePiece& p : classifyStroke(wiggly, m->shell).pieces) {
    EXPECT_FALSE(p.match.has_value());
  }
}

// A flat scene for hand-made contours: camera at z = 5 looking at the origin, no geometry.
struct FlatScene {
  scene::RayScene empty;
  ShellScene shell;
  FlatScene() {
    shell.camera =
        view::Camera::lookAt(Vec3(0, 0, 5), Vec3::Zero(), Vec3::UnitY(), 40.0, 1280, 800);
    shell.base = &empty;
  }
  static Polyline3 line(double y) { return {Vec3(-1, y, 0), Vec3(0, y, 0), Vec3(1, y, 0)}; }
  Polyline2 strokeAt(double y) const {
    return straightPixels(pixelOf(shell.camera, Vec3(-0.6, y, 0)),
                          pixelOf(shell.camera, Vec3(0.6, y, 0)));
  }
};

TEST(StrokeClassifier, LowestMidpointDistanceWins) {
  FlatScene f;
  f.shell.contours = {FlatScene::line(0.0), FlatScene::line(0.15)};  // 0.15 units ~ 33 px apart
  const Classification a = classifyStroke(f.strokeAt(0.04), f.shell);
  ASSERT_EQ(a.pieces.size(), 1U);
  ASSERT_TRUE(a.pieces.front().match.has_value());
  EXPECT_EQ(a.pieces.front().match->index, 0U);
  const Classification b = classifyStroke(f.strokeAt(0.11), f.shell);
  ASSERT_TRUE(b.pieces.front().match.has_value());
  EXPECT_EQ(b.pieces.front().match->index, 1U);
  // The midpoint distance is the distance between the lines: 0.04 units at depth 5.
  const double px = 0.04 / f.shell.camera.pixelSizeAt(5.0);
  EXPECT_NEAR(a.pieces.front().match->midpointDistance, px, 0.5);
  // A feature curve nearer than both contours wins, and names itself.
  f.shell.features = {FeatureCurve{"c7", FlatScene::line(0.05), 0.2, false}};
  const Classification c = classifyStroke(f.strokeAt(0.045), f.shell);
  ASSERT_TRUE(c.pieces.front().match.has_value());
  EXPECT_TRUE(c.pieces.front().match->feature);
  EXPECT_EQ(c.pieces.front().match->index, 0U);
  EXPECT_EQ(c.pieces.front().match->featureId, "c7");
  // The segment runs from the stroke's start to its end: reversed for a reversed stroke.
  Polyline2 reversed = f.strokeAt(0.045);
  std::reverse(reversed.begin(), reversed.end());
  const Classification r = classifyStroke(reversed, f.shell);
  ASSERT_TRUE(r.pieces.front().match.has_value());
  EXPECT_NEAR(r.pieces.front().match->segment.front().x(), 0.6, 1e-6);
  EXPECT_NEAR(r.pieces.front().match->segment.back().x(), -0.6, 1e-6);
}

TEST(StrokeClassifier, SamplesAreOnWhereTheirRaysHitTheBase) {
  const auto m = sphereModel();
  const Vec2 c = pixelOf(m->camera, Vec3::Zero());
  const Polyline2 stroke = straightPixels(c + Vec2(-400, 37), c + Vec2(400, 37));
  const Classification cl = classifyStroke(stroke, m->shell);
  ASSERT_EQ(cl.samples.size(), stroke.size());
  int checked = 0;
  for (std::size_t i = 0; i < stroke.size(); ++i) {
    // The ray meets the unit sphere when its distance to the centre is below 1.
    const geometry::Ray ray = m->camera.rayThroughPixel(stroke[i]);
    const Vec3 toCentre = -ray.origin;
    const double miss = (toCentre - toCentre.dot(ray.direction) * ray.direction).norm();
    if (std::abs(miss - 1.0) < 3e-3) {
      continue;  // within the tessellation's reach of the rim
    }
    EXPECT_EQ(cl.samples[i].on, miss < 1.0) << i;
    EXPECT_EQ(cl.samples[i].hit.has_value(), cl.samples[i].on);
    if (cl.samples[i].hit) {
      EXPECT_NEAR(cl.samples[i].hit->point.norm(), 1.0, 2e-3);  // inside the sphere by the facets
    }
    ++checked;
  }
  EXPECT_GT(checked, 300);
  // Both ends off but not all: a surface curve, straight -> tangent plane.
  ASSERT_EQ(cl.pieces.size(), 1U);
  EXPECT_EQ(cl.pieces.front().type, CurveType::TangentPlane);
  EXPECT_FALSE(cl.pieces.front().startOn);
  EXPECT_FALSE(cl.pieces.front().endOn);
}

TEST(StrokeClassifier, NormalPlaneNeedsTheTangentAlongTheProjectedNormal) {
  const auto m = sphereModel();
  const Vec3 p = dir(0.55, 0.55, 0.63);
  const auto s = surfaceAt(*m, pixelOf(m->camera, p));
  ASSERT_TRUE(s.has_value());
  const Vec2 start = pixelOf(m->camera, s->point);
  const Vec2 n2 = (pixelOf(m->camera, s->point + 0.01 * s->normal) - start).normalized();
  const auto rotated = [](const Vec2& v, double deg) {
    const double a = deg * std::numbers::pi / 180.0;
    return Vec2(std::cos(a) * v.x() - std::sin(a) * v.y(),
                std::sin(a) * v.x() + std::cos(a) * v.y());
  };
  const auto typeOf = [&](const Vec2& d) {
    const Classification c = classifyStroke(straightPixels(start, start + 250.0 * d), m->shell);
    EXPECT_EQ(c.pieces.size(), 1U);
    EXPECT_TRUE(c.pieces.front().startOn);
    EXPECT_FALSE(c.pieces.front().endOn);
    return c.pieces.front().type;
  };
  EXPECT_EQ(typeOf(n2), CurveType::NormalPlane);
  EXPECT_EQ(typeOf(rotated(n2, 15)), CurveType::NormalPlane);  // within 25 degrees
  EXPECT_EQ(typeOf(rotated(n2, -15)), CurveType::NormalPlane);
  EXPECT_NE(typeOf(rotated(n2, 40)), CurveType::NormalPlane);
  // Along the surface (perpendicular to the normal's image) it is a tangent plane curve.
  const Classification along =
      classifyStroke(straightPixels(start, start + 120.0 * rotated(n2, 90)), m->shell);
  ASSERT_EQ(along.pieces.size(), 1U);
  EXPECT_TRUE(along.pieces.front().startOn);
  EXPECT_EQ(along.pieces.front().type, CurveType::TangentPlane);
}

TEST(StrokeClassifier, StraightnessThresholdIsAMeanRadiusOf40Pixels) {
  // A big plane facing the eye: every sample is on, the normal points at the eye (no 2D
  // direction), so straightness alone decides.
  auto board =
      makeModel("board", {mesh::plane({20.0, Vec3::Zero(), Vec3::UnitZ(), 4})},
                view::Camera::lookAt(Vec3(0, 0, 5), Vec3::Zero(), Vec3::UnitY(), 40.0, 1280, 800));
  const Vec2 c(640, 400);
  const auto arc = [&c](double r) {
    Polyline2 out;
    for (int i = 0; i <= 200; ++i) {
      const double a = std::numbers::pi * i / 200.0;
      out.push_back(c + r * Vec2(std::cos(a), -std::sin(a)));
    }
    return out;
  };
  for (const double r : {25.0, 30.0, 60.0, 120.0}) {
    const Classification cl = classifyStroke(arc(r), board->shell);
    ASSERT_EQ(cl.pieces.size(), 1U) << r;
    // Menger curvature of points on a circle is exactly 1 / r.
    EXPECT_NEAR(cl.pieces.front().meanCurvature, 1.0 / r, 0.02 / r) << r;
    EXPECT_EQ(cl.pieces.front().type,
              r < 40.0 ? CurveType::ShellProjection : CurveType::TangentPlane)
        << r;
  }
  const Classification line = classifyStroke(straightPixels(c, c + Vec2(200, 50)), board->shell);
  EXPECT_EQ(line.pieces.front().type, CurveType::TangentPlane);
  EXPECT_NEAR(line.pieces.front().meanCurvature, 0.0, 1e-9);
}

TEST(StrokeClassifier, SplitsAtACornerBetweenParts) {
  // A straight line along the sphere's upper front, then a sharp turn up along the normal: a
  // tangent plane piece and a normal plane piece meeting at the corner.
  const auto m = sphereModel();
  const Vec2 c = pixelOf(m->camera, Vec3::Zero());
  const Vec2 corner = c + Vec2(0, -150);
  const auto s = surfaceAt(*m, corner);
  ASSERT_TRUE(s.has_value());
  const Vec2 n2 = (pixelOf(m->camera, s->point + 0.01 * s->normal) - corner).normalized();
  Polyline2 stroke = straightPixels(c + Vec2(-130, -150), corner);
  const std::size_t cornerIndex = stroke.size() - 1;
  const Polyline2 up = straightPixels(corner, corner + 220.0 * n2);
  stroke.insert(stroke.end(), up.begin() + 1, up.end());
  const Classification cl = classifyStroke(stroke, m->shell);
  ASSERT_EQ(cl.pieces.size(), 2U);
  EXPECT_EQ(cl.pieces[0].type, CurveType::TangentPlane);
  EXPECT_EQ(cl.pieces[1].type, CurveType::NormalPlane);
  EXPECT_EQ(cl.pieces[0].first, 0U);
  EXPECT_EQ(cl.pieces[0].last, cl.pieces[1].first);
  EXPECT_EQ(cl.pieces[1].last, stroke.size() - 1);
  EXPECT_NEAR(static_cast<double>(cl.pieces[0].last), static_cast<double>(cornerIndex), 3.0);
  EXPECT_TRUE(cl.pieces[0].startOn);
  EXPECT_TRUE(cl.pieces[1].startOn);
  EXPECT_FALSE(cl.pieces[1].endOn);
}

TEST(StrokeClassifier, BadInputIsAnInputError) {
  const auto m = sphereModel();
  const Polyline2 ok = straightPixels(Vec2(100, 100), Vec2(300, 120));
  EXPECT_THROW(classifyStroke({Vec2(100, 100)}, m->shell), InputError);
  EXPECT_THROW(classifyStroke({}, m->shell), InputError);
  EXPECT_THROW(classifyStroke({Vec2(5, 5), Vec2(5, 5), Vec2(5, 5)}, m->shell), InputError);
  EXPECT_THROW(classifyStroke({Vec2(5, 5), Vec2(std::nan(""), 5)}, m->shell), InputError);
  EXPECT_THROW(classifyStroke({Vec2(5, 5), Vec2(INFINITY, 5)}, m->shell), InputError);
  ShellScene noBase = m->shell;
  noBase.base = nullptr;
  EXPECT_THROW(classifyStroke(ok, noBase), InputError);
  ShellScene badCamera = m->shell;
  badCamera.camera.width = 0;
  EXPECT_THROW(classifyStroke(ok, badCamera), InputError);
  ClassifierOptions badOptions;
  badOptions.curvatureSpacing = 0.0;
  EXPECT_THROW(classifyStroke(ok, m->shell, badOptions), InputError);
  try {
    classifyStroke({Vec2(1, 2)}, m->shell);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("two distinct points"), std::string::npos) << e.what();
  }
}

TEST(StrokeClassifier, EmptySceneReadsEveryStrokeAsAShellContour) {
  FlatScene f;
  const Classification c = classifyStroke(straightPixels(Vec2(100, 100), Vec2(900, 500)), f.shell);
  ASSERT_EQ(c.pieces.size(), 1U);
  EXPECT_EQ(c.pieces.front().type, CurveType::ShellContour);
  EXPECT_FALSE(c.pieces.front().match.has_value());
  for (const StrokeSample& s : c.samples) {
    EXPECT_FALSE(s.on);
  }
  // Two samples are enough.
  EXPECT_EQ(classifyStroke({Vec2(10, 10), Vec2(20, 10)}, f.shell).pieces.size(), 1U);
}

TEST(StrokeClassifier, ScribblesAreDeterministicAndCoveredByPieces) {
  // Random scribbles, zigzags with repeated samples and a long spiral over the character: every
  // classification is the same twice, its pieces cover the stroke in order, and matches carry a
  // segment.
  const auto m = characterModel();
  Jitter rng(99);
  std::vector<Polyline2> strokes;
  for (int k = 0; k < 12; ++k) {
    Polyline2 s;
    Vec2 p(640 + rng.next(300), 400 + rng.next(300));
    const int n = 20 + static_cast<int>(std::abs(rng.next(200)));
    for (int i = 0; i < n; ++i) {
      s.push_back(p);
      if (i % 7 == 3) {
        s.push_back(p);  // a repeated sample
      }
      p += Vec2(rng.next(15), rng.next(15));
    }
    strokes.push_back(s);
  }
  Polyline2 spiral;
  for (int i = 0; i < 4000; ++i) {
    const double a = 0.01 * i;
    spiral.push_back(Vec2(640, 400) + (10 + 0.08 * i) * Vec2(std::cos(a), std::sin(a)));
  }
  strokes.push_back(spiral);
  for (const Polyline2& s : strokes) {
    const Classification a = classifyStroke(s, m->shell);
    const Classification b = classifyStroke(s, m->shell);
    ASSERT_EQ(a.samples.size(), s.size());
    ASSERT_FALSE(a.pieces.empty());
    EXPECT_EQ(a.pieces.front().first, 0U);
    EXPECT_EQ(a.pieces.back().last, s.size() - 1);
    ASSERT_EQ(a.pieces.size(), b.pieces.size());
    for (std::size_t i = 0; i < a.pieces.size(); ++i) {
      EXPECT_LT(a.pieces[i].first, a.pieces[i].last);
      if (i > 0) {
        EXPECT_EQ(a.pieces[i].first, a.pieces[i - 1].last);
        EXPECT_NE(a.pieces[i].type, a.pieces[i - 1].type);
      }
      EXPECT_EQ(a.pieces[i].type, b.pieces[i].type);
      EXPECT_EQ(a.pieces[i].first, b.pieces[i].first);
      EXPECT_EQ(a.pieces[i].meanCurvature, b.pieces[i].meanCurvature);
      EXPECT_EQ(a.pieces[i].startOn, a.samples[a.pieces[i].first].on);
      if (a.pieces[i].match) {
        EXPECT_EQ(a.pieces[i].type, CurveType::ShellContour);
        EXPECT_GE(a.pieces[i].match->segment.size(), 2U);
      }
    }
  }
}

TEST(ShellScene, FeaturesAreTheCurvesUpToTheBaseLayerWithTheirHeights) {
  TwoLayer t;
  document::Curve plain;  // no "shell.height": its height is its distance to the sphere
  plain.id = t.doc.allocateId(document::ItemKind::Curve);
  for (int i = 0; i <= 50; ++i) {
    plain.points.push_back(1.2 * dir(std::cos(0.03 * i), 0.2, std::sin(0.03 * i)));
  }
  t.doc.layer("armour").curves.push_back(plain);
  const ShellScene s = t.scene();
  EXPECT_EQ(s.camera, t.camera);
  ASSERT_NE(s.base, nullptr);
  EXPECT_EQ(s.base->objectCount(), 1U);
  ASSERT_EQ(s.features.size(), 2U);
  EXPECT_EQ(s.features[0].id, t.doc.layer("armour").curves[0].id);
  EXPECT_EQ(s.features[0].height, 0.08);
  EXPECT_EQ(s.features[1].id, plain.id);
  EXPECT_NEAR(s.features[1].height, 0.2, 2e-3);  // the mesh lies within 5e-4 inside the sphere
  // The contours: the sphere's silhouette, all of it visible.
  ASSERT_EQ(s.contours.size(), 1U);
  for (const Vec3& p : s.contours.front()) {
    EXPECT_LT(silhouetteError(p, t.camera.eye), kRing);
  }
  // Asked again: from the cache.
  const std::size_t reused = t.cache.stats().reused;
  const ShellScene again = t.scene();
  EXPECT_GT(t.cache.stats().reused, reused);
  EXPECT_EQ(again.contours, s.contours);
  const ToolContext context{t.doc, t.rays, t.camera, t.cache};
  EXPECT_THROW((void)shellScene(context, "nowhere"), InputError);
}

TEST(ShellScene, AClosedContourSeenAcrossItsSeamIsOneRun) {
  // A circle of radius 1 in z = 0 starting (and ending) at +x, seen from z = 5; a small sphere
  // in front of its leftmost point hides a stretch there.
  const view::Camera camera =
      view::Camera::lookAt(Vec3(0, 0, 5), Vec3::Zero(), Vec3::UnitY(), 40.0, 1280, 800);
  Polyline3 circle;
  for (int i = 0; i <= 64; ++i) {
    circle.push_back(
        Vec3(std::cos(2 * std::numbers::pi * i / 64), std::sin(2 * std::numbers::pi * i / 64), 0));
  }
  circle.back() = circle.front();
  scene::RayScene blocker;
  blocker.add(
      std::make_shared<const mesh::TriangleMesh>(mesh::sphere({0.3, Vec3(-0.85, 0, 1.0), 32})));
  const std::vector<Polyline3> runs = visibleContourRuns({circle}, camera, blocker);
  ASSERT_EQ(runs.size(), 1U);
  // It starts after the hidden stretch and ends before it, through the seam at +x.
  EXPECT_LT(runs.front().front().x(), 0.0);
  EXPECT_LT(runs.front().back().x(), 0.0);
  EXPECT_GT(runs.front().size(), 40U);
  EXPECT_LT(runs.front().size(), 64U);
  // Nothing in the way: the loop stays whole and closed.
  const scene::RayScene nothing;
  const std::vector<Polyline3> whole = visibleContourRuns({circle}, camera, nothing);
  ASSERT_EQ(whole.size(), 1U);
  EXPECT_EQ(whole.front(), circle);
}

TEST(ShellScene, HiddenContourPointsAreLeftOut) {
  // A small sphere behind a big one, half hidden: no kept contour point of the small one lies
  // behind the big one (analytic ray test), and some of it is kept.
  const Vec3 back(0.9, 0.3, -2.0);
  auto m = makeModel("two spheres",
                     {mesh::sphere({1.0, Vec3::Zero(), 96}), mesh::sphere({0.6, back, 96})},
                     testCamera(Vec3(0.3, 0.1, -0.5), 6.0));
  std::size_t kept = 0;
  for (const Polyline3& run : m->shell.contours) {
    for (const Vec3& p : run) {
      if ((p - back).norm() > 0.61) {
        continue;  // a point of the big sphere
      }
      ++kept;
      // The segment from the eye to p must not pass within 0.999 of the big sphere's centre.
      const Vec3 e = m->camera.eye;
      const Vec3 d = (p - e).normalized();
      const double t = std::clamp(-e.dot(d), 0.0, (p - e).norm());
      EXPECT_GT((e + t * d).norm(), 0.999) << p.transpose();
    }
  }
  EXPECT_GT(kept, 20U);
  EXPECT_GE(m->shell.contours.size(), 2U);
}
}  // namespace
}  // namespace skein::tools::shell
