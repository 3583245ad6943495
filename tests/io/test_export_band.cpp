// A closed band (an envelope's surface: its grid's last row repeats its first, the seam) through
// every mesh exporter and CAD: OBJ, PLY and GLB weld the seam, so the band read back is one
// connected, consistently oriented tube whose only boundary is its two end rings; STEP and IGES
// write it as one B-spline face, smooth across the seam (periodic), through every grid vertex.
#include "skein/io/cad_export.h"
#include "skein/io/glb_export.h"
#include "skein/io/model_export.h"
#include "skein/io/obj_export.h"
#include "skein/io/ply_export.h"
#include "skein/mesh/mesh_topology.h"

#include "support/test_output.h"

#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <BRepAdaptor_Surface.hxx>
#include <BRep_Tool.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <IGESControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Vertex.hxx>
#include <assimp/Importer.hpp>
#include <gp_Vec.hxx>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

namespace skein::io {
namespace {

namespace fs = std::filesystem;

constexpr std::uint32_t kAround = 17;  // grid rows around the axis, the last repeating the first
constexpr std::uint32_t kAlong = 5;    // grid columns along it
constexpr double kRadius = 0.8;

// A cylinder band of radius 0.8 about the y axis, y in [0, 1]: row i at angle 2 pi i / 16 (row 16
// a copy of row 0, as an envelope band's seam), column j at height j / 4; triangles facing out.
document::Document bandDocument() {
  document::Document doc;
  document::Layer& layer = doc.addLayer("band");
  document::Surface band;
  band.id = doc.allocateId(document::ItemKind::Surface);
  band.type = "envelope";
  band.grid = {kAround, kAlong};
  for (std::uint32_t i = 0; i < kAround; ++i) {
    const double a = 2 * std::numbers::pi * (i % (kAround - 1)) / (kAround - 1);
    for (std::uint32_t j = 0; j < kAlong; ++j) {
      band.vertices.emplace_back(kRadius * std::cos(a), static_cast<double>(j) / (kAlong - 1),
                                 kRadius * std::sin(a));
    }
  }
  const int c = kAlong;
  for (int i = 0; i + 1 < static_cast<int>(kAround); ++i) {
    for (int j = 0; j + 1 < c; ++j) {
      const int v = i * c + j;
      band.triangles.emplace_back(v, v + 1, v + c + 1);
      band.triangles.emplace_back(v, v + c + 1, v + c);
    }
  }
  layer.surfaces.push_back(band);
  doc.validate();
  return doc;
}

// The mesh of an OBJ text's v and f lines (1-based indices, triangles).
mesh::TriangleMesh objMesh(const std::string& text) {
  mesh::TriangleMesh m;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string tag;
    fields >> tag;
    if (tag == "v") {
      Vec3 p;
      fields >> p.x() >> p.y() >> p.z();
      m.vertices.push_back(p);
    } else if (tag == "f") {
      Vec3i t;
      fields >> t[0] >> t[1] >> t[2];
      m.triangles.emplace_back(t - Vec3i::Ones());
    }
  }
  return m;
}

// The mesh of an ASCII PLY text's vertex and face elements.
mesh::TriangleMesh plyMesh(const std::string& text) {
  std::istringstream in(text);
  std::size_t vertices = 0;
  std::size_t faces = 0;
  for (std::string line; std::getline(in, line) && line != "end_header";) {
    std::istringstream fields(line);
    std::string word;
    std::string element;
    fields >> word >> element;
    if (word == "element" && element == "vertex") {
      fields >> vertices;
    } else if (word == "element" && element == "face") {
      fields >> faces;
    }
  }
  mesh::TriangleMesh m;
  for (std::size_t k = 0; k < vertices; ++k) {
    Vec3 p;
    in >> p.x() >> p.y() >> p.z();
    m.vertices.push_back(p);
  }
  for (std::size_t k = 0; k < faces; ++k) {
    int n = 0;
    Vec3i t;
    in >> n >> t[0] >> t[1] >> t[2];
    EXPECT_EQ(n, 3);
    m.triangles.push_back(t);
  }
  return m;
}

// The mesh of a GLB's only triangle mesh, as assimp reads it (indexed, nothing joined).
mesh::TriangleMesh glbMesh(const std::string& bytes) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), 0, "glb");
  EXPECT_NE(scene, nullptr) << importer.GetErrorString();
  mesh::TriangleMesh m;
  if (scene == nullptr) {
    return m;
  }
  EXPECT_EQ(scene->mNumMeshes, 1U);
  const aiMesh& a = *scene->mMeshes[0];
  for (unsigned v = 0; v < a.mNumVertices; ++v) {
    m.vertices.emplace_back(a.mVertices[v].x, a.mVertices[v].y, a.mVertices[v].z);
  }
  for (unsigned f = 0; f < a.mNumFaces; ++f) {
    EXPECT_EQ(a.mFaces[f].mNumIndices, 3U);
    m.triangles.emplace_back(a.mFaces[f].mIndices[0], a.mFaces[f].mIndices[1],
                             a.mFaces[f].mIndices[2]);
  }
  return m;
}

// A tube: one band around, oriented outward, with the two end rings as its only boundary.
void expectClosedAround(const mesh::TriangleMesh& m, const std::string& format) {
  SCOPED_TRACE(format);
  m.validate();
  EXPECT_EQ(m.vertices.size(), (kAround - 1) * kAlong);  // the seam row welded
  EXPECT_EQ(m.triangles.size(), 2U * (kAround - 1) * (kAlong - 1));
  const mesh::MeshTopology t = mesh::meshTopology(m);
  EXPECT_EQ(t.boundaryEdges, 2U * (kAround - 1));  // the end rings only, no seam
  EXPECT_EQ(t.nonManifoldEdges, 0U);
  EXPECT_EQ(t.misorientedEdges, 0U);
  EXPECT_EQ(t.nonManifoldVertices, 0U);
  // Outward: every triangle's normal points away from the axis.
  for (const Vec3i& tri : m.triangles) {
    const Vec3& a = m.vertices[tri[0]];
    const Vec3 n = (m.vertices[tri[1]] - a).cross(m.vertices[tri[2]] - a);
    EXPECT_GT(n.dot(Vec3(a.x(), 0, a.z())), 0.0);
  }
}

TEST(ExportBand, TheSeamIsWeldedInObjPlyAndGlb) {
  const document::Document doc = bandDocument();
  // The document's own mesh is open along the seam too.
  const document::Surface& band = doc.layers[0].surfaces[0];
  EXPECT_EQ(mesh::meshTopology({band.vertices, band.triangles}).boundaryEdges,
            2U * (kAround - 1) + 2U * (kAlong - 1));
  expectClosedAround(objMesh(objText(doc)), "obj");
  expectClosedAround(plyMesh(plyText(doc)), "ply");
  expectClosedAround(glbMesh(glbBytes(doc)), "glb");
}

// The one face of a CAD file read back, and checks that it is the band: a B-spline surface
// through every grid vertex (within 1e-6), on the cylinder between them, closed across the seam
// with the same tangent plane on both sides of it, bounded by the two end rings and a seam edge.
void expectTheBandFace(const TopoDS_Shape& shape, const document::Surface& band) {
  std::vector<TopoDS_Face> faces;
  for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next()) {
    faces.push_back(TopoDS::Face(e.Current()));
  }
  ASSERT_EQ(faces.size(), 1U);
  const TopoDS_Face& face = faces[0];
  const Handle(Geom_Surface) surface = BRep_Tool::Surface(face);
  for (const Vec3& v : band.vertices) {
    GeomAPI_ProjectPointOnSurf project(gp_Pnt(v.x(), v.y(), v.z()), surface);
    ASSERT_GT(project.NbPoints(), 0);
    EXPECT_LT(project.LowerDistance(), 1e-6);
  }
  BRepAdaptor_Surface adaptor(face);
  const double u0 = adaptor.FirstUParameter();
  const double u1 = adaptor.LastUParameter();
  const double v0 = adaptor.FirstVParameter();
  const double v1 = adaptor.LastVParameter();
  for (int a = 0; a <= 64; ++a) {
    for (int b = 0; b <= 4; ++b) {
      const gp_Pnt p = adaptor.Value(u0 + (u1 - u0) * a / 64, v0 + (v1 - v0) * b / 4);
      EXPECT_NEAR(std::hypot(p.X(), p.Z()), kRadius, 2e-3);  // the 16-gon's chord sag is 1.5e-2
    }
  }
  // Closed across the seam, in u (the rows) or v, with no kink there.
  const bool uSeam = adaptor.IsUClosed();
  ASSERT_TRUE(uSeam || adaptor.IsVClosed());
  for (int b = 0; b <= 4; ++b) {
    const double t = b / 4.0;
    gp_Pnt p0;
    gp_Pnt p1;
    gp_Vec du0;
    gp_Vec dv0;
    gp_Vec du1;
    gp_Vec dv1;
    if (uSeam) {
      adaptor.D1(u0, v0 + (v1 - v0) * t, p0, du0, dv0);
      adaptor.D1(u1, v0 + (v1 - v0) * t, p1, du1, dv1);
    } else {
      adaptor.D1(u0 + (u1 - u0) * t, v0, p0, du0, dv0);
      adaptor.D1(u0 + (u1 - u0) * t, v1, p1, du1, dv1);
    }
    EXPECT_LT(p0.Distance(p1), 1e-9);
    const gp_Vec n0 = du0.Crossed(dv0).Normalized();
    const gp_Vec n1 = du1.Crossed(dv1).Normalized();
    EXPECT_LT(n0.Angle(n1), 1e-6) << "a kink at the seam, height " << t;  // periodic: smooth
  }
  // Its edges: one seam (on the face twice) and the two end rings, each closed on itself.
  std::size_t seams = 0;
  std::size_t rings = 0;
  TopTools_IndexedMapOfShape edges;
  TopExp::MapShapes(face, TopAbs_EDGE, edges);
  for (Standard_Integer k = 1; k <= edges.Extent(); ++k) {
    const TopoDS_Edge& edge = TopoDS::Edge(edges(k));
    if (BRep_Tool::IsClosed(edge, face)) {
      ++seams;
    } else if (TopExp::FirstVertex(edge).IsSame(TopExp::LastVertex(edge))) {
      ++rings;
    }
  }
  EXPECT_EQ(seams, 1U);
  EXPECT_EQ(rings, 2U);
}

TEST(ExportBand, StepAndIgesWriteOneClosedSmoothFace) {
  const document::Document doc = bandDocument();
  const document::Surface& band = doc.layers[0].surfaces[0];
  const fs::path dir = skein::testing::freshTestDir();
  CadContents contents;
  const std::string step = stepBytes(doc, {}, &contents);
  EXPECT_EQ(contents.bsplineSurfaces, 1U);
  std::ofstream(dir / "band.step", std::ios::binary) << step;
  STEPControl_Reader stepReader;
  ASSERT_EQ(stepReader.ReadFile((dir / "band.step").c_str()), IFSelect_RetDone);
  ASSERT_GT(stepReader.TransferRoots(), 0);
  {
    SCOPED_TRACE("step");
    expectTheBandFace(stepReader.OneShape(), band);
  }
  std::ofstream(dir / "band.igs", std::ios::binary) << igesBytes(doc);
  IGESControl_Reader igesReader;
  ASSERT_EQ(igesReader.ReadFile((dir / "band.igs").c_str()), IFSelect_RetDone);
  ASSERT_GT(igesReader.TransferRoots(), 0);
  {
    SCOPED_TRACE("iges");
    expectTheBandFace(igesReader.OneShape(), band);
  }
}

}  // namespace
}  // namespace skein::io
