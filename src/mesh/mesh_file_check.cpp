// Plain C++ checks of mesh files, made before assimp sees them (see mesh_file_check.h).
#include "skein/mesh/mesh_file_check.h"

#include "skein/error.h"
#include "skein/file_access.h"
#include "skein/json/json_depth.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <string_view>

namespace skein::mesh {
namespace {

// A PLY header, and the counts line of an OFF, must lie within the file's first 1 MiB.
constexpr std::size_t kMaxHeaderBytes = std::size_t{1} << 20;

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Up to `n` bytes of the file from byte `offset`.
std::string readBytes(const std::filesystem::path& path, std::uint64_t offset, std::uint64_t n) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path.string() + ": cannot open the mesh file for reading");
  }
  in.seekg(static_cast<std::streamoff>(offset));
  std::string bytes(static_cast<std::size_t>(n), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(n));
  bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return bytes;
}

std::uint32_t littleEndian32(std::string_view bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 3; k >= 0; --k) {
    v = (v << 8) | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(k)]);
  }
  return v;
}

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f';
}

std::vector<std::string_view> splitWords(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSpace(line[i])) {
      ++i;
    }
    const std::size_t start = i;
    while (i < line.size() && !isSpace(line[i])) {
      ++i;
    }
    if (i > start) {
      words.push_back(line.substr(start, i - start));
    }
  }
  return words;
}

// A word quoted for a message, cut to 40 characters.
std::string shown(std::string_view word) {
  std::string text = "'";
  text.append(word.substr(0, 40));
  text.append(word.size() > 40 ? "...'" : "'");
  return text;
}

std::optional<std::uint64_t> parseCount(std::string_view word) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
  if (ec != std::errc() || end != word.data() + word.size()) {
    return std::nullopt;
  }
  return v;
}

// Lines of a text, with '#' comments and surrounding blanks removed; empty lines are skipped.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : text_(text) {}

  // The next non-empty line, or false at the end of the text.
  bool next(std::string_view& line) {
    while (pos_ < text_.size()) {
      const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
      line = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      ++number_;
      line = line.substr(0, line.find('#'));
      if (!splitWords(line).empty()) {
        return true;
      }
    }
    return false;
  }
  // The 1-based number of the line next() returned last.
  std::size_t number() const { return number_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

// ---- PLY ----------------------------------------------------------------------------------

std::size_t plyTypeSize(std::string_view type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") {
    return 1;
  }
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") {
    return 2;
  }
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" ||
      type == "float32") {
    return 4;
  }
  if (type == "double" || type == "float64") {
    return 8;
  }
  return 0;
}

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::size_t line = 0;
  std::uint64_t binaryBytes = 0;  // least bytes per record in a binary file
  std::uint64_t asciiBytes = 0;   // least bytes per record in an ASCII file
};

MeshFileCheck checkPly(const std::filesystem::path& path, const std::string& name,
                       std::uint64_t fileSize) {
  const std::string head = readBytes(path, 0, std::min<std::uint64_t>(fileSize, kMaxHeaderBytes));
  const std::string where = name + ": PLY header";
  std::vector<PlyElement> elements;
  bool ascii = true;
  std::optional<std::uint64_t> bodyStart;
  std::size_t pos = 0;
  for (std::size_t number = 1; pos < head.size(); ++number) {
    const std::size_t newline = head.find('\n', pos);
    if (newline == std::string::npos) {
      break;  // a line cut short: the header is incomplete
    }
    const std::string_view line(head.data() + pos, newline - pos);
    pos = newline + 1;
    const std::vector<std::string_view> w = splitWords(line);
    const std::string at = where + " line " + std::to_string(number) + ": ";
    if (number == 1) {
      if (w.size() != 1 || w[0] != "ply") {
        throw InputError(at + "expected 'ply', found " + shown(line));
      }
      continue;
    }
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") {
      continue;
    }
    if (w[0] == "end_header") {
      bodyStart = pos;
      break;
    }
    if (w[0] == "format") {
      if (w.size() < 2 ||
          (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian")) {
        throw InputError(at + "expected 'format ascii|binary_little_endian|binary_big_endian " +
                         "1.0', found " + shown(line));
      }
      ascii = w[1] == "ascii";
    } else if (w[0] == "element") {
      if (w.size() != 3) {
        throw InputError(at + "expected 'element <name> <count>', found " + shown(line));
      }
      const std::optional<std::uint64_t> count = parseCount(w[2]);
      if (!count) {
        throw InputError(at + "element '" + std::string(w[1]) +
                         "': expected a count (a non-negative integer), found " + shown(w[2]));
      }
      elements.push_back({std::string(w[1]), *count, number, 0, 0});
    } else if (w[0] == "property") {
      if (elements.empty()) {
        throw InputError(at + "expected an 'element' line before the first property");
      }
      const bool list = w.size() == 5 && w[1] == "list";
      const std::size_t size = plyTypeSize(w.size() >= 2 ? w[1 + (list ? 1 : 0)] : "");
      if ((w.size() != 3 && !list) || size == 0 || (list && plyTypeSize(w[3]) == 0)) {
        throw InputError(at + "expected 'property <type> <name>' or 'property list <type> " +
                         "<type> <name>', found " + shown(line));
      }
      elements.back().binaryBytes += size;  // a list's count; the list may be empty
      elements.back().asciiBytes += 2;      // a digit and a separator
    } else {
      throw InputError(at + "expected format, element, property, comment or end_header, found " +
                       shown(line));
    }
  }
  if (!bodyStart) {
    if (head.size() < fileSize) {
      throw InputError(where + ": expected a line 'end_header' within the first " +
                       std::to_string(kMaxHeaderBytes) + " bytes, found none");
    }
    throw InputError(where + " is incomplete: expected a line 'end_header', found the end of " +
                     "the file after " + std::to_string(fileSize) +
                     " bytes (is the file truncated?)");
  }
  const std::uint64_t body = fileSize - *bodyStart;
  std::uint64_t needed = 0;
  MeshFileCheck check;
  for (const PlyElement& e : elements) {
    const std::uint64_t least = ascii ? e.asciiBytes : e.binaryBytes;
    if (e.name == "face") {
      check.declaredTriangles = e.count;
    }
    if (least == 0) {
      if (e.count > 0) {  // nothing to read, and nothing to bound a parser's allocation by
        throw InputError(where + " line " + std::to_string(e.line) + ": element '" + e.name +
                         "' declares " + std::to_string(e.count) +
                         " records, but no properties for them");
      }
      continue;
    }
    if (e.count > (body - std::min(needed, body)) / least) {
      throw InputError(where + " line " + std::to_string(e.line) + ": element '" + e.name +
                       "' declares " + std::to_string(e.count) + " records of at least " +
                       std::to_string(least) + " bytes each, but only " +
                       std::to_string(body - std::min(needed, body)) +
                       " bytes of the file are left for them (is the file truncated?)");
    }
    needed += e.count * least;
  }
  return check;
}

// ---- STL ----------------------------------------------------------------------------------

MeshFileCheck checkStl(const std::filesystem::path& path, const std::string& name,
                       std::uint64_t fileSize) {
  const std::string head = readBytes(path, 0, 84);
  const std::size_t first = head.find_first_not_of(" \t\r\n");
  const bool solid = first != std::string::npos && head.compare(first, 5, "solid") == 0;
  if (head.size() < 84) {
    if (solid) {
      return {};  // a small ASCII STL
    }
    throw InputError(name + ": binary STL: expected at least 84 bytes (an 80-byte header and a " +
                     "triangle count), found " + std::to_string(fileSize));
  }
  const std::uint64_t count = littleEndian32(head, 80);
  const std::uint64_t needed = 84 + 50 * count;
  if (needed <= fileSize) {
    MeshFileCheck check;
    if (needed == fileSize || !solid) {
      check.declaredTriangles = count;
    }
    return check;
  }
  if (solid) {
    return {};  // ASCII: "solid" then text; the bytes at 80 are text, not a count
  }
  throw InputError(name + ": binary STL declares " + std::to_string(count) +
                   " triangles, which need 84 + 50 x " + std::to_string(count) + " = " +
                   std::to_string(needed) + " bytes, but the file has " + std::to_string(fileSize) +
                   " bytes");
}

// ---- glTF and GLB -------------------------------------------------------------------------

MeshFileCheck checkGlb(const std::filesystem::path& path, const std::string& name,
                       std::uint64_t fileSize) {
  const std::string head = readBytes(path, 0, 20);
  if (head.size() < 12) {
    throw InputError(name + ": GLB: expected a 12-byte header, found " +
                     std::to_string(head.size()) + " bytes");
  }
  if (head.compare(0, 4, "glTF") != 0) {
    throw InputError(name + ": GLB: expected the magic 'glTF' at the start, found " +
                     shown(head.substr(0, 4)));
  }
  const std::uint32_t version = littleEndian32(head, 4);
  const std::uint64_t length = littleEndian32(head, 8);
  if (length > fileSize) {
    throw InputError(name + ": GLB header declares " + std::to_string(length) +
                     " bytes, but the file has " + std::to_string(fileSize));
  }
  if (version == 1) {  // binary glTF 1.0: a content length and format, then the JSON
    if (head.size() < 20 || length < 20) {
      throw InputError(name + ": GLB 1.0: expected a 20-byte header, found " +
                       std::to_string(std::min<std::uint64_t>(head.size(), length)) + " bytes");
    }
    const std::uint64_t contentLength = littleEndian32(head, 12);
    if (contentLength > length - 20) {
      throw InputError(name + ": GLB 1.0 declares " + std::to_string(contentLength) +
                       " bytes of JSON, but only " + std::to_string(length - 20) +
                       " bytes follow the header");
    }
    json::requireJsonDepth(readBytes(path, 20, contentLength), name);
    return {};
  }
  if (version != 2) {
    throw InputError(name + ": GLB: expected version 1 or 2, found " + std::to_string(version));
  }
  std::uint64_t offset = 12;
  for (std::size_t index = 0; offset < length; ++index) {
    const std::string chunk = "GLB chunk " + std::to_string(index);
    if (length - offset < 8) {
      throw InputError(name + ": " + chunk + ": expected an 8-byte chunk header at byte " +
                       std::to_string(offset) + ", found " + std::to_string(length - offset) +
                       " bytes");
    }
    const std::string header = readBytes(path, offset, 8);
    const std::uint64_t chunkLength = littleEndian32(header, 0);
    const std::uint32_t type = littleEndian32(header, 4);
    if (chunkLength > length - offset - 8) {
      throw InputError(name + ": " + chunk + " declares " + std::to_string(chunkLength) +
                       " bytes, but only " + std::to_string(length - offset - 8) +
                       " bytes of the file follow its header");
    }
    if (index == 0) {
      if (type != 0x4E4F534AU) {  // "JSON"
        throw InputError(name + ": " + chunk + ": expected the JSON chunk first, found type " +
                         shown(header.substr(4, 4)));
      }
      json::requireJsonDepth(readBytes(path, offset + 8, chunkLength), name);
    }
    offset += 8 + chunkLength;
  }
  return {};
}

// ---- OBJ ----------------------------------------------------------------------------------

MeshFileCheck checkObj(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path.string() + ": cannot open the mesh file for reading");
  }
  MeshFileCheck check;
  std::uint64_t vertices = 0;
  std::uint64_t triangles = 0;
  std::size_t number = 0;
  std::size_t lastFaceLine = 0;
  std::string lastFaceText;
  bool endsWithNewline = true;
  for (std::string line; std::getline(in, line);) {
    ++number;
    endsWithNewline = !in.eof();
    const std::vector<std::string_view> w = splitWords(line);
    if (w.empty()) {
      continue;
    }
    if (w[0] == "v") {
      ++vertices;
    } else if (w[0] == "f") {
      triangles += w.size() >= 4 ? w.size() - 3 : 0;
      lastFaceLine = number;
      lastFaceText = line;
    }
  }
  check.declaredTriangles = triangles;
  if (lastFaceLine > 0) {
    const std::vector<std::string_view> w = splitWords(lastFaceText);
    const std::string at = "line " + std::to_string(lastFaceLine) + ": the last face ";
    if (w.size() < 4) {
      check.warnings.push_back(at + "has " + std::to_string(w.size() - 1) +
                               " vertices, fewer than 3, and is left out (is the file truncated?)");
    }
    for (std::size_t k = 1; k < w.size(); ++k) {
      const std::string_view ref = w[k].substr(0, w[k].find('/'));
      const bool negative = !ref.empty() && ref[0] == '-';
      const std::optional<std::uint64_t> index = parseCount(negative ? ref.substr(1) : ref);
      if (index && *index > vertices) {
        check.warnings.push_back(at + "refers to vertex " + std::string(ref) + ", but the file " +
                                 "has only " + std::to_string(vertices) +
                                 " vertices (is the file truncated?)");
        break;
      }
    }
  }
  if (!endsWithNewline) {
    check.warnings.push_back("line " + std::to_string(number) +
                             " does not end with a newline: it may be cut short (is the file " +
                             "truncated?)");
  }
  return check;
}

// ---- OFF ----------------------------------------------------------------------------------

struct OffCounts {
  std::uint64_t vertices = 0;
  std::uint64_t faces = 0;
};

// Reads the OFF keyword and counts from `lines`; checks the counts against the file size.
OffCounts readOffHeader(LineCursor& lines, const std::string& name, std::uint64_t fileSize) {
  std::string_view line;
  if (!lines.next(line)) {
    throw InputError(name + ": OFF: expected 'OFF' and the vertex, face and edge counts, found " +
                     (fileSize == 0 ? "an empty file" : "only comments and blank lines"));
  }
  std::vector<std::string_view> w = splitWords(line);
  const std::string_view keyword = w[0];
  if (keyword.size() >= 3 && keyword.substr(keyword.size() - 3) == "OFF") {
    const std::string_view prefix = keyword.substr(0, keyword.size() - 3);
    if (prefix.find_first_not_of("STCN") != std::string_view::npos ||
        std::find(w.begin(), w.end(), "BINARY") != w.end()) {
      throw InputError(name + ": line " + std::to_string(lines.number()) +
                       ": expected OFF (or COFF, NOFF, STOFF, ...) in text, found " + shown(line) +
                       "; 4D, nD and binary OFF are not supported");
    }
    w.erase(w.begin());
    if (w.empty()) {
      if (!lines.next(line)) {
        throw InputError(name + ": OFF: expected the vertex, face and edge counts after '" +
                         std::string(keyword) + "', found the end of the file");
      }
      w = splitWords(line);
    }
  }
  const std::string at = name + ": line " + std::to_string(lines.number()) + ": ";
  const std::optional<std::uint64_t> nv = w.size() >= 2 ? parseCount(w[0]) : std::nullopt;
  const std::optional<std::uint64_t> nf = w.size() >= 2 ? parseCount(w[1]) : std::nullopt;
  if (!nv || !nf) {
    throw InputError(at + "expected the vertex, face and edge counts (non-negative integers), " +
                     "found " + shown(line));
  }
  // The shortest vertex line is "0 0 0\n" (6 bytes), the shortest face "3 0 0 0\n" (8 bytes).
  if (*nv > fileSize / 6 || *nf > fileSize / 8 || *nv * 6 + *nf * 8 > fileSize) {
    throw InputError(at + "the header declares " + std::to_string(*nv) + " vertices and " +
                     std::to_string(*nf) + " faces, which need at least 6 bytes per vertex and " +
                     "8 per face, but the file has only " + std::to_string(fileSize) + " bytes");
  }
  return {*nv, *nf};
}

std::optional<double> parseNumber(std::string_view word) {
  if (!word.empty() && word[0] == '+') {
    word.remove_prefix(1);
  }
  double v = 0.0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
  if (ec != std::errc() || end != word.data() + word.size()) {
    return std::nullopt;
  }
  return v;
}

MeshFileCheck checkOff(const std::filesystem::path& path, const std::string& name,
                       std::uint64_t fileSize) {
  const std::string head = readBytes(path, 0, std::min<std::uint64_t>(fileSize, kMaxHeaderBytes));
  LineCursor lines(head);
  MeshFileCheck check;
  check.declaredTriangles = readOffHeader(lines, name, fileSize).faces;
  return check;
}

}  // namespace

MeshFileCheck checkMeshFile(const std::filesystem::path& path) {
  const std::string name = path.string();
  const std::uint64_t size = regularFileSize(path, "mesh file");
  if (size > kMaxMeshFileBytes) {
    throw InputError(name + ": mesh file is larger than the limit of " +
                     std::to_string(kMaxMeshFileBytes) + " bytes (it has " + std::to_string(size) +
                     ")");
  }
  const std::string ext = lowerExtension(path);
  if (ext == ".ply") {
    return checkPly(path, name, size);
  }
  if (ext == ".stl") {
    return checkStl(path, name, size);
  }
  if (ext == ".off") {
    return checkOff(path, name, size);
  }
  if (ext == ".obj") {
    return checkObj(path);
  }
  if (ext == ".glb") {
    return checkGlb(path, name, size);
  }
  if (ext == ".gltf") {
    json::requireJsonDepth(readWholeFile(path, kMaxTextFileBytes, "mesh file"), name);
  }
  return {};
}

TriangleMesh readOff(const std::filesystem::path& path) {
  const std::string name = path.string();
  const std::string text = readWholeFile(path, kMaxMeshFileBytes, "mesh file");
  LineCursor lines(text);
  const OffCounts counts = readOffHeader(lines, name, text.size());
  TriangleMesh mesh;
  mesh.vertices.reserve(static_cast<std::size_t>(counts.vertices));
  std::string_view line;
  for (std::uint64_t i = 0; i < counts.vertices; ++i) {
    if (!lines.next(line)) {
      throw InputError(name + ": OFF: expected " + std::to_string(counts.vertices) +
                       " vertices, found " + std::to_string(i) + " (is the file truncated?)");
    }
    const std::vector<std::string_view> w = splitWords(line);
    const std::string at =
        name + ": line " + std::to_string(lines.number()) + ": vertex " + std::to_string(i) + ": ";
    if (w.size() < 3) {
      throw InputError(at + "expected 3 coordinates, found " + std::to_string(w.size()));
    }
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      const std::optional<double> v = parseNumber(w[static_cast<std::size_t>(k)]);
      if (!v) {
        throw InputError(at + "expected a number, found " + shown(w[static_cast<std::size_t>(k)]));
      }
      p[k] = *v;
    }
    mesh.vertices.push_back(p);
  }
  mesh.triangles.reserve(static_cast<std::size_t>(counts.faces));
  for (std::uint64_t f = 0; f < counts.faces; ++f) {
    if (!lines.next(line)) {
      throw InputError(name + ": OFF: expected " + std::to_string(counts.faces) + " faces, found " +
                       std::to_string(f) + " (is the file truncated?)");
    }
    const std::vector<std::string_view> w = splitWords(line);
    const std::string at =
        name + ": line " + std::to_string(lines.number()) + ": face " + std::to_string(f) + ": ";
    const std::optional<std::uint64_t> n = parseCount(w[0]);
    if (!n || *n < 3 || *n > w.size() - 1) {
      throw InputError(at + "expected a vertex count of at least 3 and that many indices, found " +
                       shown(line));
    }
    std::vector<int> corners;
    for (std::size_t k = 1; k <= *n; ++k) {
      const std::optional<std::uint64_t> index = parseCount(w[k]);
      if (!index || *index >= counts.vertices) {
        throw InputError(at + "vertex index " + shown(w[k]) + " is out of range [0, " +
                         std::to_string(counts.vertices) + ")");
      }
      corners.push_back(static_cast<int>(*index));
    }
    for (std::size_t k = 2; k < corners.size(); ++k) {
      mesh.triangles.emplace_back(corners[0], corners[k - 1], corners[k]);
    }
  }
  return mesh;
}

}  // namespace skein::mesh
