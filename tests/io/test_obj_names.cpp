// A layer name is user text: in an OBJ it must not be able to end its line and inject geometry.
#include "skein/io/obj_export.h"
#include "skein/mesh/primitives.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace skein::io {
namespace {

// Counts the OBJ's "v" lines, and checks every line is a comment, g, o, v, f or l line.
std::size_t countVertexLines(const std::string& obj) {
  std::istringstream in(obj);
  std::size_t vertices = 0;
  for (std::string line; std::getline(in, line);) {
    const std::string keyword = line.substr(0, line.find(' '));
    EXPECT_TRUE(keyword == "#" || keyword == "g" || keyword == "o" || keyword == "v" ||
                keyword == "f" || keyword == "l")
        << "unexpected line: " << line;
    if (keyword == "g" || keyword == "o") {  // exactly one name: no spaces survive
      EXPECT_EQ(line.find(' ', 2), std::string::npos) << line;
    }
    vertices += keyword == "v" ? 1 : 0;
  }
  return vertices;
}

TEST(ObjNames, ALayerNameWithANewlineCannotInjectAVertex) {
  document::Document doc;
  doc.addLayer("a\nv 1 2 3");
  auto box = std::make_shared<const mesh::TriangleMesh>(mesh::box({{2, 2, 2}, {0, 0, 0}, 1}));
  doc.layer("a\nv 1 2 3").meshes.push_back({"m 1\r\n#", "builtin:box", box, 0});
  std::ostringstream out;
  writeObj(doc, out);
  EXPECT_EQ(countVertexLines(out.str()), 8U) << out.str();  // the box's, and no injected one
  EXPECT_NE(out.str().find("\ng a%0Av%201%202%203\n"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("\no m%201%0D%0A%23\n"), std::string::npos) << out.str();
}

TEST(ObjNames, EscapesOnlyWhatOBJCannotHold) {
  EXPECT_EQ(objName("base"), "base");
  EXPECT_EQ(objName("caf\xc3\xa9-1_x.y"), "caf\xc3\xa9-1_x.y");  // UTF-8 kept
  EXPECT_EQ(objName("a b\tc"), "a%20b%09c");
  EXPECT_EQ(objName("100%#\\"), "100%25%23%5C");
  EXPECT_EQ(objName(std::string("\x7f\x01", 2)), "%7F%01");
}

}  // namespace
}  // namespace skein::io
