// Headless rendering checked by pixel statistics against geometry computed independently of the
// renderer (analytic silhouettes, Camera::project, a brute-force ray cast).

#include "skein/error.h"
#include "skein/mesh/primitives.h"
#include "skein/render/headless_context.h"
#include "skein/render/image.h"
#include "skein/render/renderer.h"

#include "support/test_output.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <optional>
#include <thread>

namespace skein::render {
namespace {

constexpr double kFovDeg = 40.0;
constexpr int kWidth = 320;
constexpr int kHeight = 200;

view::Camera frontCamera() {
  return view::Camera::lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, kFovDeg, kWidth, kHeight);
}

// Largest per-channel difference (0-255) between a pixel and a colour.
int distance(const Image& image, int x, int y, const Color& colour) {
  const std::size_t at = 4 * (static_cast<std::size_t>(y) * image.width + x);
  int worst = 0;
  for (int k = 0; k < 3; ++k) {
    const int expected = static_cast<int>(std::lround(255.0 * colour[k]));
    worst = std::max(worst, std::abs(static_cast<int>(image.rgba[at + k]) - expected));
  }
  return worst;
}

// The pixel containing a continuous pixel position.
std::pair<int, int> pixelAt(const Vec3& projected) {
  return {static_cast<int>(std::floor(projected.x())), static_cast<int>(std::floor(projected.y()))};
}

bool isBackground(const Image& image, int x, int y, const RenderStyle& style = {}) {
  return distance(image, x, y, style.background) <= 2;
}

// A lit mesh pixel: clearly not background, and as neutral as the mesh colour.
bool isMeshShade(const Image& image, int x, int y) {
  const std::size_t at = 4 * (static_cast<std::size_t>(y) * image.width + x);
  const auto [lo, hi] = std::minmax({image.rgba[at], image.rgba[at + 1], image.rgba[at + 2]});
  return distance(image, x, y, RenderStyle{}.background) > 20 && hi - lo < 25;
}

bool isCurveColour(const Image& image, int x, int y, const Color& colour) {
  return distance(image, x, y, colour) <= 12;
}

document::Document sphereDocument(const Vec3& centre) {
  document::Document doc;
  doc.addLayer("base").meshes.push_back(
      {"m1", "builtin:sphere",
       std::make_shared<const mesh::TriangleMesh>(mesh::sphere({1.0, centre, 48})), 0});
  return doc;
}

void addCurve(document::Document& doc, const std::string& id, Polyline3 points,
              bool closed = false) {
  document::Curve curve;
  curve.id = id;
  curve.points = std::move(points);
  curve.closed = closed;
  doc.layers.front().curves.push_back(std::move(curve));
}

struct Coverage {
  Vec2 centroid = Vec2::Zero();
  std::size_t count = 0;
};

// Centroid (pixel centres) and count of the pixels that are not background.
Coverage foreground(const Image& image) {
  Coverage c;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (distance(image, x, y, RenderStyle{}.background) > 8) {
        c.centroid += Vec2(x + 0.5, y + 0.5);
        ++c.count;
      }
    }
  }
  c.centroid /= static_cast<double>(std::max<std::size_t>(c.count, 1));
  return c;
}

// Silhouette radius in pixels of a unit sphere seen from distance 5 on the axis.
double sphereRadiusPixels() {
  const double angularRadius = std::asin(1.0 / 5.0);
  return std::tan(angularRadius) / std::tan(0.5 * kFovDeg * std::numbers::pi / 180.0) *
         (0.5 * kHeight);
}

// Nearest ray-triangle hit (Moller-Trumbore), brute force.
std::optional<Vec3> castRay(const mesh::TriangleMesh& mesh, const geometry::Ray& ray) {
  std::optional<double> best;
  for (const Vec3i& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3 e1 = mesh.vertices[t[1]] - a;
    const Vec3 e2 = mesh.vertices[t[2]] - a;
    const Vec3 p = ray.direction.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-12) {
      continue;
    }
    const Vec3 s = ray.origin - a;
    const double u = s.dot(p) / det;
    const Vec3 q = s.cross(e1);
    const double v = ray.direction.dot(q) / det;
    const double dist = e2.dot(q) / det;
    if (u >= 0 && v >= 0 && u + v <= 1 && dist > 0 && (!best || dist < *best)) {
      best = dist;
    }
  }
  if (!best) {
    return std::nullopt;
  }
  return ray.at(*best);
}

TEST(HeadlessRender, SphereFillsItsAnalyticSilhouette) {
  const view::Camera camera = frontCamera();
  const Image image = renderToImage(sphereDocument(Vec3::Zero()), camera);
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  ASSERT_EQ(image.rgba.size(), 4u * kWidth * kHeight);

  const double radius = sphereRadiusPixels();
  const Vec2 centre(0.5 * kWidth, 0.5 * kHeight);
  int inside = 0;
  int outside = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const double r = (Vec2(x + 0.5, y + 0.5) - centre).norm();
      if (r < 0.95 * radius) {
        ++inside;
        EXPECT_TRUE(isMeshShade(image, x, y)) << "inside the silhouette at " << x << ", " << y;
      } else if (r > 1.15 * radius) {
        ++outside;
        EXPECT_TRUE(isBackground(image, x, y)) << "outside the silhouette at " << x << ", " << y;
      }
    }
  }
  EXPECT_GT(inside, 8000);
  EXPECT_GT(outside, 40000);

  const Coverage fg = foreground(image);
  EXPECT_NEAR(fg.centroid.x(), centre.x(), 1.0);
  EXPECT_NEAR(fg.centroid.y(), centre.y(), 1.0);
  EXPECT_NEAR(static_cast<double>(fg.count), std::numbers::pi * radius * radius,
              0.04 * std::numbers::pi * radius * radius);
}

TEST(HeadlessRender, OffsetSphereAppearsWhereTheCameraProjectsIt) {
  const view::Camera camera = frontCamera();
  const Vec3 centre(1, 0, 0);
  const Image image = renderToImage(sphereDocument(centre), camera);

  // The silhouette is an ellipse whose horizontal extremes are the tangents from the eye.
  const double toCentre = std::atan2(1.0, 5.0);
  const double angularRadius = std::asin(1.0 / std::sqrt(26.0));
  const double pixelsPerTan = 0.5 * kHeight / std::tan(0.5 * kFovDeg * std::numbers::pi / 180.0);
  const double left = 0.5 * kWidth + std::tan(toCentre - angularRadius) * pixelsPerTan;
  const double right = 0.5 * kWidth + std::tan(toCentre + angularRadius) * pixelsPerTan;

  const Coverage fg = foreground(image);
  EXPECT_NEAR(fg.centroid.x(), 0.5 * (left + right), 1.0);
  EXPECT_NEAR(fg.centroid.y(), 0.5 * kHeight, 1.0);

  const Vec3 projected = camera.project(centre);
  EXPECT_GT(projected.x(), 0.5 * kWidth + 40);
  EXPECT_NEAR(fg.centroid.x(), projected.x(), 3.0);  // perspective moves the ellipse outwards
  const auto [px, py] = pixelAt(projected);
  EXPECT_TRUE(isMeshShade(image, px, py));
  EXPECT_TRUE(isBackground(image, static_cast<int>(left) - 3, kHeight / 2));
  EXPECT_TRUE(isMeshShade(image, static_cast<int>(left) + 3, kHeight / 2));
  EXPECT_TRUE(isMeshShade(image, static_cast<int>(right) - 3, kHeight / 2));
  EXPECT_TRUE(isBackground(image, static_cast<int>(right) + 3, kHeight / 2));
}

TEST(HeadlessRender, OrthographicSphereHasItsWorldRadius) {
  view::Camera camera = frontCamera();
  camera.projection = view::Projection::Orthographic;
  camera.orthoHeight = 3.0;
  const Image image = renderToImage(sphereDocument(Vec3::Zero()), camera);
  const double radius = kHeight / camera.orthoHeight;  // 1 world unit in pixels
  const Vec2 centre(0.5 * kWidth, 0.5 * kHeight);
  for (int y = 0; y < kHeight; y += 3) {
    for (int x = 0; x < kWidth; x += 3) {
      const double r = (Vec2(x + 0.5, y + 0.5) - centre).norm();
      if (r < 0.97 * radius) {
        EXPECT_TRUE(isMeshShade(image, x, y)) << x << ", " << y;
      } else if (r > 1.03 * radius) {
        EXPECT_TRUE(isBackground(image, x, y)) << x << ", " << y;
      }
    }
  }
}

TEST(HeadlessRender, CurveIsDrawnAlongItsProjection) {
  const view::Camera camera = frontCamera();
  document::Document doc;
  doc.addLayer("base");
  const Polyline3 points{{-1.5, -0.5, 0}, {-0.5, 0.6, 0}, {0.5, -0.6, 0}, {1.5, 0.5, 0}};
  addCurve(doc, "c1", points);
  const RenderStyle style;
  const Image image = renderToImage(doc, camera, style);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    for (const double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      const auto [x, y] = pixelAt(camera.project((1 - t) * points[i] + t * points[i + 1]));
      EXPECT_TRUE(isCurveColour(image, x, y, style.curveColor))
          << "segment " << i << " t " << t << " at " << x << ", " << y;
    }
  }
  EXPECT_TRUE(isBackground(image, 5, 5));
  EXPECT_TRUE(isBackground(image, kWidth / 2, 20));
}

TEST(HeadlessRender, CurveIsACapsuleOfItsWidthInPixels) {
  const view::Camera camera = frontCamera();
  document::Document doc;
  doc.addLayer("base");
  addCurve(doc, "c1", {{-1, 0, 0}, {1, 0, 0}});
  RenderStyle style;
  style.curveWidth = 8.0f;
  const Image image = renderToImage(doc, camera, style);
  const Vec2 a = camera.project({-1, 0, 0}).head<2>();
  const Vec2 b = camera.project({1, 0, 0}).head<2>();
  const double half = 0.5 * style.curveWidth;
  int inside = 0;
  int capCorners = 0;  // outside the capsule but inside its bounding rectangle
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const Vec2 p(x + 0.5, y + 0.5);
      const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      const double d = (p - (a + t * (b - a))).norm();
      if (d < half - 0.5) {
        ++inside;
        EXPECT_TRUE(isCurveColour(image, x, y, style.curveColor)) << x << ", " << y;
      } else if (d > half + 0.5) {
        capCorners += std::abs(p.y() - a.y()) < half ? 1 : 0;
        EXPECT_TRUE(isBackground(image, x, y)) << x << ", " << y;
      }
    }
  }
  EXPECT_GE(inside, static_cast<int>((b.x() - a.x()) * (2 * half - 2)));
  EXPECT_GT(capCorners, 4);
}

// A curve drawn with a pen is as wide as it was pressed (the mean pressure of its strokes): at
// half pressure it covers about half the pixels of the same curve drawn with a mouse (pressure
// 1, as wide as the style's width).
TEST(HeadlessRender, ACurvesWidthIsItsDrawnPressure) {
  const view::Camera camera = frontCamera();
  RenderStyle style;
  style.curveWidth = 12.0f;
  const auto covered = [&](double pressure) {
    document::Document doc;
    doc.addLayer("base");
    addCurve(doc, "c1", {{-1, 0, 0}, {1, 0, 0}});
    document::DrawnStroke drawn;
    drawn.camera = camera;
    for (int i = 0; i < 5; ++i) {
      drawn.stroke.points.push_back({Vec2(100.0 + 20 * i, 100.0), 16.0 * i, pressure});
    }
    doc.layers.front().curves.front().strokes.push_back(drawn);
    const Image image = renderToImage(doc, camera, style);
    int n = 0;
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        n += isCurveColour(image, x, y, style.curveColor) ? 1 : 0;
      }
    }
    return n;
  };
  const int full = covered(1.0);
  const int half = covered(0.5);
  const double length = (camera.project({1, 0, 0}) - camera.project({-1, 0, 0})).norm();
  EXPECT_NEAR(full, length * 12.0, 0.15 * length * 12.0);
  EXPECT_NEAR(half, length * 6.0, 0.15 * length * 6.0);
}

TEST(HeadlessRender, CurveBehindTheSphereIsHiddenWhereItIsCovered) {
  const view::Camera camera = frontCamera();
  document::Document doc = sphereDocument(Vec3::Zero());
  const Vec3 from(-3, 0.1, -3);
  const Vec3 to(3, 0.1, -3);
  addCurve(doc, "c1", {from, to});
  addCurve(doc, "c2", {{-0.8, 0.5, 1.5}, {0, 0.7, 1.5}, {0.8, 0.5, 1.5}});
  const RenderStyle style;
  const Image image = renderToImage(doc, camera, style);

  const double radius = sphereRadiusPixels();
  const Vec2 centre(0.5 * kWidth, 0.5 * kHeight);
  int hidden = 0;
  int visible = 0;
  for (double t = 0.0; t <= 1.0; t += 0.02) {
    const Vec3 projected = camera.project((1 - t) * from + t * to);
    const auto [x, y] = pixelAt(projected);
    const double r = (projected.head<2>() - centre).norm();
    if (r < 0.9 * radius) {
      ++hidden;
      EXPECT_FALSE(isCurveColour(image, x, y, style.curveColor)) << "hidden at t " << t;
      EXPECT_GT(distance(image, x, y, style.curveColor), 60) << "hidden at t " << t;
    } else if (r > 1.1 * radius && x >= 0 && x < kWidth) {
      ++visible;
      EXPECT_TRUE(isCurveColour(image, x, y, style.curveColor)) << "visible at t " << t;
    }
  }
  EXPECT_GT(hidden, 10);
  EXPECT_GT(visible, 10);
  // The curve in front of the sphere covers it.
  const auto [x, y] = pixelAt(camera.project({0, 0.7, 1.5}));
  EXPECT_TRUE(isMeshShade(image, x, y + 8));
  EXPECT_TRUE(isCurveColour(image, x, y, style.curveColor));
}

// The brightness (sum of RGB) of a pixel.
int brightness(const Image& image, int x, int y) {
  const std::size_t at = 4 * (static_cast<std::size_t>(y) * image.width + x);
  return image.rgba[at] + image.rgba[at + 1] + image.rgba[at + 2];
}

// A ball of radius 0.5 resting on a 6 x 6 slab (its top at y = 0), and the camera that looks down
// at them from the front.
document::Document ballOnSlab() {
  document::Document doc;
  doc.addLayer("base").meshes.push_back(
      {"ball", "builtin:sphere",
       std::make_shared<const mesh::TriangleMesh>(mesh::sphere({0.5, Vec3(0, 0.5, 0), 64})), 0});
  doc.layers.front().meshes.push_back({"slab", "builtin:box",
                                       std::make_shared<const mesh::TriangleMesh>(
                                           mesh::box({Vec3(6, 0.2, 6), Vec3(0, -0.1, 0), 60})),
                                       0});
  return doc;
}
view::Camera ballOnSlabCamera() {
  return view::Camera::lookAt({0, 3, 4}, {0, 0.2, 0}, {0, 1, 0}, kFovDeg, kWidth, kHeight);
}

TEST(HeadlessRender, AmbientOcclusionDarkensTheFloorBesideABallNotFarFromIt) {
  // A ball resting on a slab: the floor beside the ball sees it over a good part of its
  // hemisphere (open share ~0.8 at 0.1 from the contact circle's rim), the floor far away sees
  // nothing. With ambient occlusion, only the first gets darker.
  const document::Document doc = ballOnSlab();
  const view::Camera camera = ballOnSlabCamera();
  RenderStyle flat;
  flat.ambientOcclusion = 0.0f;
  const RenderStyle shaded;  // the default strength
  ASSERT_GT(shaded.ambientOcclusion, 0.0f);
  const Image without = renderToImage(doc, camera, flat);
  const Image with = renderToImage(doc, camera, shaded);
  const std::filesystem::path dir = skein::testing::freshTestDir();
  writePng(with, dir / "ambient_occlusion.png");
  writePng(without, dir / "no_ambient_occlusion.png");

  const auto [nx, ny] = pixelAt(camera.project({0.0, 0.0, 0.62}));  // beside the ball, in front
  const auto [fx, fy] = pixelAt(camera.project({2.2, 0.0, 1.0}));   // far from it
  EXPECT_TRUE(isMeshShade(with, nx, ny));
  EXPECT_TRUE(isMeshShade(with, fx, fy));
  EXPECT_LT(brightness(with, nx, ny), 0.93 * brightness(without, nx, ny));
  EXPECT_GT(brightness(with, fx, fy), 0.97 * brightness(without, fx, fy));
}

// Occlusion in the background: the first frames draw the meshes open (as with no occlusion), a
// later one draws the scene again once it is ready, the very picture of the waited-for draw.
TEST(HeadlessRender, OcclusionInTheBackgroundShowsOnceReadyAsTheWaitedForDraw) {
  const document::Document doc = ballOnSlab();
  const view::Camera camera = ballOnSlabCamera();
  RenderStyle flat;
  flat.ambientOcclusion = 0.0f;
  HeadlessContext context(kWidth, kHeight);
  context.bind();
  Renderer waiting;
  waiting.draw(doc, camera, {});
  const Image occluded = context.read();
  context.bind();
  Renderer open;
  open.draw(doc, camera, flat);
  const Image none = context.read();
  context.bind();
  ASSERT_NE(occluded.rgba, none.rgba);

  Renderer background;
  background.setOcclusionInBackground(true);
  background.drawCached(doc, 1, camera, {});
  const Image first = context.read();
  context.bind();
  // Drawn open: the meshes as without occlusion (the shader's strength does not matter when every
  // vertex is open).
  EXPECT_EQ(first.rgba, none.rgba);
  for (int i = 0; i < 1000 && background.sceneDraws() < 2; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    background.drawCached(doc, 1, camera, {});
  }
  background.drawCached(doc, 1, camera, {});
  EXPECT_GE(background.sceneDraws(), 2U);
  EXPECT_EQ(context.read().rgba, occluded.rgba);
}

TEST(HeadlessRender, HiddenCurvePartsAreDashed) {
  // The hidden part of a curve behind the sphere alternates between tinted dashes and gaps of the
  // bare mesh; its visible parts are solid.
  const view::Camera camera = frontCamera();
  document::Document bare = sphereDocument(Vec3::Zero());
  document::Document doc = bare;
  const Vec3 from(-3, 0.1, -3);
  const Vec3 to(3, 0.1, -3);
  addCurve(doc, "c1", {from, to});
  const RenderStyle style;
  ASSERT_GT(style.hiddenCurveDash, 0.0f);
  const Image image = renderToImage(doc, camera, style);
  const Image mesh = renderToImage(bare, camera, style);
  writePng(image, skein::testing::freshTestDir() / "hidden_dashed.png");

  const double radius = sphereRadiusPixels();
  const Vec2 centre(0.5 * kWidth, 0.5 * kHeight);
  int dashes = 0;
  int gaps = 0;
  int runs = 0;
  std::optional<bool> last;
  for (double t = 0.0; t <= 1.0; t += 0.001) {
    const Vec3 projected = camera.project((1 - t) * from + t * to);
    const auto [x, y] = pixelAt(projected);
    const double r = (projected.head<2>() - centre).norm();
    if (r < 0.8 * radius) {
      const bool tinted = distance(image, x, y,
                                   {mesh.rgba[4 * (y * kWidth + x)] / 255.0f,
                                    mesh.rgba[4 * (y * kWidth + x) + 1] / 255.0f,
                                    mesh.rgba[4 * (y * kWidth + x) + 2] / 255.0f, 1.0f}) > 10;
      (tinted ? dashes : gaps) += 1;
      runs += last && *last != tinted ? 1 : 0;
      last = tinted;
    } else if (r > 1.1 * radius && x >= 0 && x < kWidth) {
      EXPECT_TRUE(isCurveColour(image, x, y, style.curveColor)) << "visible at t " << t;
    }
  }
  const int samples = dashes + gaps;
  ASSERT_GT(samples, 100);
  EXPECT_GT(dashes, samples / 4);
  EXPECT_GT(gaps, samples / 4);
  // About 0.8 * 2 radius / period dash boundaries: many, not one.
  EXPECT_GT(runs, static_cast<int>(1.6 * radius / style.hiddenCurveDash));
}

TEST(HeadlessRender, CurveThroughTheEyePlaneIsClippedNotMirrored) {
  const view::Camera camera = frontCamera();
  document::Document doc;
  doc.addLayer("base");
  const Vec3 far(-1, -0.5, -5);
  addCurve(doc, "c1", {{-1, -0.5, 10}, far});  // starts behind the eye
  const RenderStyle style;
  const Image image = renderToImage(doc, camera, style);
  const Vec3 projected = camera.project(far);
  const auto [x, y] = pixelAt(projected);
  EXPECT_TRUE(isCurveColour(image, x - 1, y + 1, style.curveColor));
  // The visible part runs from the vanishing point towards the bottom left, nothing elsewhere.
  for (int py = 0; py < kHeight; ++py) {
    for (int px = 0; px < kWidth; ++px) {
      if (px > projected.x() + 4 || py < projected.y() - 4) {
        EXPECT_TRUE(isBackground(image, px, py)) << px << ", " << py;
      }
    }
  }
}

TEST(HeadlessRender, CurveLyingOnTheMeshStaysVisible) {
  const view::Camera camera = frontCamera();
  document::Document doc = sphereDocument(Vec3::Zero());
  const mesh::TriangleMesh& sphere = *doc.layers.front().meshes.front().mesh;
  // Points on the mesh's faces under a circle of pixels, as a sketch tool would find them.
  Polyline3 points;
  const double radius = 0.75 * sphereRadiusPixels();
  for (int i = 0; i < 60; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / 60;
    const Vec2 pixel =
        Vec2(0.5 * kWidth, 0.5 * kHeight) + radius * Vec2(std::cos(angle), std::sin(angle));
    const std::optional<Vec3> hit = castRay(sphere, camera.rayThroughPixel(pixel));
    ASSERT_TRUE(hit.has_value());
    points.push_back(*hit);
  }
  addCurve(doc, "c1", points, true);
  const RenderStyle style;
  const Image image = renderToImage(doc, camera, style);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& next = points[(i + 1) % points.size()];
    for (const double t : {0.0, 0.5}) {
      const auto [x, y] = pixelAt(camera.project((1 - t) * points[i] + t * next));
      EXPECT_TRUE(isCurveColour(image, x, y, style.curveColor))
          << "point " << i << " t " << t << " at " << x << ", " << y;
    }
  }
}

TEST(HeadlessRender, PreviewIsDrawnOverEverything) {
  const view::Camera camera = frontCamera();
  const RenderStyle style;
  Overlay overlay;
  overlay.previewCurves.push_back({{-0.3, 0, -3}, {0.3, 0, -3}});  // behind the sphere
  const Image image = renderToImage(sphereDocument(Vec3::Zero()), camera, style, overlay);
  const auto [x, y] = pixelAt(camera.project({0, 0, -3}));
  EXPECT_TRUE(isCurveColour(image, x, y, style.previewColor));
}

TEST(HeadlessRender, StrokesUsePixelCoordinatesWithYDown) {
  const view::Camera camera = frontCamera();
  document::Document doc;
  doc.addLayer("base");
  const RenderStyle style;
  Overlay overlay;
  overlay.strokes2d.push_back({{40, 10}, {280, 10}});
  overlay.strokes2d.push_back({{200, 120}, {240, 160}});
  overlay.strokes2d.push_back({{300, 100}});  // a stroke just started: a dot
  const Image image = renderToImage(doc, camera, style, overlay);
  for (int x = 40; x <= 280; x += 20) {
    EXPECT_TRUE(isCurveColour(image, x, 10, style.strokeColor)) << "top row at x " << x;
    EXPECT_TRUE(isCurveColour(image, x, 9, style.strokeColor)) << "top row at x " << x;
    EXPECT_TRUE(isBackground(image, x, kHeight - 11)) << "mirrored row at x " << x;
  }
  EXPECT_TRUE(isBackground(image, 160, 14));
  for (int i = 0; i <= 40; i += 5) {
    EXPECT_TRUE(isCurveColour(image, 200 + i, 120 + i, style.strokeColor)) << "diagonal " << i;
  }
  EXPECT_TRUE(isBackground(image, 240, 120));
  EXPECT_TRUE(isCurveColour(image, 300, 100, style.strokeColor));
  EXPECT_TRUE(isBackground(image, 304, 100));
}

TEST(HeadlessRender, LoopsAreDrawnInTheLoopColourOverTheStrokes) {
  const view::Camera camera = frontCamera();
  document::Document doc;
  doc.addLayer("base");
  const RenderStyle style;
  Overlay overlay;
  overlay.strokes2d.push_back({{40, 60}, {280, 60}});
  overlay.loops2d.push_back({{160, 20}, {160, 100}, {200, 100}, {160, 20}});
  const Image image = renderToImage(doc, camera, style, overlay);
  EXPECT_TRUE(isCurveColour(image, 160, 60, style.loopColor));  // on top of the stroke
  EXPECT_TRUE(isCurveColour(image, 100, 60, style.strokeColor));
  EXPECT_TRUE(isCurveColour(image, 180, 100, style.loopColor));
  EXPECT_TRUE(isBackground(image, 172, 85));  // inside the triangle: an outline only
}

TEST(HeadlessRender, SurfaceIsTranslucent) {
  const view::Camera camera = frontCamera();
  document::Document doc;
  doc.addLayer("base");
  document::Surface surface;
  surface.id = "s1";
  surface.vertices = {{-0.5, -0.5, 0}, {0.5, -0.5, 0}, {0.5, 0.5, 0}, {-0.5, 0.5, 0}};
  surface.triangles = {{0, 1, 2}, {0, 2, 3}};
  doc.layers.front().surfaces.push_back(surface);
  const RenderStyle style;
  const Image image = renderToImage(doc, camera, style);
  const std::size_t at = 4 * (static_cast<std::size_t>(kHeight / 2) * kWidth + kWidth / 2);
  const int r = image.rgba[at];
  const int b = image.rgba[at + 2];
  EXPECT_FALSE(isBackground(image, kWidth / 2, kHeight / 2));
  EXPECT_GT(b - r, 10);  // tinted blue
  EXPECT_GT(r, 120);     // but the paper shows through
  EXPECT_TRUE(isBackground(image, 10, 10));

  RenderStyle hidden = style;
  hidden.showSurfaces = false;
  EXPECT_TRUE(isBackground(renderToImage(doc, camera, hidden), kWidth / 2, kHeight / 2));
}

TEST(HeadlessRender, FillOpacityAndGuideOpacityScaleHowMuchShowsThrough) {
  // The same quad as a fill at opacity 0.1 and 0.9 over the background: the tint of the pixel
  // grows with the opacity (alpha blending: background + alpha (colour - background)).
  const view::Camera camera = frontCamera();
  document::Document doc;
  doc.addLayer("base");
  const RenderStyle style;
  const auto tintAt = [&](float alpha, int x, int y) {
    Overlay overlay;
    TintedSurface fill;
    fill.mesh.vertices = {{-0.5, -0.5, 0}, {0.5, -0.5, 0}, {0.5, 0.5, 0}, {-0.5, 0.5, 0}};
    fill.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    fill.color = {0.1f, 0.3f, 0.9f, alpha};
    overlay.fills.push_back(fill);
    overlay.guides.push_back({{-0.9, 0.7, 0}, {0.9, 0.7, 0}});
    overlay.guideOpacity = alpha;
    const Image image = renderToImage(doc, camera, style, overlay);
    const std::size_t at = 4 * (static_cast<std::size_t>(y) * kWidth + x);
    return image.rgba[at + 2] - image.rgba[at];  // blue over red
  };
  const Vec3 guide = camera.project({0.8, 0.7, 0});
  const auto [gx, gy] = pixelAt(guide);
  const int faint = tintAt(0.1f, kWidth / 2, kHeight / 2);
  const int strong = tintAt(0.9f, kWidth / 2, kHeight / 2);
  EXPECT_GT(faint, 2);
  EXPECT_GT(strong, 4 * faint);
  EXPECT_GT(tintAt(0.9f, gx, gy), 4 * tintAt(0.1f, gx, gy));
}

TEST(HeadlessRender, RendererCachesMeshesWhileTheyAreAlive) {
  const view::Camera camera = frontCamera();
  HeadlessContext context(kWidth, kHeight);
  context.bind();
  Renderer renderer;
  document::Document doc = sphereDocument(Vec3::Zero());
  renderer.draw(doc, camera, {});
  renderer.draw(doc, camera, {});
  EXPECT_EQ(renderer.cachedMeshCount(), 1u);
  EXPECT_NEAR(foreground(context.read()).centroid.x(), 0.5 * kWidth, 1.0);

  // Replacing the mesh (the old one is freed) must show the new one.
  doc.layers.front().meshes.front().mesh =
      std::make_shared<const mesh::TriangleMesh>(mesh::sphere({1.0, {1, 0, 0}, 48}));
  renderer.draw(doc, camera, {});
  EXPECT_EQ(renderer.cachedMeshCount(), 1u);
  EXPECT_GT(foreground(context.read()).centroid.x(), 0.5 * kWidth + 40);

  doc.layers.front().meshes.clear();
  renderer.draw(doc, camera, {});
  EXPECT_EQ(renderer.cachedMeshCount(), 0u);
  EXPECT_EQ(foreground(context.read()).count, 0u);
}

// The kept scene gives the very picture a full draw gives, with an overlay that changes every
// frame (a stroke being drawn, its preview, a guide and a fill); the scene is drawn again only
// when the revision, the camera or the hidden items change.
TEST(HeadlessRender, ACachedSceneGivesTheFullDrawsPictureAndIsDrawnOnlyWhenItChanges) {
  const view::Camera camera = frontCamera();
  HeadlessContext context(kWidth, kHeight);
  context.bind();
  Renderer full;
  Renderer cached;
  document::Document doc = sphereDocument(Vec3::Zero());
  addCurve(doc, "c1", {{-1.5, -0.5, 0.0}, {0.0, 1.4, 0.0}, {1.5, -0.5, 0.0}});
  addCurve(doc, "c2", {{-1.2, 0.0, -0.8}, {1.2, 0.0, -0.8}});  // behind the sphere: dashed
  const auto overlayAt = [](int frame) {
    Overlay o;
    std::vector<Vec2> stroke;
    for (int i = 0; i <= frame; ++i) {
      stroke.emplace_back(40.0 + 12.0 * i, 150.0 - 5.0 * i);
    }
    o.strokes2d.push_back(stroke);
    o.previewCurves.push_back({{-1.0, -1.0, 0.5}, {-1.0 + 0.2 * frame, -0.8, 0.5}});
    o.guides.push_back({{-2.0, 0.3, 0.0}, {2.0, 0.3, 0.0}});
    o.fills.push_back(
        {mesh::TriangleMesh{{{-2, -2, -0.2}, {2, -2, -0.2}, {0, 2, -0.2}}, {Vec3i(0, 1, 2)}},
         {0.9f, 0.3f, 0.3f, 0.3f}});
    return o;
  };
  const auto same = [](const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.rgba == b.rgba;
  };
  for (int frame = 0; frame < 6; ++frame) {
    full.draw(doc, camera, {}, overlayAt(frame));
    const Image expected = context.read();
    context.bind();
    cached.drawCached(doc, 1, camera, {}, overlayAt(frame));
    const Image got = context.read();
    context.bind();
    EXPECT_TRUE(same(expected, got)) << "frame " << frame;
  }
  EXPECT_EQ(cached.sceneDraws(), 1U);  // six frames, one scene
  // A new revision (a curve gone), a new camera, a hidden item: each a new scene, the picture
  // still the full draw's.
  doc.layers.front().curves.pop_back();
  cached.drawCached(doc, 2, camera, {}, overlayAt(6));
  Image got = context.read();
  context.bind();
  full.draw(doc, camera, {}, overlayAt(6));
  EXPECT_TRUE(same(context.read(), got));
  context.bind();
  EXPECT_EQ(cached.sceneDraws(), 2U);
  const view::Camera moved =
      view::Camera::lookAt({1, 0, 5}, {0, 0, 0}, {0, 1, 0}, kFovDeg, kWidth, kHeight);
  cached.drawCached(doc, 2, moved, {}, overlayAt(6));
  EXPECT_EQ(cached.sceneDraws(), 3U);
  Overlay hiding = overlayAt(6);
  hiding.hiddenItems = {"c1"};
  cached.drawCached(doc, 2, moved, {}, hiding);
  got = context.read();
  context.bind();
  full.draw(doc, moved, {}, hiding);
  EXPECT_TRUE(same(context.read(), got));
  EXPECT_EQ(cached.sceneDraws(), 4U);
}

// Stand-ins: a mesh bigger than the limit is drawn in full until its decimated stand-in is ready,
// then by it (the kept scene is drawn again for it); the stand-in covers the sphere's silhouette
// to within a few per cent; with the limit off again, the full mesh.
TEST(HeadlessRender, ABigMeshIsDrawnByItsDecimatedStandInOnceItIsReady) {
  const view::Camera camera = frontCamera();
  HeadlessContext context(kWidth, kHeight);
  context.bind();
  Renderer renderer;
  const document::Document doc = sphereDocument(Vec3::Zero());  // 48 segments: 4,512 triangles
  renderer.drawCached(doc, 1, camera, {});
  const std::size_t full = foreground(context.read()).count;
  context.bind();
  renderer.setStandIns(400);
  renderer.drawCached(doc, 1, camera, {});
  for (int i = 0; i < 500 && !renderer.drawsStandIns(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(renderer.drawsStandIns());
  const std::size_t drawsBefore = renderer.sceneDraws();
  renderer.drawCached(doc, 1, camera, {});
  EXPECT_EQ(renderer.sceneDraws(), drawsBefore + 1);  // drawn again, with the stand-in
  const Image standIn = context.read();
  context.bind();
  const std::size_t coarse = foreground(standIn).count;
  EXPECT_NEAR(static_cast<double>(coarse), static_cast<double>(full), 0.05 * full);
  EXPECT_LT(coarse, full);  // a decimated convex mesh lies inside the sphere
  renderer.setStandIns(0);
  renderer.drawCached(doc, 1, camera, {});
  EXPECT_EQ(foreground(context.read()).count, full);
}

// The kept scene is what drawKept shows (the scene of the last drawCached, without its overlay),
// with the strokes given over it; before any, the background. A headless context has no window
// to copy: keepWindowPicture refuses and keeps nothing, and it leaves no error behind (drawKept's
// copy of the kept scene, which checks for errors, still works).
TEST(HeadlessRender, TheKeptSceneIsDrawnBackWithTheStrokesOverIt) {
  const view::Camera camera = frontCamera();
  HeadlessContext context(kWidth, kHeight);
  context.bind();
  Renderer renderer;
  EXPECT_FALSE(renderer.keepWindowPicture(kWidth, kHeight));
  context.bind();
  EXPECT_FALSE(renderer.drawKept({}, {}, kWidth, kHeight));  // nothing kept yet: background
  EXPECT_EQ(foreground(context.read()).count, 0U);
  context.bind();
  const document::Document doc = sphereDocument(Vec3::Zero());
  renderer.drawCached(doc, 1, camera, {});
  const Image drawn = context.read();
  context.bind();
  Overlay stroke;
  stroke.strokes2d.push_back({{20, 180}, {300, 180}});
  renderer.drawCached(doc, 1, camera, {}, stroke);  // the kept scene stays the scene alone
  renderer.draw(document::Document{}, camera, {});  // something else in between
  EXPECT_FALSE(renderer.keepWindowPicture(kWidth, kHeight));
  context.bind();
  ASSERT_TRUE(renderer.drawKept({}, {}, kWidth, kHeight));
  const Image back = context.read();
  context.bind();
  EXPECT_EQ(back.rgba, drawn.rgba);
  ASSERT_TRUE(renderer.drawKept({{{20, 20}, {120, 20}}}, {}, kWidth, kHeight));
  const Image stroked = context.read();
  EXPECT_TRUE(isCurveColour(stroked, 70, 20, RenderStyle{}.strokeColor));
  EXPECT_TRUE(isMeshShade(stroked, kWidth / 2, kHeight / 2));
}

TEST(HeadlessRender, ContextsCanLiveSideBySide) {
  const view::Camera camera = frontCamera();
  const document::Document doc = sphereDocument(Vec3::Zero());
  HeadlessContext first(kWidth, kHeight);
  EXPECT_TRUE(first.samples() == 4 || first.samples() == 0);
  {
    const Image image = renderToImage(doc, camera);  // a second context, created and destroyed
    EXPECT_TRUE(isMeshShade(image, kWidth / 2, kHeight / 2));
  }
  first.bind();
  Renderer renderer;
  renderer.draw(doc, camera, {});
  EXPECT_TRUE(isMeshShade(first.read(), kWidth / 2, kHeight / 2));
}

TEST(HeadlessRender, ErrorsAreExceptions) {
  EXPECT_THROW(HeadlessContext(0, 10), Error);
  EXPECT_THROW(HeadlessContext(10, -1), Error);
  EXPECT_THROW(Renderer(), Error);  // no context is current
}

TEST(HeadlessRender, WritePngWritesAPngFile) {
  const view::Camera camera = frontCamera();
  document::Document doc = sphereDocument(Vec3::Zero());
  const mesh::TriangleMesh& sphere = *doc.layers.front().meshes.front().mesh;
  Polyline3 ring;
  for (int i = 0; i < 80; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / 80;
    const Vec2 pixel =
        Vec2(0.5 * kWidth + 35 * std::cos(angle), 0.5 * kHeight + 22 * std::sin(angle) - 10);
    if (const std::optional<Vec3> hit = castRay(sphere, camera.rayThroughPixel(pixel))) {
      ring.push_back(*hit);
    }
  }
  addCurve(doc, "c1", ring, true);
  addCurve(doc, "c2",
           {{-2.2, -0.9, -1}, {-1, 0.2, -1}, {0, -0.1, -2}, {1.2, 0.5, -1.5}, {2.4, -0.3, -1}});
  Overlay overlay;
  overlay.strokes2d.push_back({{30, 180}, {60, 170}, {90, 176}, {120, 165}});
  const Image image = renderToImage(doc, camera, {}, overlay);

  const std::filesystem::path path = skein::testing::freshTestDir() / "render_sample.png";
  writePng(image, path);
  std::ifstream file(path, std::ios::binary);
  char signature[8] = {};
  file.read(signature, sizeof signature);
  ASSERT_TRUE(file);
  EXPECT_EQ(std::string(signature, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::cout << "sample picture: " << path.string() << "\n";

  const auto written = std::filesystem::file_size(path);
  EXPECT_THROW(writePng(Image{2, 2, {}}, path), Error);
  EXPECT_THROW(writePng(image, path / "no" / "such" / "dir.png"), Error);
  // A full disk is a failure with the reason, not a truncated PNG reported as written; the old
  // picture stays.
  try {
    writePng(image, "/dev/full");
    FAIL() << "writing to /dev/full succeeded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
  }
  EXPECT_EQ(std::filesystem::file_size(path), written) << "a failed write replaced the picture";
}

}  // namespace
}  // namespace skein::render
