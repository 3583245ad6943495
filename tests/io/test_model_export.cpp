// Every exporter's output read back by an independent reader: assimp for OBJ, PLY and GLB,
// OpenCASCADE's STEP and IGES readers, and a small VTU parser written here.
#include "skein/io/model_export.h"

#include "skein/error.h"
#include "skein/io/atomic_file.h"
#include "skein/io/cad_export.h"
#include "skein/io/glb_export.h"
#include "skein/io/ply_export.h"
#include "skein/io/vtu_export.h"

#include "export_test_document.h"
#include "support/test_output.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <BRepGProp.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <GeomAPI_ProjectPointOnCurve.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_Plane.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESData_IGESEntity.hxx>
#include <IGESData_IGESModel.hxx>
#include <STEPControl_Reader.hxx>
#include <StepData_StepModel.hxx>
#include <StepGeom_BSplineCurve.hxx>
#include <StepGeom_BSplineSurface.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <assimp/Importer.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

namespace skein::io {
namespace {

namespace fs = std::filesystem;
using skein::testing::exportTestDocument;

// What the test document holds, counted from its items.
struct Expected {
  std::size_t triangles = 0;
  std::size_t vertices = 0;  // of every item
  std::size_t segments = 0;  // curve segments (a closed curve's closing one too)
  std::size_t items = 0;
  std::size_t curves = 0;
};

Expected expected(const document::Document& doc) {
  Expected e;
  for (const document::Layer& layer : doc.layers) {
    for (const document::SceneMesh& m : layer.meshes) {
      e.triangles += m.mesh->triangles.size();
      e.vertices += m.mesh->vertices.size();
    }
    for (const document::Surface& s : layer.surfaces) {
      e.triangles += s.triangles.size();
      e.vertices += s.vertices.size();
    }
    for (const document::Volume& v : layer.volumes) {
      e.triangles += v.triangles.size();
      e.vertices += v.vertices.size();
    }
    for (const document::Curve& c : layer.curves) {
      e.vertices += c.points.size();
      e.segments += c.points.size() - (c.closed ? 0 : 1);
    }
    e.curves += layer.curves.size();
    e.items +=
        layer.meshes.size() + layer.surfaces.size() + layer.volumes.size() + layer.curves.size();
  }
  return e;
}

struct SceneCounts {
  std::size_t meshes = 0;
  std::size_t triangles = 0;  // faces of 3 indices
  std::size_t lines = 0;      // faces of 2 indices
  std::size_t vertices = 0;
};

SceneCounts counts(const aiScene& scene) {
  SceneCounts c;
  c.meshes = scene.mNumMeshes;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    c.vertices += mesh.mNumVertices;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      c.triangles += mesh.mFaces[f].mNumIndices == 3 ? 1 : 0;
      c.lines += mesh.mFaces[f].mNumIndices == 2 ? 1 : 0;
    }
  }
  return c;
}

fs::path exported(const document::Document& doc, const std::string& name) {
  const fs::path path = skein::testing::freshTestDir(name) / name;
  exportModel(doc, path);
  return path;
}

TEST(ModelExport, TheFormatComesFromTheExtension) {
  EXPECT_EQ(exportFormatOf("a/b.obj"), ExportFormat::Obj);
  EXPECT_EQ(exportFormatOf("x.PLY"), ExportFormat::Ply);
  EXPECT_EQ(exportFormatOf("x.glb"), ExportFormat::Glb);
  EXPECT_EQ(exportFormatOf("x.step"), ExportFormat::Step);
  EXPECT_EQ(exportFormatOf("x.Stp"), ExportFormat::Step);
  EXPECT_EQ(exportFormatOf("x.iges"), ExportFormat::Iges);
  EXPECT_EQ(exportFormatOf("x.igs"), ExportFormat::Iges);
  EXPECT_EQ(exportFormatOf("x.vtu"), ExportFormat::Vtu);
  EXPECT_EQ(parseExportFormat("STEP"), ExportFormat::Step);
  EXPECT_FALSE(parseExportFormat("pdf"));
  try {
    exportFormatOf("model.fbx");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "model.fbx: expected an export file extension (.obj .ply .glb .step .stp .iges "
                 ".igs .vtu), found \".fbx\"");
  }
  EXPECT_THROW(exportFormatOf("model"), InputError);
  // A bad extension writes nothing.
  const fs::path dir = skein::testing::freshTestDir();
  EXPECT_THROW(exportModel(exportTestDocument(), dir / "m.gltf"), InputError);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(ModelExport, ObjReadsBackWithEveryTriangleAndCurveSegment) {
  const document::Document doc = exportTestDocument();
  const Expected e = expected(doc);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(exported(doc, "m.obj").string(), 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  const SceneCounts c = counts(*scene);
  EXPECT_EQ(c.triangles, e.triangles);
  EXPECT_EQ(c.lines, e.segments);
}

TEST(ModelExport, PlyReadsBackWithEveryVertexAndTriangle) {
  const document::Document doc = exportTestDocument();
  const Expected e = expected(doc);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(exported(doc, "m.ply").string(), 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  const SceneCounts c = counts(*scene);
  EXPECT_EQ(c.triangles, e.triangles);
  EXPECT_EQ(c.vertices, e.vertices);  // curve vertices too, unreferenced by faces
  // assimp ignores `edge` elements: the header declares the curves' segments.
  const std::string text = plyText(doc);
  EXPECT_NE(text.find("\nelement edge " + std::to_string(e.segments) + "\n"), std::string::npos);
  EXPECT_NE(text.find("\ncomment item c6 curve vertices "), std::string::npos);
  EXPECT_NE(text.find(" layer shell layer\n"), std::string::npos);
}

TEST(ModelExport, GlbReadsBackWithLayersAsNodesAndItemsAsTheirChildren) {
  const document::Document doc = exportTestDocument();
  const Expected e = expected(doc);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(exported(doc, "m.glb").string(), 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  const SceneCounts c = counts(*scene);
  EXPECT_EQ(c.triangles, e.triangles);
  EXPECT_EQ(c.lines, e.segments);
  EXPECT_EQ(c.meshes, e.items);
  // The layers are the root's children, in order, and the items theirs, each with its mesh.
  ASSERT_EQ(scene->mRootNode->mNumChildren, doc.layers.size());
  for (std::size_t l = 0; l < doc.layers.size(); ++l) {
    const document::Layer& layer = doc.layers[l];
    const aiNode& node = *scene->mRootNode->mChildren[l];
    EXPECT_EQ(std::string(node.mName.C_Str()), layer.name);
    std::vector<std::string> ids;
    for (const auto& m : layer.meshes) {
      ids.push_back(m.id);
    }
    for (const auto& s : layer.surfaces) {
      ids.push_back(s.id);
    }
    for (const auto& v : layer.volumes) {
      ids.push_back(v.id);
    }
    for (const auto& curve : layer.curves) {
      ids.push_back(curve.id);
    }
    ASSERT_EQ(node.mNumChildren, ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) {
      EXPECT_EQ(std::string(node.mChildren[i]->mName.C_Str()), ids[i]);
      EXPECT_EQ(node.mChildren[i]->mNumMeshes, 1U);
    }
  }
}

std::uint32_t le32(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (int b = 3; b >= 0; --b) {
    v = (v << 8) | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(b)]);
  }
  return v;
}

TEST(ModelExport, GlbFollowsTheBinaryLayoutOfTheSpec) {
  const document::Document doc = exportTestDocument();
  const std::string glb = glbBytes(doc);
  ASSERT_GE(glb.size(), 28U);
  EXPECT_EQ(glb.substr(0, 4), "glTF");
  EXPECT_EQ(le32(glb, 4), 2U);
  EXPECT_EQ(le32(glb, 8), glb.size());
  const std::uint32_t jsonLength = le32(glb, 12);
  EXPECT_EQ(glb.substr(16, 4), "JSON");
  EXPECT_EQ(jsonLength % 4, 0U);
  const std::size_t binAt = 20 + jsonLength;
  ASSERT_LE(binAt + 8, glb.size());
  const std::uint32_t binLength = le32(glb, binAt);
  EXPECT_EQ(binLength % 4, 0U);
  EXPECT_EQ(glb.substr(binAt + 4, 4), std::string("BIN\0", 4));
  EXPECT_EQ(binAt + 8 + binLength, glb.size());
  const auto json = nlohmann::json::parse(glb.substr(20, jsonLength));
  EXPECT_EQ(json["asset"]["version"], "2.0");
  EXPECT_LE(json["buffers"][0]["byteLength"].get<std::size_t>(), binLength);
  // Every POSITION accessor has min and max, and the sphere's (the first) bounds its vertices.
  const auto& first = json["accessors"][0];
  EXPECT_EQ(first["type"], "VEC3");
  EXPECT_NEAR(first["min"][2].get<double>(), -5.0, 1e-6);
  EXPECT_NEAR(first["max"][2].get<double>(), -3.0, 1e-6);
  for (const auto& view : json["bufferViews"]) {
    EXPECT_EQ(view["byteOffset"].get<std::size_t>() % 4, 0U);
  }
  // A closed curve is a line strip back to its first vertex: 17 indices for the 16-gon.
  const auto& meshes = json["meshes"];
  const auto circle =
      std::find_if(meshes.begin(), meshes.end(), [](const auto& m) { return m["name"] == "c6"; });
  ASSERT_NE(circle, meshes.end());
  EXPECT_EQ((*circle)["primitives"][0]["mode"], 3);
  EXPECT_EQ(json["accessors"][(*circle)["primitives"][0]["indices"].get<std::size_t>()]["count"],
            17);
  // An empty document is a valid file with a JSON chunk only.
  const std::string empty = glbBytes(document::Document{});
  EXPECT_EQ(le32(empty, 8), empty.size());
  EXPECT_EQ(20 + le32(empty, 12), empty.size());
}

// The quarter cylinder's B-spline surface read back: every grid node on it, and every point of it
// on the cylinder (radius 2 about the y axis) within `tolerance`, inside the patch's angle and
// height.
void expectOnTheCylinder(const Handle(Geom_Surface) & surface, const document::Surface& patch,
                         double tolerance) {
  for (const Vec3& node : patch.vertices) {
    GeomAPI_ProjectPointOnSurf projection(gp_Pnt(node.x(), node.y(), node.z()), surface);
    ASSERT_GT(projection.NbPoints(), 0);
    EXPECT_LT(projection.LowerDistance(), 1e-6) << node.transpose();
  }
  double u0 = 0;
  double u1 = 0;
  double v0 = 0;
  double v1 = 0;
  surface->Bounds(u0, u1, v0, v1);
  double worst = 0;
  for (int i = 0; i <= 40; ++i) {
    for (int j = 0; j <= 40; ++j) {
      const gp_Pnt p = surface->Value(u0 + (u1 - u0) * i / 40, v0 + (v1 - v0) * j / 40);
      worst = std::max(worst, std::abs(std::hypot(p.X(), p.Z()) - skein::testing::kCylinderRadius));
      EXPECT_GE(p.Y(), -1e-6);
      EXPECT_LE(p.Y(), skein::testing::kCylinderHeight + 1e-6);
      EXPECT_GE(p.X(), -1e-4);
      EXPECT_GE(p.Z(), -1e-4);
    }
  }
  EXPECT_LT(worst, tolerance);
}

// Counts of the shapes OpenCASCADE read: edges that bound no face with their B-spline curves,
// faces with B-spline and planar surfaces, and solids.
struct ShapeCounts {
  std::size_t freeBSplineEdges = 0;
  std::size_t freeEdges = 0;
  std::size_t bsplineFaces = 0;
  std::size_t planarFaces = 0;
  std::size_t solids = 0;
  Handle(Geom_Surface) bsplineSurface;
};

ShapeCounts shapeCounts(const TopoDS_Shape& shape) {
  ShapeCounts c;
  for (TopExp_Explorer e(shape, TopAbs_EDGE, TopAbs_FACE); e.More(); e.Next()) {
    ++c.freeEdges;
    double first = 0;
    double last = 0;
    const Handle(Geom_Curve) curve = BRep_Tool::Curve(TopoDS::Edge(e.Current()), first, last);
    if (!curve.IsNull() && curve->IsKind(STANDARD_TYPE(Geom_BSplineCurve))) {
      ++c.freeBSplineEdges;
    }
  }
  for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next()) {
    Handle(Geom_Surface) surface = BRep_Tool::Surface(TopoDS::Face(e.Current()));
    if (surface->IsKind(STANDARD_TYPE(Geom_RectangularTrimmedSurface))) {
      surface = Handle(Geom_RectangularTrimmedSurface)::DownCast(surface)->BasisSurface();
    }
    if (surface->IsKind(STANDARD_TYPE(Geom_BSplineSurface))) {
      ++c.bsplineFaces;
      c.bsplineSurface = surface;
    } else if (surface->IsKind(STANDARD_TYPE(Geom_Plane))) {
      ++c.planarFaces;
    }
  }
  for (TopExp_Explorer e(shape, TopAbs_SOLID); e.More(); e.Next()) {
    ++c.solids;
  }
  return c;
}

// The exact spline curve, found among the free edges: its end points and a middle point.
void expectTheExactSpline(const TopoDS_Shape& shape) {
  const geometry::BSpline3 spline = skein::testing::exportTestSpline();
  std::size_t found = 0;
  for (TopExp_Explorer e(shape, TopAbs_EDGE, TopAbs_FACE); e.More(); e.Next()) {
    double first = 0;
    double last = 0;
    const Handle(Geom_Curve) curve = BRep_Tool::Curve(TopoDS::Edge(e.Current()), first, last);
    const gp_Pnt a = curve->Value(first);
    if (a.Distance(gp_Pnt(0, 0, 3)) > 1e-9) {
      continue;
    }
    ++found;
    for (int k = 0; k <= 10; ++k) {
      const Vec3 p = spline.evaluate(spline.startParameter() +
                                     (spline.endParameter() - spline.startParameter()) * k / 10);
      GeomAPI_ProjectPointOnCurve projection(gp_Pnt(p.x(), p.y(), p.z()), curve);
      ASSERT_GT(projection.NbPoints(), 0);
      EXPECT_LT(projection.LowerDistance(), 1e-9);
    }
  }
  EXPECT_EQ(found, 1U);
}

TEST(ModelExport, StepReadsBackAsBSplineCurvesAndSurfacesAndAFacetedSolid) {
  const document::Document doc = exportTestDocument();
  const fs::path path = exported(doc, "m.step");
  STEPControl_Reader reader;
  ASSERT_EQ(reader.ReadFile(path.c_str()), IFSelect_RetDone);
  // The file's entities: one B-spline surface (the patch), and B-spline curves for the six
  // curves (and the patch's boundary edges).
  std::size_t surfaces = 0;
  std::size_t curves = 0;
  const Handle(StepData_StepModel) model = reader.StepModel();
  for (Standard_Integer i = 1; i <= model->NbEntities(); ++i) {
    const Handle(Standard_Transient) entity = model->Value(i);
    surfaces += entity->IsKind(STANDARD_TYPE(StepGeom_BSplineSurface)) ? 1 : 0;
    curves += entity->IsKind(STANDARD_TYPE(StepGeom_BSplineCurve)) ? 1 : 0;
  }
  EXPECT_EQ(surfaces, 1U);
  EXPECT_GE(curves, 6U);
  ASSERT_GT(reader.TransferRoots(), 0);
  const ShapeCounts c = shapeCounts(reader.OneShape());
  EXPECT_EQ(c.freeEdges, 6U);
  EXPECT_EQ(c.freeBSplineEdges, 6U);
  EXPECT_EQ(c.bsplineFaces, 1U);
  EXPECT_EQ(c.planarFaces, 2U + 12U);  // the square's two triangles, the box's twelve
  EXPECT_EQ(c.solids, 1U);
  ASSERT_FALSE(c.bsplineSurface.IsNull());
  expectOnTheCylinder(c.bsplineSurface, doc.layers[1].surfaces[0], 1e-4);
  expectTheExactSpline(reader.OneShape());
  // No wall-clock time in the header: the same document gives the same bytes.
  const std::string text = stepBytes(doc);
  EXPECT_NE(text.find("'2000-01-01T00:00:00'"), std::string::npos);
  EXPECT_EQ(text, stepBytes(doc));
}

TEST(ModelExport, StepCurvesWithoutASplineAreFittedWithinTheTolerance) {
  const document::Document doc = exportTestDocument();
  const fs::path path = exported(doc, "m.step");
  STEPControl_Reader reader;
  ASSERT_EQ(reader.ReadFile(path.c_str()), IFSelect_RetDone);
  ASSERT_GT(reader.TransferRoots(), 0);
  std::vector<Handle(Geom_Curve)> curves;
  for (TopExp_Explorer e(reader.OneShape(), TopAbs_EDGE, TopAbs_FACE); e.More(); e.Next()) {
    double first = 0;
    double last = 0;
    curves.push_back(BRep_Tool::Curve(TopoDS::Edge(e.Current()), first, last));
  }
  const double tolerance = CadOptions{}.curveTolerance;
  // Every polyline curve (the patch's sides, the closed 16-gon): each of its points lies within
  // the tolerance of one exported curve, and the 16-gon's curve is closed.
  for (const document::Curve& c : doc.layers[1].curves) {
    if (c.data.find(tools::ink::kSplineKey) != nullptr) {
      continue;
    }
    SCOPED_TRACE(c.id);
    double best = std::numeric_limits<double>::max();
    Handle(Geom_Curve) match;
    for (const Handle(Geom_Curve) & curve : curves) {
      double worst = 0;
      for (const Vec3& p : c.points) {
        GeomAPI_ProjectPointOnCurve projection(gp_Pnt(p.x(), p.y(), p.z()), curve);
        worst = std::max(worst, projection.NbPoints() > 0 ? projection.LowerDistance() : 1e9);
      }
      if (worst < best) {
        best = worst;
        match = curve;
      }
    }
    EXPECT_LT(best, tolerance * 1.01);
    if (c.closed) {
      EXPECT_LT(
          match->Value(match->FirstParameter()).Distance(match->Value(match->LastParameter())),
          1e-9);
    }
  }
}

TEST(ModelExport, ATriangularPatchWithACollapsedSideIsOneBSplineFace) {
  // A 3-sided Coons-like grid: row 0 collapses to the apex, as a 3-sided patch's grid does. The
  // surface is the cone z = 1 - r over the unit quarter disc, rows along the radius.
  document::Document doc;
  doc.addLayer("base");
  document::Surface s;
  s.id = doc.allocateId(document::ItemKind::Surface);
  const std::uint32_t rows = 9;
  const std::uint32_t columns = 9;
  s.grid = {rows, columns};
  for (std::uint32_t i = 0; i < rows; ++i) {
    for (std::uint32_t j = 0; j < columns; ++j) {
      const double r = static_cast<double>(i) / (rows - 1);
      const double a = std::numbers::pi / 2 * j / (columns - 1);
      s.vertices.emplace_back(r * std::cos(a), r * std::sin(a), 1 - r);
    }
  }
  for (int i = 0; i + 1 < static_cast<int>(rows); ++i) {
    for (int j = 0; j + 1 < static_cast<int>(columns); ++j) {
      const int v = i * static_cast<int>(columns) + j;
      s.triangles.emplace_back(v, v + 1, v + static_cast<int>(columns) + 1);
    }
  }
  doc.layer("base").surfaces.push_back(s);
  doc.validate();
  CadContents contents;
  const std::string text = stepBytes(doc, {}, &contents);
  EXPECT_EQ(contents.bsplineSurfaces, 1U);
  const fs::path path = skein::testing::freshTestDir() / "cone.step";
  writeFileAtomically(path, text);
  STEPControl_Reader reader;
  ASSERT_EQ(reader.ReadFile(path.c_str()), IFSelect_RetDone);
  ASSERT_GT(reader.TransferRoots(), 0);
  const ShapeCounts c = shapeCounts(reader.OneShape());
  ASSERT_EQ(c.bsplineFaces, 1U);
  for (const Vec3& node : s.vertices) {
    GeomAPI_ProjectPointOnSurf projection(gp_Pnt(node.x(), node.y(), node.z()), c.bsplineSurface);
    ASSERT_GT(projection.NbPoints(), 0);
    EXPECT_LT(projection.LowerDistance(), 1e-6) << node.transpose();
  }
}

// A document with one closed volume whose hexahedra are a structured block over its patch, laid
// out as tools/solid's swept volumes are: vertex (level, i, j) at level * rows * columns + i *
// columns + j, levels 0..4 from `point(0, s, t)` to `point(1, s, t)`.
template <typename Point>
document::Document blockDocument(std::uint32_t rows, std::uint32_t columns, Point point) {
  document::Document doc;
  doc.addLayer("base");
  document::Surface top;
  top.id = doc.allocateId(document::ItemKind::Surface);
  top.grid = {rows, columns};
  const std::uint32_t levels = 5;
  document::Volume v;
  v.id = doc.allocateId(document::ItemKind::Volume);
  v.surfaces = {top.id};
  v.closed = true;
  for (std::uint32_t l = 0; l < levels; ++l) {
    for (std::uint32_t i = 0; i < rows; ++i) {
      for (std::uint32_t j = 0; j < columns; ++j) {
        const Vec3 p =
            point(static_cast<double>(l) / (levels - 1), static_cast<double>(i) / (rows - 1),
                  static_cast<double>(j) / (columns - 1));
        v.hex.vertices.push_back(p);
        if (l + 1 == levels) {
          top.vertices.push_back(p);
        }
      }
    }
  }
  const auto index = [&](std::uint32_t l, std::uint32_t i, std::uint32_t j) {
    return (l * rows + i) * columns + j;
  };
  for (std::uint32_t l = 0; l + 1 < levels; ++l) {
    for (std::uint32_t i = 0; i + 1 < rows; ++i) {
      for (std::uint32_t j = 0; j + 1 < columns; ++j) {
        v.hex.cells.push_back({index(l, i, j), index(l, i, j + 1), index(l, i + 1, j + 1),
                               index(l, i + 1, j), index(l + 1, i, j), index(l + 1, i, j + 1),
                               index(l + 1, i + 1, j + 1), index(l + 1, i + 1, j)});
      }
    }
  }
  doc.layer("base").surfaces.push_back(top);
  doc.layer("base").volumes.push_back(v);
  doc.validate();
  return doc;
}

// The solids of a STEP export, read back.
std::vector<TopoDS_Shape> stepSolids(const document::Document& doc, const std::string& name) {
  const fs::path path = skein::testing::freshTestDir(name) / name;
  writeFileAtomically(path, stepBytes(doc));
  STEPControl_Reader reader;
  EXPECT_EQ(reader.ReadFile(path.c_str()), IFSelect_RetDone);
  EXPECT_GT(reader.TransferRoots(), 0);
  std::vector<TopoDS_Shape> solids;
  for (TopExp_Explorer e(reader.OneShape(), TopAbs_SOLID); e.More(); e.Next()) {
    solids.push_back(e.Current());
  }
  return solids;
}

TEST(ModelExport, AVolumeWithAStructuredHexBlockIsASolidOfBSplineFaces) {
  // The quarter-cylinder shell between radius 1.5 (level 0) and 2 (the patch), height 1.5.
  const document::Document doc = blockDocument(7, 13, [](double level, double s, double t) {
    const double r = 1.5 + 0.5 * level;
    const double a = t * std::numbers::pi / 2;
    return Vec3(r * std::cos(a), 1.5 * s, r * std::sin(a));
  });
  CadContents contents;
  stepBytes(doc, {}, &contents);
  EXPECT_EQ(contents.bsplineSolids, 1U);
  EXPECT_EQ(contents.bsplineSolidFaces, 6U);
  EXPECT_EQ(contents.triangleFaces, 0U);
  const std::vector<TopoDS_Shape> solids = stepSolids(doc, "slab.step");
  ASSERT_EQ(solids.size(), 1U);
  const ShapeCounts c = shapeCounts(solids[0]);
  EXPECT_EQ(c.bsplineFaces, 6U);
  // Its volume against the analytic quarter annulus times the height (positive: outward faces).
  GProp_GProps props;
  BRepGProp::VolumeProperties(solids[0], props);
  const double analytic = std::numbers::pi / 4 * (2.0 * 2.0 - 1.5 * 1.5) * 1.5;
  EXPECT_NEAR(props.Mass(), analytic, 1e-4 * analytic);
}

TEST(ModelExport, ABlockWithASideCollapsedToALineLeavesThatSideOut) {
  // Over the cone z = 1 - r on the quarter unit disc, row 0 at the apex (as a 3-sided patch's
  // collapsed side), lifted by 0 .. 0.3: the volume is the quarter disc's area times 0.3.
  const document::Document doc = blockDocument(9, 9, [](double level, double s, double t) {
    const double a = std::numbers::pi / 2 * t;
    return Vec3(s * std::cos(a), s * std::sin(a), 1 - s + 0.3 * level);
  });
  CadContents contents;
  stepBytes(doc, {}, &contents);
  EXPECT_EQ(contents.bsplineSolids, 1U);
  EXPECT_EQ(contents.bsplineSolidFaces, 5U);  // the apex side is a line
  const std::vector<TopoDS_Shape> solids = stepSolids(doc, "cone.step");
  ASSERT_EQ(solids.size(), 1U);
  GProp_GProps props;
  BRepGProp::VolumeProperties(solids[0], props);
  const double analytic = std::numbers::pi / 4 * 0.3;
  EXPECT_NEAR(props.Mass(), analytic, 1e-3 * analytic);
}

TEST(ModelExport, HexahedraThatAreNotTheBlockOfTheSurfaceAreWrittenAsFacets) {
  // The test document's box volume has a 2 x 2 x 2 block that is not over its patch's grid.
  CadContents contents;
  stepBytes(exportTestDocument(), {}, &contents);
  EXPECT_EQ(contents.bsplineSolids, 0U);
  EXPECT_EQ(contents.triangleFaces, 2U + 12U);
}

TEST(ModelExport, IgesReadsBackAsBSplineCurvesAndSurfaces) {
  const document::Document doc = exportTestDocument();
  const fs::path path = exported(doc, "m.igs");
  IGESControl_Reader reader;
  ASSERT_EQ(reader.ReadFile(path.c_str()), IFSelect_RetDone);
  std::map<int, std::size_t> types;  // IGES entity type -> count
  const Handle(IGESData_IGESModel) model = reader.IGESModel();
  for (Standard_Integer i = 1; i <= model->NbEntities(); ++i) {
    ++types[model->Entity(i)->TypeNumber()];
  }
  EXPECT_EQ(types[128], 1U);  // rational B-spline surface: the patch
  EXPECT_GE(types[126], 6U);  // rational B-spline curves: the curves (and face boundaries)
  EXPECT_EQ(types[144], 1U + 2U + 12U);  // trimmed surfaces: the patch and the planar faces
  ASSERT_GT(reader.TransferRoots(), 0);
  const ShapeCounts c = shapeCounts(reader.OneShape());
  EXPECT_EQ(c.freeBSplineEdges, 6U);
  EXPECT_EQ(c.bsplineFaces, 1U);
  ASSERT_FALSE(c.bsplineSurface.IsNull());
  expectOnTheCylinder(c.bsplineSurface, doc.layers[1].surfaces[0], 1e-4);
  expectTheExactSpline(reader.OneShape());
  // No wall-clock time in the global section: both dates are the fixed one.
  const std::string text = igesBytes(doc);
  const std::string global = text.substr(0, text.find("D0000001"));
  EXPECT_NE(global.find("15H20000101.000000,1E-07"), std::string::npos) << global;
  EXPECT_NE(global.find(",15H20000101.000000,;"), std::string::npos) << global;
  EXPECT_EQ(text, igesBytes(doc));
}

TEST(ModelExport, CadExportNeedsSketchedGeometry) {
  document::Document doc = exportTestDocument();
  doc.layers[1] = document::Layer{"shell layer"};
  try {
    stepBytes(doc);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "CAD export: expected curves, surfaces or volumes, found none (1 scene "
                 "mesh(es), which CAD export leaves out)");
  }
  EXPECT_THROW(igesBytes(doc), InputError);
  // Without triangle faces only the curves and the patch are written.
  CadContents contents;
  stepBytes(exportTestDocument(), {1e-4, false}, &contents);
  EXPECT_EQ(contents.bsplineCurves, 6U);
  EXPECT_EQ(contents.bsplineSurfaces, 1U);
  EXPECT_EQ(contents.triangleFaces, 0U);
}

// A small reader for the VTU files Skein writes: a Piece's counts and its DataArrays by name.
struct Vtu {
  std::size_t points = 0;
  std::size_t cells = 0;
  std::map<std::string, std::vector<double>> arrays;
  std::map<std::string, std::string> types;
};

std::string attribute(const std::string& tag, const std::string& name) {
  const std::size_t at = tag.find(" " + name + "=\"");
  if (at == std::string::npos) {
    return "";
  }
  const std::size_t from = at + name.size() + 3;
  return tag.substr(from, tag.find('"', from) - from);
}

Vtu parseVtu(const std::string& text) {
  Vtu vtu;
  EXPECT_NE(text.find("<VTKFile type=\"UnstructuredGrid\""), std::string::npos);
  const std::size_t piece = text.find("<Piece ");
  EXPECT_NE(piece, std::string::npos);
  const std::string pieceTag = text.substr(piece, text.find('>', piece) - piece);
  vtu.points = std::stoul(attribute(pieceTag, "NumberOfPoints"));
  vtu.cells = std::stoul(attribute(pieceTag, "NumberOfCells"));
  for (std::size_t at = text.find("<DataArray "); at != std::string::npos;
       at = text.find("<DataArray ", at + 1)) {
    const std::size_t end = text.find('>', at);
    const std::string tag = text.substr(at, end - at);
    EXPECT_EQ(attribute(tag, "format"), "ascii");
    const std::size_t close = text.find("</DataArray>", end);
    std::istringstream values(text.substr(end + 1, close - end - 1));
    std::vector<double>& out = vtu.arrays[attribute(tag, "Name")];
    vtu.types[attribute(tag, "Name")] = attribute(tag, "type");
    for (double v = 0; values >> v;) {
      out.push_back(v);
    }
  }
  return vtu;
}

// The signed volume of a hexahedron in VTK order, split into six tetrahedra along its 0-6 diagonal.
double hexVolume(const std::vector<Vec3>& p) {
  const auto tet = [&](int a, int b, int c, int d) {
    return (p[b] - p[a]).cross(p[c] - p[a]).dot(p[d] - p[a]) / 6;
  };
  return tet(0, 1, 2, 6) + tet(0, 2, 3, 6) + tet(0, 3, 7, 6) + tet(0, 7, 4, 6) + tet(0, 4, 5, 6) +
         tet(0, 5, 1, 6);
}

TEST(ModelExport, VtuReadsBackAsTheHexahedra) {
  const document::Document doc = exportTestDocument();
  const fs::path path = exported(doc, "m.vtu");
  std::ifstream in(path);
  const Vtu vtu = parseVtu({std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()});
  const document::HexMesh& hex = doc.layers[1].volumes[0].hex;
  ASSERT_EQ(vtu.points, 27U);
  ASSERT_EQ(vtu.cells, 8U);
  const std::vector<double>& points = vtu.arrays.at("Points");
  ASSERT_EQ(points.size(), 3 * 27U);
  for (std::size_t i = 0; i < 27; ++i) {
    EXPECT_EQ(Vec3(points[3 * i], points[3 * i + 1], points[3 * i + 2]), hex.vertices[i]);
  }
  const std::vector<double>& connectivity = vtu.arrays.at("connectivity");
  const std::vector<double>& offsets = vtu.arrays.at("offsets");
  ASSERT_EQ(connectivity.size(), 8 * 8U);
  ASSERT_EQ(offsets.size(), 8U);
  EXPECT_EQ(vtu.arrays.at("types"), std::vector<double>(8, 12.0));
  EXPECT_EQ(vtu.arrays.at("volume"), std::vector<double>(8, 0.0));
  EXPECT_EQ(vtu.types.at("types"), "UInt8");
  double total = 0;
  for (std::size_t c = 0; c < 8; ++c) {
    EXPECT_EQ(offsets[c], 8.0 * static_cast<double>(c + 1));
    std::vector<Vec3> corners;
    for (std::size_t k = 0; k < 8; ++k) {
      const auto index = static_cast<std::size_t>(connectivity[8 * c + k]);
      corners.emplace_back(points[3 * index], points[3 * index + 1], points[3 * index + 2]);
    }
    // In VTK order a unit cube has volume +1 (an inside-out or twisted cell would not).
    EXPECT_NEAR(hexVolume(corners), 1.0, 1e-12) << "cell " << c;
    total += hexVolume(corners);
  }
  EXPECT_NEAR(total, 8.0, 1e-12);  // the 2 x 2 x 2 block
}

// The signed volume of a VTK_WEDGE by the divergence theorem over VTK's outward faces
// (vtkWedge: base 0-1-2 facing away from the top 3-4-5), quads split at their first corner.
double wedgeVolume(const std::vector<Vec3>& p) {
  const std::vector<std::vector<int>> faces = {
      {0, 1, 2}, {3, 5, 4}, {0, 3, 4, 1}, {1, 4, 5, 2}, {2, 5, 3, 0}};
  double sum = 0.0;
  for (const std::vector<int>& f : faces) {
    for (std::size_t k = 1; k + 1 < f.size(); ++k) {
      sum += p[f[0]].dot(p[f[k]].cross(p[f[k + 1]])) / 6.0;
    }
  }
  return sum;
}

TEST(ModelExport, VtuWritesHexahedraWithACollapsedSideAsWedges) {
  // A block over the quarter unit disc (row 0 at the centre: a 3-sided patch's collapsed side),
  // counter-clockwise seen from above, 0.3 high in 4 levels: 8 x 8 x 4 cells, the 8 x 4 at the
  // centre collapsed. Every cell is a translated prism: its volume is its footprint's area x 0.075.
  const document::Document doc = blockDocument(9, 9, [](double level, double s, double t) {
    const double a = std::numbers::pi / 2 * t;
    return Vec3(s * std::cos(a), -s * std::sin(a), 1 - s + 0.3 * level);
  });
  const Vtu vtu = parseVtu(vtuText(doc));
  ASSERT_EQ(vtu.cells, 8U * 8U * 4U);
  const std::vector<double>& points = vtu.arrays.at("Points");
  const std::vector<double>& connectivity = vtu.arrays.at("connectivity");
  const std::vector<double>& offsets = vtu.arrays.at("offsets");
  const std::vector<double>& types = vtu.arrays.at("types");
  ASSERT_EQ(types.size(), vtu.cells);
  ASSERT_EQ(offsets.size(), vtu.cells);
  ASSERT_EQ(connectivity.size(), static_cast<std::size_t>(offsets.back()));
  std::size_t wedges = 0;
  double total = 0.0;
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < vtu.cells; ++c) {
    const std::size_t from = c == 0 ? 0 : static_cast<std::size_t>(offsets[c - 1]);
    const auto to = static_cast<std::size_t>(offsets[c]);
    std::vector<Vec3> corners;
    for (std::size_t k = from; k < to; ++k) {
      const auto index = static_cast<std::size_t>(connectivity[k]);
      corners.emplace_back(points[3 * index], points[3 * index + 1], points[3 * index + 2]);
    }
    double volume = 0.0;
    if (types[c] == 13.0) {
      ASSERT_EQ(corners.size(), 6U) << "cell " << c;
      ++wedges;
      volume = wedgeVolume(corners);
      for (std::size_t a = 0; a < 6; ++a) {
        for (std::size_t b = a + 1; b < 6; ++b) {
          EXPECT_NE(corners[a], corners[b]) << "cell " << c;  // no coincident corners left
        }
      }
    } else {
      ASSERT_EQ(types[c], 12.0) << "cell " << c;
      ASSERT_EQ(corners.size(), 8U) << "cell " << c;
      volume = hexVolume(corners);
    }
    smallest = std::min(smallest, volume);
    total += volume;
  }
  EXPECT_EQ(wedges, 8U * 4U);  // the cells at the centre
  EXPECT_GT(smallest, 0.0);    // every cell right side out in VTK's order
  // The footprint is the 8-sided fan of the quarter disc: area 8 x sin(pi / 16) / 2.
  EXPECT_NEAR(total, 4.0 * std::sin(std::numbers::pi / 16) * 0.3, 1e-12);
}

TEST(ModelExport, VtuNeedsHexahedra) {
  document::Document doc = exportTestDocument();
  doc.layers[1].volumes[0].hex = {};
  const fs::path dir = skein::testing::freshTestDir();
  try {
    exportModel(doc, dir / "m.vtu");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "m.vtu").string() +
                  ": VTU export: expected a volume with hexahedral elements, found 1 volume(s) "
                  "with triangles only (no hexahedra)");
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace skein::io
