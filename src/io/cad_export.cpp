// STEP and IGES export. The only translation unit that includes OpenCASCADE headers.
#include "skein/io/cad_export.h"

#include "skein/error.h"
#include "skein/tools/ink/wet_curve.h"

#include <APIHeaderSection_MakeHeader.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepLib.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GeomAPI_PointsToBSpline.hxx>
#include <GeomAPI_PointsToBSplineSurface.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <STEPControl_Controller.hxx>
#include <STEPControl_Writer.hxx>
#include <Standard_Failure.hxx>
#include <StepBasic_Product.hxx>
#include <StepData_Protocol.hxx>
#include <StepData_StepModel.hxx>
#include <StepData_StepWriter.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>
#include <TopoDS_Vertex.hxx>
#include <XSControl_WorkSession.hxx>
#include <gp_Pln.hxx>
#include <gp_Pnt.hxx>

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <utility>

namespace skein::io {
namespace {

gp_Pnt toPnt(const Vec3& p) {
  return {p.x(), p.y(), p.z()};
}

// A degree-1 B-spline through the points (exact), knots at the cumulative chord lengths (at
// least 1e-12 apart).
Handle(Geom_BSplineCurve) polylineSpline(const std::vector<Vec3>& points) {
  const auto n = static_cast<Standard_Integer>(points.size());
  TColgp_Array1OfPnt poles(1, n);
  TColStd_Array1OfReal knots(1, n);
  TColStd_Array1OfInteger mults(1, n);
  double t = 0.0;
  for (Standard_Integer i = 1; i <= n; ++i) {
    const Vec3& p = points[static_cast<std::size_t>(i - 1)];
    if (i > 1) {
      t += std::max((p - points[static_cast<std::size_t>(i - 2)]).norm(), 1e-12);
    }
    poles.SetValue(i, toPnt(p));
    knots.SetValue(i, t);
    mults.SetValue(i, i == 1 || i == n ? 2 : 1);
  }
  return new Geom_BSplineCurve(poles, knots, mults, 1);
}

// The curve's B-spline in OpenCASCADE's form (distinct knots with multiplicities).
Handle(Geom_BSplineCurve) exactSpline(const geometry::BSpline3& s) {
  std::vector<double> distinct;
  std::vector<int> multiplicity;
  for (const double k : s.knots) {
    if (!distinct.empty() && k == distinct.back()) {
      ++multiplicity.back();
    } else {
      distinct.push_back(k);
      multiplicity.push_back(1);
    }
  }
  const auto n = static_cast<Standard_Integer>(s.controlPoints.size());
  TColgp_Array1OfPnt poles(1, n);
  for (Standard_Integer i = 1; i <= n; ++i) {
    poles.SetValue(i, toPnt(s.controlPoints[static_cast<std::size_t>(i - 1)]));
  }
  const auto m = static_cast<Standard_Integer>(distinct.size());
  TColStd_Array1OfReal knots(1, m);
  TColStd_Array1OfInteger mults(1, m);
  for (Standard_Integer i = 1; i <= m; ++i) {
    knots.SetValue(i, distinct[static_cast<std::size_t>(i - 1)]);
    mults.SetValue(i, multiplicity[static_cast<std::size_t>(i - 1)]);
  }
  return new Geom_BSplineCurve(poles, knots, mults, s.degree);
}

// The curve's points without consecutive repeats; a closed curve ends on its first point.
std::vector<Vec3> curvePoints(const document::Curve& c) {
  std::vector<Vec3> out;
  for (const Vec3& p : c.points) {
    if (out.empty() || (p - out.back()).norm() > 1e-12) {
      out.push_back(p);
    }
  }
  if (c.closed && out.size() > 2 && (out.front() - out.back()).norm() > 1e-12) {
    out.push_back(out.front());
  }
  return out;
}

// The B-spline of a curve: its "ink.spline" when that runs from its first to its last point,
// else fitted through its points within `tolerance` (a degree-1 spline when fitting fails or
// there are fewer than 4 points). Nullptr for a curve of one distinct point.
Handle(Geom_BSplineCurve) curveSpline(const document::Curve& c, double tolerance) {
  const std::vector<Vec3> points = curvePoints(c);
  if (points.size() < 2) {
    return {};
  }
  if (const auto* spline = c.data.get<tools::ink::WorldSpline>(tools::ink::kSplineKey)) {
    const geometry::BSpline3& s = spline->spline;
    const double close = std::max(1e-6, 10 * tolerance);
    if (!s.controlPoints.empty() && s.degree <= 9 &&
        (s.evaluate(s.startParameter()) - c.points.front()).norm() <= close &&
        (s.evaluate(s.endParameter()) - c.points.back()).norm() <= close) {
      try {
        return exactSpline(s);
      } catch (const Standard_Failure&) {  // fall through to fitting
      }
    }
  }
  if (points.size() >= 4) {
    try {
      TColgp_Array1OfPnt array(1, static_cast<Standard_Integer>(points.size()));
      for (std::size_t i = 0; i < points.size(); ++i) {
        array.SetValue(static_cast<Standard_Integer>(i + 1), toPnt(points[i]));
      }
      GeomAPI_PointsToBSpline fit(array, Approx_ChordLength, 3, 8, GeomAbs_C2, tolerance);
      if (fit.IsDone()) {
        return fit.Curve();
      }
    } catch (const Standard_Failure&) {  // fall through to the exact polyline
    }
  }
  return polylineSpline(points);
}

// A bilinear (degree 1) B-spline surface through the grid, uniform knots: exact at the nodes.
Handle(Geom_BSplineSurface) bilinearSurface(const TColgp_Array2OfPnt& grid) {
  const auto knotsOf = [](Standard_Integer n, TColStd_Array1OfReal& knots,
                          TColStd_Array1OfInteger& mults) {
    for (Standard_Integer i = 1; i <= n; ++i) {
      knots.SetValue(i, static_cast<double>(i - 1) / (n - 1));
      mults.SetValue(i, i == 1 || i == n ? 2 : 1);
    }
  };
  const Standard_Integer rows = grid.ColLength();
  const Standard_Integer columns = grid.RowLength();
  TColStd_Array1OfReal uKnots(1, rows);
  TColStd_Array1OfInteger uMults(1, rows);
  TColStd_Array1OfReal vKnots(1, columns);
  TColStd_Array1OfInteger vMults(1, columns);
  knotsOf(rows, uKnots, uMults);
  knotsOf(columns, vKnots, vMults);
  return new Geom_BSplineSurface(grid, uKnots, vKnots, uMults, vMults, 1, 1);
}

// The B-spline surface of a structured surface: bicubic interpolation of its grid (u along
// rows, v along columns, uniform parameters as the grid is uniform in its patch parameters),
// bilinear when a direction has fewer than 4 nodes or interpolation fails.
Handle(Geom_BSplineSurface) gridSurface(const TColgp_Array2OfPnt& grid) {
  const Standard_Integer rows = grid.ColLength();
  const Standard_Integer columns = grid.RowLength();
  if (rows >= 4 && columns >= 4) {
    try {
      GeomAPI_PointsToBSplineSurface fit;
      fit.Interpolate(grid, Approx_IsoParametric);
      if (fit.IsDone()) {
        return fit.Surface();
      }
    } catch (const Standard_Failure&) {  // fall back to the bilinear surface
    }
  }
  return bilinearSurface(grid);
}

// Whether a structured surface's last row repeats its first exactly (an envelope band's seam:
// the grid closes on itself across its rows).
bool rowsWrap(const document::Surface& s) {
  const std::size_t columns = s.grid.columns;
  const std::size_t last = (static_cast<std::size_t>(s.grid.rows) - 1) * columns;
  for (std::size_t j = 0; j < columns; ++j) {
    if (s.vertices[j] != s.vertices[last + j]) {
      return false;
    }
  }
  return true;
}

// Whether its last column repeats its first exactly.
bool columnsWrap(const document::Surface& s) {
  const std::size_t columns = s.grid.columns;
  for (std::size_t i = 0; i < s.grid.rows; ++i) {
    if (s.vertices[i * columns] != s.vertices[i * columns + columns - 1]) {
      return false;
    }
  }
  return true;
}

// A bicubic B-spline surface periodic in u through the closed grid `ring` (its first row
// follows its last: the repeated row left out), uniform parameters; null when OpenCASCADE
// cannot interpolate it.
Handle(Geom_BSplineSurface) periodicGridSurface(const TColgp_Array2OfPnt& ring) {
  try {
    GeomAPI_PointsToBSplineSurface fit;
    fit.Interpolate(ring, Approx_IsoParametric, Standard_True);
    if (fit.IsDone()) {
      return fit.Surface();
    }
  } catch (const Standard_Failure&) {  // the caller falls back to the open interpolation
  }
  return {};
}

// The B-spline surface of a structured surface (rows x columns, row-major vertices). A grid
// whose last row (or column) repeats its first, an envelope band, is closed: its surface is
// periodic across the seam (u along the rows, or along the columns with the rows reversed to
// keep the surface's orientation), so CAD sees one smooth closed face with a seam edge rather
// than a face whose two ends merely touch.
Handle(Geom_BSplineSurface) gridSurface(const document::Surface& s) {
  const auto rows = static_cast<Standard_Integer>(s.grid.rows);
  const auto columns = static_cast<Standard_Integer>(s.grid.columns);
  const auto at = [&](Standard_Integer i, Standard_Integer j) {
    return toPnt(s.vertices[static_cast<std::size_t>(i) * static_cast<std::size_t>(columns) +
                            static_cast<std::size_t>(j)]);
  };
  if (rows >= 5 && columns >= 4 && rowsWrap(s)) {
    TColgp_Array2OfPnt ring(1, rows - 1, 1, columns);
    for (Standard_Integer i = 1; i < rows; ++i) {
      for (Standard_Integer j = 1; j <= columns; ++j) {
        ring.SetValue(i, j, at(i - 1, j - 1));
      }
    }
    if (Handle(Geom_BSplineSurface) closed = periodicGridSurface(ring); !closed.IsNull()) {
      return closed;
    }
  } else if (columns >= 5 && rows >= 4 && columnsWrap(s)) {
    TColgp_Array2OfPnt ring(1, columns - 1, 1, rows);
    for (Standard_Integer j = 1; j < columns; ++j) {
      for (Standard_Integer i = 1; i <= rows; ++i) {
        ring.SetValue(j, i, at(rows - i, j - 1));
      }
    }
    if (Handle(Geom_BSplineSurface) closed = periodicGridSurface(ring); !closed.IsNull()) {
      return closed;
    }
  }
  TColgp_Array2OfPnt grid(1, rows, 1, columns);
  for (Standard_Integer i = 1; i <= rows; ++i) {
    for (Standard_Integer j = 1; j <= columns; ++j) {
      grid.SetValue(i, j, at(i - 1, j - 1));
    }
  }
  return gridSurface(grid);
}

// A volume's hexahedra as a structured block: levels copies of its first surface's rows x
// columns grid, vertex (level, i, j) at level * rows * columns + i * columns + j, one cell per
// grid cell and level (the layout of tools/solid's swept volumes). Nullopt unless the hexahedra
// are exactly that block (every cell's corner set checked).
struct HexBlock {
  std::uint32_t levels = 0;
  std::uint32_t rows = 0;
  std::uint32_t columns = 0;
};

std::optional<HexBlock> hexBlockOf(const document::Document& doc, const document::Volume& v) {
  if (v.hex.empty() || v.surfaces.empty()) {
    return std::nullopt;
  }
  const document::Surface* surface = doc.findSurface(v.surfaces.front());
  if (surface == nullptr || !surface->grid.structured() || surface->grid.rows < 2 ||
      surface->grid.columns < 2) {
    return std::nullopt;
  }
  HexBlock b{0, surface->grid.rows, surface->grid.columns};
  const std::size_t layer = static_cast<std::size_t>(b.rows) * b.columns;
  if (v.hex.vertices.size() % layer != 0 || v.hex.vertices.size() / layer < 2) {
    return std::nullopt;
  }
  b.levels = static_cast<std::uint32_t>(v.hex.vertices.size() / layer);
  if (v.hex.cells.size() !=
      static_cast<std::size_t>(b.levels - 1) * (b.rows - 1) * (b.columns - 1)) {
    return std::nullopt;
  }
  std::size_t c = 0;
  for (std::uint32_t l = 0; l + 1 < b.levels; ++l) {
    for (std::uint32_t i = 0; i + 1 < b.rows; ++i) {
      for (std::uint32_t j = 0; j + 1 < b.columns; ++j) {
        std::array<std::uint32_t, 8> expected{};
        std::size_t k = 0;
        for (std::uint32_t dl = 0; dl < 2; ++dl) {
          for (std::uint32_t di = 0; di < 2; ++di) {
            for (std::uint32_t dj = 0; dj < 2; ++dj) {
              expected[k++] = static_cast<std::uint32_t>(
                  (l + dl) * layer + static_cast<std::size_t>(i + di) * b.columns + j + dj);
            }
          }
        }
        std::array<std::uint32_t, 8> cell = v.hex.cells[c++];
        std::sort(cell.begin(), cell.end());
        std::sort(expected.begin(), expected.end());
        if (cell != expected) {
          return std::nullopt;
        }
      }
    }
  }
  return b;
}

// True when the grid is collapsed to a curve: each of its rows, or each of its columns, is one
// point (within 1e-9). Such a side of a block has no face.
bool degenerate(const TColgp_Array2OfPnt& grid) {
  const auto collapsed = [&](bool alongRows) {
    const Standard_Integer outer = alongRows ? grid.ColLength() : grid.RowLength();
    const Standard_Integer inner = alongRows ? grid.RowLength() : grid.ColLength();
    for (Standard_Integer a = 1; a <= outer; ++a) {
      const gp_Pnt& first = alongRows ? grid.Value(a, 1) : grid.Value(1, a);
      for (Standard_Integer b = 2; b <= inner; ++b) {
        if (first.Distance(alongRows ? grid.Value(a, b) : grid.Value(b, a)) > 1e-9) {
          return false;
        }
      }
    }
    return true;
  };
  return collapsed(true) || collapsed(false);
}

// The grid of one boundary side of a block: `outer` x `inner` points, point(a, b) for a in
// [0, outer), b in [0, inner).
template <typename PointAt>
TColgp_Array2OfPnt sideGrid(std::uint32_t outer, std::uint32_t inner, PointAt point) {
  TColgp_Array2OfPnt g(1, static_cast<Standard_Integer>(outer), 1,
                       static_cast<Standard_Integer>(inner));
  for (std::uint32_t a = 0; a < outer; ++a) {
    for (std::uint32_t b = 0; b < inner; ++b) {
      g.SetValue(static_cast<Standard_Integer>(a + 1), static_cast<Standard_Integer>(b + 1),
                 point(a, b));
    }
  }
  return g;
}

// The structured block's boundary as B-spline faces (its bottom and top levels and its four
// sides, each interpolating its grid), sewn into a closed, outward-oriented solid; `faces` counts
// them. Nullopt when the faces do not close (then the volume is written as triangle faces).
std::optional<TopoDS_Solid> bsplineSolid(const document::Volume& v, const HexBlock& b,
                                         std::size_t& faces) {
  const auto at = [&](std::uint32_t l, std::uint32_t i, std::uint32_t j) {
    return toPnt(v.hex.vertices[(static_cast<std::size_t>(l) * b.rows + i) * b.columns + j]);
  };
  std::vector<TColgp_Array2OfPnt> grids;
  for (const std::uint32_t l : {0U, b.levels - 1}) {  // bottom and top: rows x columns
    grids.push_back(
        sideGrid(b.rows, b.columns, [&](std::uint32_t i, std::uint32_t j) { return at(l, i, j); }));
  }
  for (const std::uint32_t i : {0U, b.rows - 1}) {  // sides along the columns: levels x columns
    grids.push_back(sideGrid(b.levels, b.columns,
                             [&](std::uint32_t l, std::uint32_t j) { return at(l, i, j); }));
  }
  for (const std::uint32_t j : {0U, b.columns - 1}) {  // sides along the rows: levels x rows
    grids.push_back(
        sideGrid(b.levels, b.rows, [&](std::uint32_t l, std::uint32_t i) { return at(l, i, j); }));
  }
  try {
    BRepBuilderAPI_Sewing sewing(1e-6);
    std::size_t added = 0;
    for (const TColgp_Array2OfPnt& g : grids) {
      if (degenerate(g)) {
        continue;
      }
      BRepBuilderAPI_MakeFace face(gridSurface(g), 1e-7);
      if (!face.IsDone()) {
        return std::nullopt;
      }
      sewing.Add(face.Face());
      ++added;
    }
    sewing.Perform();
    const TopoDS_Shape sewn = sewing.SewedShape();
    TopExp_Explorer shells(sewn, TopAbs_SHELL);
    if (!shells.More()) {
      return std::nullopt;
    }
    const TopoDS_Shell shell = TopoDS::Shell(shells.Current());
    shells.Next();
    if (shells.More() || !BRep_Tool::IsClosed(shell)) {
      return std::nullopt;
    }
    TopoDS_Solid solid;
    BRep_Builder builder;
    builder.MakeSolid(solid);
    builder.Add(solid, shell);
    if (!BRepLib::OrientClosedSolid(solid)) {
      return std::nullopt;
    }
    faces += added;
    return solid;
  } catch (const Standard_Failure&) {
    return std::nullopt;
  }
}

// Planar triangle faces sharing their vertices and edges, in one shell; degenerate triangles
// (area below 1e-20) are skipped. Returns the number of faces.
std::size_t addTriangleShell(const std::vector<Vec3>& vertices, const std::vector<Vec3i>& triangles,
                             bool solid, BRep_Builder& builder, TopoDS_Compound& into) {
  std::vector<TopoDS_Vertex> corners(vertices.size());
  std::map<std::pair<int, int>, TopoDS_Edge> edges;
  const auto vertex = [&](int i) -> const TopoDS_Vertex& {
    TopoDS_Vertex& v = corners[static_cast<std::size_t>(i)];
    if (v.IsNull()) {
      v = BRepBuilderAPI_MakeVertex(toPnt(vertices[static_cast<std::size_t>(i)]));
    }
    return v;
  };
  const auto edge = [&](int a, int b) {
    const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
    auto it = edges.find(key);
    if (it == edges.end()) {
      it = edges.emplace(key, BRepBuilderAPI_MakeEdge(vertex(key.first), vertex(key.second)).Edge())
               .first;
    }
    return it->second;
  };
  TopoDS_Shell shell;
  builder.MakeShell(shell);
  std::size_t faces = 0;
  for (const Vec3i& t : triangles) {
    const Vec3& a = vertices[static_cast<std::size_t>(t[0])];
    const Vec3 normal = (vertices[static_cast<std::size_t>(t[1])] - a)
                            .cross(vertices[static_cast<std::size_t>(t[2])] - a);
    if (normal.norm() < 1e-20 || t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      continue;
    }
    try {
      BRepBuilderAPI_MakeWire wire(edge(t[0], t[1]), edge(t[1], t[2]), edge(t[2], t[0]));
      if (!wire.IsDone()) {
        continue;
      }
      const gp_Pln plane(toPnt(a), gp_Dir(normal.x(), normal.y(), normal.z()));
      BRepBuilderAPI_MakeFace face(plane, wire.Wire(), Standard_True);
      if (face.IsDone()) {
        builder.Add(shell, face.Face());
        ++faces;
      }
    } catch (const Standard_Failure&) {  // a sliver OpenCASCADE refuses: left out
    }
  }
  if (faces == 0) {
    return 0;
  }
  if (solid) {
    shell.Closed(Standard_True);
    TopoDS_Solid s;
    builder.MakeSolid(s);
    builder.Add(s, shell);
    builder.Add(into, s);
  } else {
    builder.Add(into, shell);
  }
  return faces;
}

// The document's CAD shapes in one compound.
TopoDS_Compound cadShape(const document::Document& doc, const CadOptions& options,
                         CadContents& contents) {
  BRep_Builder builder;
  TopoDS_Compound compound;
  builder.MakeCompound(compound);
  std::size_t sceneMeshes = 0;
  for (const document::Layer& layer : doc.layers) {
    sceneMeshes += layer.meshes.size();
    for (const document::Curve& c : layer.curves) {
      const Handle(Geom_BSplineCurve) spline = curveSpline(c, options.curveTolerance);
      if (spline.IsNull()) {
        continue;
      }
      BRepBuilderAPI_MakeEdge edge(spline);
      if (!edge.IsDone()) {
        throw Error("CAD export: curve " + c.id + ": OpenCASCADE cannot make an edge of it");
      }
      builder.Add(compound, edge.Edge());
      ++contents.bsplineCurves;
    }
    for (const document::Surface& s : layer.surfaces) {
      if (s.grid.structured()) {
        BRepBuilderAPI_MakeFace face(gridSurface(s), 1e-7);
        if (!face.IsDone()) {
          throw Error("CAD export: surface " + s.id + ": OpenCASCADE cannot make a face of it");
        }
        builder.Add(compound, face.Face());
        ++contents.bsplineSurfaces;
      } else if (options.triangleFaces) {
        contents.triangleFaces +=
            addTriangleShell(s.vertices, s.triangles, false, builder, compound);
      }
    }
    for (const document::Volume& v : layer.volumes) {
      if (const std::optional<HexBlock> block = v.closed ? hexBlockOf(doc, v) : std::nullopt) {
        if (auto solid = bsplineSolid(v, *block, contents.bsplineSolidFaces)) {
          builder.Add(compound, *solid);
          ++contents.bsplineSolids;
          continue;
        }
      }
      if (options.triangleFaces) {
        contents.triangleFaces +=
            addTriangleShell(v.vertices, v.triangles, v.closed, builder, compound);
      }
    }
  }
  if (contents.bsplineCurves + contents.bsplineSurfaces + contents.triangleFaces +
          contents.bsplineSolids ==
      0) {
    throw InputError("CAD export: expected curves, surfaces or volumes, found none (" +
                     std::to_string(sceneMeshes) + " scene mesh(es), which CAD export leaves out)");
  }
  return compound;
}

// An OpenCASCADE exception's message, or its type's name when it has none.
std::string failureText(const Standard_Failure& e) {
  const char* message = e.GetMessageString();
  if (message != nullptr && *message != '\0') {
    return message;
  }
  return e.DynamicType()->Name();
}

// OpenCASCADE's static parameters are process-wide: one export at a time.
std::mutex& cadMutex() {
  static std::mutex m;
  return m;
}

// OpenCASCADE reports its translation statistics on standard output: silenced while it exports
// (under cadMutex), its printers restored afterwards.
class QuietMessages {
 public:
  QuietMessages() : saved_(Message::DefaultMessenger()->Printers()) {
    Message::DefaultMessenger()->ChangePrinters().Clear();
  }
  ~QuietMessages() { Message::DefaultMessenger()->ChangePrinters() = saved_; }
  QuietMessages(const QuietMessages&) = delete;
  QuietMessages& operator=(const QuietMessages&) = delete;
  QuietMessages(QuietMessages&&) = delete;
  QuietMessages& operator=(QuietMessages&&) = delete;

 private:
  Message_SequenceOfPrinters saved_;
};

// The header's fixed time stamp: exports are functions of the document, not of the clock.
constexpr const char* kTimeStamp = "2000-01-01T00:00:00";

// The IGES global section's dates (15Hyyyymmdd.hhnnss) set to kIgesDate: OpenCASCADE stamps the
// "last change" date with the clock when it writes. Lines are 80 columns, 'G' in column 73.
void fixIgesDates(std::string& text) {
  constexpr std::string_view kIgesDate = "15H20000101.000000";
  std::size_t line = 0;
  while (line < text.size()) {
    const std::size_t end = std::min(text.find('\n', line), text.size());
    if (end - line >= 73 && text[line + 72] == 'G') {
      for (std::size_t at = text.find("15H", line); at != std::string::npos && at + 18 <= end;
           at = text.find("15H", at + 1)) {
        bool date = text[at + 11] == '.';
        for (std::size_t k = 3; k < 18; ++k) {
          date = date && (k == 11 || std::isdigit(static_cast<unsigned char>(text[at + k])) != 0);
        }
        if (date) {
          text.replace(at, kIgesDate.size(), kIgesDate);
        }
      }
    }
    line = end + 1;
  }
}

}  // namespace

std::string stepBytes(const document::Document& doc, const CadOptions& options,
                      CadContents* contents) {
  const std::lock_guard<std::mutex> lock(cadMutex());
  const QuietMessages quiet;
  CadContents counted;
  try {
    const TopoDS_Compound shape = cadShape(doc, options, counted);
    STEPControl_Controller::Init();
    STEPControl_Writer writer;
    Interface_Static::SetCVal("write.step.schema", "AP214IS");
    Interface_Static::SetCVal("write.step.product.name", "Skein model");
    Interface_Static::SetIVal("write.step.assembly", 0);  // one product: names stay the same
    if (writer.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone) {
      throw Error("STEP export: OpenCASCADE could not translate the model");
    }
    const Handle(StepData_StepModel) model = writer.Model();
    // OpenCASCADE numbers its products per process ("Skein model 2"): named plainly instead.
    const Handle(TCollection_HAsciiString) productName =
        new TCollection_HAsciiString("Skein model");
    for (Standard_Integer i = 1; i <= model->NbEntities(); ++i) {
      const Handle(StepBasic_Product) product =
          Handle(StepBasic_Product)::DownCast(model->Value(i));
      if (!product.IsNull()) {
        product->SetId(productName);
        product->SetName(productName);
      }
    }
    APIHeaderSection_MakeHeader header(model);
    header.SetTimeStamp(new TCollection_HAsciiString(kTimeStamp));
    header.SetOriginatingSystem(new TCollection_HAsciiString("Skein"));
    header.SetName(new TCollection_HAsciiString("Skein model"));
    const Handle(StepData_Protocol) protocol =
        Handle(StepData_Protocol)::DownCast(writer.WS()->Protocol());
    if (protocol.IsNull()) {
      throw Error("STEP export: OpenCASCADE has no STEP protocol");
    }
    StepData_StepWriter out(model);
    out.SendModel(protocol);
    std::ostringstream text;
    if (!out.Print(text)) {
      throw Error("STEP export: OpenCASCADE could not write the model");
    }
    if (contents != nullptr) {
      *contents = counted;
    }
    return text.str();
  } catch (const Standard_Failure& e) {
    throw Error("STEP export: OpenCASCADE failed: " + failureText(e));
  }
}

std::string igesBytes(const document::Document& doc, const CadOptions& options,
                      CadContents* contents) {
  const std::lock_guard<std::mutex> lock(cadMutex());
  const QuietMessages quiet;
  CadContents counted;
  try {
    const TopoDS_Compound shape = cadShape(doc, options, counted);
    IGESControl_Controller::Init();
    Interface_Static::SetIVal("write.iges.brep.mode", 0);  // faces: 144 trimmed B-spline surfaces
    IGESControl_Writer writer("MM", 0);
    if (!writer.AddShape(shape)) {
      throw Error("IGES export: OpenCASCADE could not translate the model");
    }
    writer.ComputeModel();
    IGESData_GlobalSection global = writer.Model()->GlobalSection();
    const Handle(TCollection_HAsciiString) date =
        IGESData_GlobalSection::NewDateString(2000, 1, 1, 0, 0, 0);
    global.SetDate(date);
    global.SetSystemId(new TCollection_HAsciiString("Skein"));
    global.SetAuthorName(new TCollection_HAsciiString("Skein"));
    writer.Model()->SetGlobalSection(global);
    std::ostringstream text;
    if (!writer.Write(text)) {
      throw Error("IGES export: OpenCASCADE could not write the model");
    }
    if (contents != nullptr) {
      *contents = counted;
    }
    std::string bytes = text.str();
    fixIgesDates(bytes);
    return bytes;
  } catch (const Standard_Failure& e) {
    throw Error("IGES export: OpenCASCADE failed: " + failureText(e));
  }
}

}  // namespace skein::io
