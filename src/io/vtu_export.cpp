#include "skein/io/vtu_export.h"

#include "skein/error.h"

#include <array>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <vector>

namespace skein::io {
namespace {

constexpr int kVtkHexahedron = 12;
constexpr int kVtkWedge = 13;

// A cell as written: its VTK type and its corners (indices into the volume's hex vertices).
struct VtkCell {
  int type = kVtkHexahedron;
  std::vector<std::uint32_t> corners;
};

// A hexahedron (VTK_HEXAHEDRON order: bottom quad 0-3 counter-clockwise seen from the top quad
// 4-7, corner k + 4 above corner k) as VTK_WEDGE when exactly one side is collapsed: one pair of
// consecutive bottom corners coincide (same index or exactly the same point) and so do the two
// above them, as at a 3-sided patch's collapsed side. The wedge's base triangle 0-1-2 faces away
// from its top 3-4-5 (VTK's wedge order, the reverse of the hexahedron's bottom). Any other cell
// stays a hexahedron, degenerate or not.
VtkCell vtkCell(const document::HexMesh& hex, const std::array<std::uint32_t, 8>& cell) {
  const auto same = [&](std::uint32_t a, std::uint32_t b) {
    return a == b || hex.vertices[a] == hex.vertices[b];
  };
  int collapsed = -1;
  int pairs = 0;
  for (int k = 0; k < 4; ++k) {
    const auto a = static_cast<std::size_t>(k);
    const auto b = static_cast<std::size_t>((k + 1) % 4);
    const bool bottom = same(cell[a], cell[b]);
    const bool top = same(cell[a + 4], cell[b + 4]);
    if (bottom || top) {
      ++pairs;
      collapsed = bottom && top ? k : -2;
    }
  }
  if (pairs != 1 || collapsed < 0) {
    return {kVtkHexahedron, {cell.begin(), cell.end()}};
  }
  // The three distinct bottom corners in order (counter-clockwise seen from the top), starting
  // after the collapsed pair's second corner; the pair is kept as its first corner.
  std::array<std::size_t, 3> kept{};
  for (std::size_t n = 0; n < 3; ++n) {
    kept[n] = (static_cast<std::size_t>(collapsed) + 2 + n) % 4;
  }
  return {kVtkWedge,
          {cell[kept[0]], cell[kept[2]], cell[kept[1]], cell[kept[0] + 4], cell[kept[2] + 4],
           cell[kept[1] + 4]}};
}

}  // namespace

std::string vtuText(const document::Document& doc) {
  std::vector<const document::Volume*> volumes;
  std::size_t withoutHex = 0;
  for (const document::Layer& layer : doc.layers) {
    for (const document::Volume& v : layer.volumes) {
      if (v.hex.empty()) {
        ++withoutHex;
      } else {
        volumes.push_back(&v);
      }
    }
  }
  if (volumes.empty()) {
    throw InputError("VTU export: expected a volume with hexahedral elements, found " +
                     (withoutHex == 0 ? std::string("no volumes")
                                      : std::to_string(withoutHex) +
                                            " volume(s) with triangles only (no hexahedra)"));
  }
  std::size_t points = 0;
  std::size_t cells = 0;
  for (const document::Volume* v : volumes) {
    points += v->hex.vertices.size();
    cells += v->hex.cells.size();
  }
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<!-- Skein model export: the hexahedra of volumes";
  for (std::size_t i = 0; i < volumes.size(); ++i) {
    out << ' ' << i << '=' << volumes[i]->id;
  }
  out << " -->\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << points << "\" NumberOfCells=\"" << cells << "\">\n"
      << "      <Points>\n"
      << "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" "
         "format=\"ascii\">\n";
  std::array<char, 128> line{};
  for (const document::Volume* v : volumes) {
    for (const Vec3& p : v->hex.vertices) {
      std::snprintf(line.data(), line.size(), "          %.17g %.17g %.17g\n", p.x(), p.y(), p.z());
      out << line.data();
    }
  }
  std::vector<VtkCell> written;
  written.reserve(cells);
  std::vector<std::size_t> firstPoint;  // of each written cell's volume
  std::size_t first = 0;
  for (const document::Volume* v : volumes) {
    for (const auto& cell : v->hex.cells) {
      written.push_back(vtkCell(v->hex, cell));
      firstPoint.push_back(first);
    }
    first += v->hex.vertices.size();
  }
  out << "        </DataArray>\n      </Points>\n      <Cells>\n"
      << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < written.size(); ++c) {
    out << "         ";
    for (const std::uint32_t k : written[c].corners) {
      out << ' ' << firstPoint[c] + k;
    }
    out << '\n';
  }
  out << "        </DataArray>\n"
      << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  std::size_t offset = 0;
  for (std::size_t c = 1; c <= cells; ++c) {
    offset += written[c - 1].corners.size();
    out << (c % 16 == 1 ? "         " : "") << ' ' << offset
        << (c % 16 == 0 || c == cells ? "\n" : "");
  }
  out << "        </DataArray>\n"
      << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t c = 1; c <= cells; ++c) {
    out << (c % 16 == 1 ? "         " : "") << ' ' << written[c - 1].type
        << (c % 16 == 0 || c == cells ? "\n" : "");
  }
  out << "        </DataArray>\n      </Cells>\n      <CellData Scalars=\"volume\">\n"
      << "        <DataArray type=\"Int32\" Name=\"volume\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < volumes.size(); ++i) {
    for (std::size_t c = 0; c < volumes[i]->hex.cells.size(); ++c) {
      out << (c % 16 == 0 ? "         " : "") << ' ' << i
          << (c % 16 == 15 || c + 1 == volumes[i]->hex.cells.size() ? "\n" : "");
    }
  }
  out << "        </DataArray>\n      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n"
      << "</VTKFile>\n";
  return out.str();
}

}  // namespace skein::io
