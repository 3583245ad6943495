#include "skein/io/obj_export.h"
#include "skein/mesh/mesh_import.h"
#include "skein/mesh/primitives.h"

#include "support/test_output.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

namespace skein::io {
namespace {

TEST(ObjExport, WritesMeshesAndCurvesThatReadBack) {
  document::Document doc;
  doc.addLayer("base");
  auto box = std::make_shared<const mesh::TriangleMesh>(mesh::box({{2, 2, 2}, {0, 0, 0}, 1}));
  doc.layer("base").meshes.push_back(
      {doc.allocateId(document::ItemKind::Mesh), "builtin:box", box, 0});
  document::Curve c;
  c.id = doc.allocateId(document::ItemKind::Curve);
  c.points = {{0, 0, 0}, {1, 0.5, 0}, {2, 0, 0.25}};
  c.closed = true;
  doc.layer("base").curves.push_back(c);
  std::ostringstream out;
  writeObj(doc, out);
  const std::string text = out.str();
  EXPECT_NE(text.find("o m1\n"), std::string::npos);
  EXPECT_NE(text.find("o c1\n"), std::string::npos);
  // 8 box vertices come first, so the curve's vertices are 9..11 and the loop closes on 9.
  EXPECT_NE(text.find("\nl 9 10 11 9\n"), std::string::npos) << text;
  // The triangles read back as the same box.
  const auto path = skein::testing::freshTestDir() / "export.obj";
  writeObjFile(doc, path);
  const mesh::TriangleMesh back = mesh::importMesh(path);
  std::filesystem::remove(path);
  EXPECT_EQ(back.triangles.size(), 12U);
  EXPECT_LE((back.bounds().max - Vec3(1, 1, 1)).norm(), 1e-9);
}

}  // namespace
}  // namespace skein::io
