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

constexpr double kPi = std::numbers::pi;

struct Labelled {
  std::string name;
  Polyline2 pixels;
  CurveType label;
  bool feature = false;  // a shell contour that must match a feature curve (else a contour)
};

// Pixel curves for the generators.
std::function<Vec2(double)> loopAt(const Vec2& c, double r) {
  return [c, r](double t) -> Vec2 {
    return c + r * Vec2(std::cos(2 * kPi * t), std::sin(2 * kPi * t));
  };
}
std::function<Vec2(double)> waveBetween(const Vec2& a, const Vec2& b, double amplitude,
                                        double periods) {
  return [a, b, amplitude, periods](double t) -> Vec2 {
    const Vec2 d = b - a;
    const Vec2 n(-d.y() / d.norm(), d.x() / d.norm());
    return a + t * d + amplitude * std::sin(2 * kPi * periods * t) * n;
  };
}
std::function<Vec2(double)> arcAt(const Vec2& c, double r, double fromDeg, double toDeg) {
  return [c, r, fromDeg, toDeg](double t) -> Vec2 {
    const double a = (fromDeg + t * (toDeg - fromDeg)) * kPi / 180.0;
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
      beltCurve.points.push_back(belt(2 * kPi * i / 720.0, beltHeight));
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
    const double a = 2 * kPi * i / 360.0;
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

}  // namespace
}  // namespace skein::tools::shell
