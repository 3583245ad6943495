#pragma once
// STEP and IGES through OpenCASCADE (its headers stay in src/io/cad_export.cpp).

#include "skein/document/document.h"

#include <string>

namespace skein::io {

// What goes into a CAD file, and how.
struct CadOptions {
  // Curves with no exact B-spline (engine data "ink.spline") are fitted through their polyline
  // (GeomAPI_PointsToBSpline, degree 3-8, C2) within this distance, in world units.
  double curveTolerance = 1e-4;
  // Unstructured surfaces and volumes (no PatchGrid) as planar triangle faces (a volume as one
  // shell); false leaves them out.
  bool triangleFaces = true;
};

// The counts of what a CAD export wrote.
struct CadContents {
  std::size_t bsplineCurves = 0;      // curves
  std::size_t bsplineSurfaces = 0;    // structured patches
  std::size_t triangleFaces = 0;      // planar faces of unstructured surfaces and volumes
  std::size_t bsplineSolids = 0;      // closed volumes whose hexahedra are a structured block
  std::size_t bsplineSolidFaces = 0;  // their B-spline boundary faces
};

// The document's curves as B-spline curves (exact from "ink.spline" when a curve has one, fitted
// otherwise), its structured surfaces as B-spline surfaces interpolating the grid
// (GeomAPI_PointsToBSplineSurface, bicubic, uniform parameters), and its closed volumes whose
// hexahedra are a structured block over their first surface's grid (tools/solid's swept volumes)
// as solids bounded by B-spline faces (the block's bottom, top and four sides, sewn; a side
// collapsed to a curve has no face); other volumes and surfaces as triangle faces (options), in
// STEP AP214 (`step`) or IGES 5.3
// (`iges`, faces mode). Scene meshes are left out. The header carries no wall-clock time, so the
// bytes are a function of the document. Throws InputError when there is nothing to write, Error
// when OpenCASCADE fails.
std::string stepBytes(const document::Document& doc, const CadOptions& options = {},
                      CadContents* contents = nullptr);
std::string igesBytes(const document::Document& doc, const CadOptions& options = {},
                      CadContents* contents = nullptr);

}  // namespace skein::io
