#include "skein/io/vtu_export.h"

#include "skein/error.h"

#include <array>
#include <cstdio>
#include <sstream>

namespace skein::io {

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
  out << "        </DataArray>\n      </Points>\n      <Cells>\n"
      << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  std::size_t first = 0;
  for (const document::Volume* v : volumes) {
    for (const auto& cell : v->hex.cells) {
      out << "         ";
      for (const std::uint32_t k : cell) {
        out << ' ' << first + k;
      }
      out << '\n';
    }
    first += v->hex.vertices.size();
  }
  out << "        </DataArray>\n"
      << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t c = 1; c <= cells; ++c) {
    out << (c % 16 == 1 ? "         " : "") << ' ' << 8 * c
        << (c % 16 == 0 || c == cells ? "\n" : "");
  }
  out << "        </DataArray>\n"
      << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t c = 1; c <= cells; ++c) {
    out << (c % 16 == 1 ? "         " : "") << " 12" << (c % 16 == 0 || c == cells ? "\n" : "");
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
