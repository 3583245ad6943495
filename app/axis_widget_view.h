#pragma once
// What the app shows of the auto tool's axis widget (tools/gestures/axis_widget.h): the
// selection's widget (red, green and blue axis lines from the selected point, 3 px), the global
// axes at the world origin (always, paler and thinner, so that a span across them can pick a
// principal plane), and the chosen method's sketch surface and name. No GL: shapes in pixels
// for the app's 2D overlay, world polylines for the renderer's guides.

#include "paper_mode.h"

#include "skein/session/session.h"
#include "skein/view/camera.h"

#include <string>
#include <vector>

namespace skein::app {

// The widget lines (pixels of `camera`'s viewport) of the document's selection and of the global
// axes, with a dot at the selected point. Empty parts for widgets behind the eye.
PaperOverlay axisWidgetOverlay(const document::Document& doc, const view::Camera& camera);

// One line for the panel: "method: ortho_plane {...}" or "method: default".
std::string methodLabel(const document::Document& doc);

}  // namespace skein::app
