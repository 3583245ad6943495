#pragma once
// A document built in code for the exporter tests, with known geometry: a sphere scene mesh on
// "base"; on "shell" a structured quarter-cylinder patch (radius 2 about the y axis, angle 0..90
// degrees, height 0..1.5) bounded by four curves, a curve carrying an exact cubic B-spline, a
// closed circle, an unstructured square surface, and a box volume with 2 x 2 x 2 hexahedra.

#include "skein/document/document.h"
#include "skein/geometry/bspline.h"
#include "skein/mesh/primitives.h"
#include "skein/tools/ink/wet_curve.h"

#include <cmath>
#include <numbers>

namespace skein::testing {

inline constexpr double kCylinderRadius = 2.0;
inline constexpr double kCylinderHeight = 1.5;
inline constexpr std::uint32_t kPatchRows = 7;      // along the height (y)
inline constexpr std::uint32_t kPatchColumns = 13;  // around the axis

// The quarter cylinder at parameters (s, t) in [0, 1]^2: angle t * 90 degrees, height s * 1.5.
inline Vec3 cylinderPoint(double s, double t) {
  const double angle = t * std::numbers::pi / 2;
  return {kCylinderRadius * std::cos(angle), s * kCylinderHeight,
          kCylinderRadius * std::sin(angle)};
}

// The VTK_HEXAHEDRON cells of an n x n x n block of unit cubes from the origin, and its vertices.
inline document::HexMesh hexBlock(int n) {
  document::HexMesh hex;
  const auto index = [n](int i, int j, int k) {
    return static_cast<std::uint32_t>((k * (n + 1) + j) * (n + 1) + i);
  };
  for (int k = 0; k <= n; ++k) {
    for (int j = 0; j <= n; ++j) {
      for (int i = 0; i <= n; ++i) {
        hex.vertices.emplace_back(i, j, k);
      }
    }
  }
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        // Bottom face (z = k) counter-clockwise seen from +z, then the top face above it.
        hex.cells.push_back({index(i, j, k), index(i + 1, j, k), index(i + 1, j + 1, k),
                             index(i, j + 1, k), index(i, j, k + 1), index(i + 1, j, k + 1),
                             index(i + 1, j + 1, k + 1), index(i, j + 1, k + 1)});
      }
    }
  }
  return hex;
}

inline document::Curve polylineCurve(document::Document& doc, Polyline3 points,
                                     bool closed = false) {
  document::Curve c;
  c.id = doc.allocateId(document::ItemKind::Curve);
  c.points = std::move(points);
  c.closed = closed;
  c.tool = "test";
  return c;
}

// The exact cubic B-spline the document's fifth curve carries.
inline geometry::BSpline3 exportTestSpline() {
  return geometry::clampedUniformBSpline<3>(3, {Vec3(0, 0, 3), Vec3(1, 1, 3), Vec3(2, -1, 3.5),
                                                Vec3(3, 0.5, 3), Vec3(4, 0, 3.25), Vec3(5, 1, 3)});
}

inline document::Document exportTestDocument() {
  document::Document doc;
  doc.addLayer("base");
  auto sphere = std::make_shared<const mesh::TriangleMesh>(mesh::sphere({1.0, Vec3(0, 0, -4), 16}));
  doc.layer("base").meshes.push_back(
      {doc.allocateId(document::ItemKind::Mesh), "builtin:sphere", sphere, 0});
  document::Layer& shell = doc.addLayer("shell layer");

  // The patch's four boundary curves, sampled from the cylinder.
  const int n = 20;
  std::array<Polyline3, 4> sides;
  for (int k = 0; k <= n; ++k) {
    const double a = static_cast<double>(k) / n;
    sides[0].push_back(cylinderPoint(0, a));
    sides[1].push_back(cylinderPoint(a, 1));
    sides[2].push_back(cylinderPoint(1, 1 - a));
    sides[3].push_back(cylinderPoint(1 - a, 0));
  }
  document::Surface patch;
  for (Polyline3& side : sides) {
    shell.curves.push_back(polylineCurve(doc, side));
    patch.boundary.push_back(shell.curves.back().id);
  }
  document::Curve spline = polylineCurve(doc, {});
  for (const Vec3& p : exportTestSpline().sample(60)) {
    spline.points.push_back(p);
  }
  spline.data.set(
      tools::ink::kSplineKey,
      document::makeData(tools::ink::kSplineKey, tools::ink::WorldSpline{exportTestSpline()}));
  shell.curves.push_back(spline);
  Polyline3 circle;
  for (int k = 0; k < 16; ++k) {
    const double angle = 2 * std::numbers::pi * k / 16;
    circle.emplace_back(std::cos(angle), 3.0, std::sin(angle));
  }
  shell.curves.push_back(polylineCurve(doc, circle, true));

  patch.id = doc.allocateId(document::ItemKind::Surface);
  patch.grid = {kPatchRows, kPatchColumns};
  patch.type = "coons";
  for (std::uint32_t i = 0; i < kPatchRows; ++i) {
    for (std::uint32_t j = 0; j < kPatchColumns; ++j) {
      patch.vertices.push_back(cylinderPoint(static_cast<double>(i) / (kPatchRows - 1),
                                             static_cast<double>(j) / (kPatchColumns - 1)));
    }
  }
  for (int i = 0; i + 1 < static_cast<int>(kPatchRows); ++i) {
    for (int j = 0; j + 1 < static_cast<int>(kPatchColumns); ++j) {
      const int c = static_cast<int>(kPatchColumns);
      const int v = i * c + j;
      patch.triangles.emplace_back(v, v + 1, v + c + 1);
      patch.triangles.emplace_back(v, v + c + 1, v + c);
    }
  }
  shell.surfaces.push_back(patch);

  document::Surface square;
  square.id = doc.allocateId(document::ItemKind::Surface);
  const mesh::TriangleMesh plane = mesh::plane({1.0, Vec3(0, -2, 0), Vec3::UnitY(), 1});
  square.vertices = plane.vertices;
  square.triangles = plane.triangles;
  shell.surfaces.push_back(square);

  document::Volume box;
  box.id = doc.allocateId(document::ItemKind::Volume);
  const mesh::TriangleMesh boxMesh = mesh::box({Vec3(2, 2, 2), Vec3(1, 1, 1), 1});
  box.vertices = boxMesh.vertices;
  box.triangles = boxMesh.triangles;
  box.closed = true;
  box.surfaces = {patch.id};
  box.hex = hexBlock(2);
  shell.volumes.push_back(box);
  doc.validate();
  return doc;
}

}  // namespace skein::testing
