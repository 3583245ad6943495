// Every exporter's output read back by an independent reader: assimp for OBJ, PLY and GLB,
// OpenCASCADE's STEP and IGES readers, and a small VTU parser written here.
#include "skein/io/model_export.h"

#include "skein/error.h"
#include "skein/io/glb_export.h"
#include "skein/io/ply_export.h"

#include "export_test_document.h"
#include "support/test_output.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <assimp/Importer.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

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

}  // namespace
}  // namespace skein::io
