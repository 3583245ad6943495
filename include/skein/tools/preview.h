#pragma once
// What a tool shows while a stroke is being drawn: polylines with roles, the items the stroke
// would change or delete, patches about to form, and a line of text.

#include "skein/document/document.h"
#include "skein/geometry/bspline.h"
#include "skein/types.h"

#include <string>
#include <vector>

namespace skein::tools {

// How a preview polyline is drawn.
enum class PreviewRole {
  Result,        // the curve the stroke would make
  Construction,  // helper geometry of the method (epipolar lines, receding lines, a mirror)
  Guide,         // the sketch surface (a plane's grid), drawn faintly and hidden behind meshes
};

// A world-space polyline of a preview.
struct PreviewCurve {
  Polyline3 points;
  PreviewRole role = PreviewRole::Result;

  bool operator==(const PreviewCurve&) const = default;
};

// A triangulated patch the stroke would make (a loop about to close), world space.
struct PreviewPatch {
  std::vector<Vec3> vertices;
  std::vector<Vec3i> triangles;

  bool operator==(const PreviewPatch&) const = default;
};

struct Preview {
  std::vector<PreviewCurve> curves;
  std::vector<document::Id> changes;  // items the stroke would replace (oversketch, join)
  std::vector<document::Id> deletes;  // items it would remove (scratch-out)
  std::vector<PreviewPatch> patches;
  // Closed pixel polylines (first point repeated at the end) of loops the stroke would close,
  // in the preview camera's pixels (solid::loopPreview), drawn over the view.
  std::vector<geometry::Polyline2> loops;
  std::vector<Vec3> markers;  // world points to mark (where curves cross the sketch surface)
  std::string message;        // what would happen, for the status line ("trim c3"); may be empty

  bool operator==(const Preview&) const = default;
  // The points of every curve of this role, in order (for drawing and tests).
  std::vector<Polyline3> curvesOf(PreviewRole role) const;
};

}  // namespace skein::tools
