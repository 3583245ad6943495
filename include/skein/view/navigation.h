#pragma once
// Camera navigation as pure functions: trackball tumble, orbit, pan, dolly and dolly-zoom around
// the camera's target, in response to pointer motion in pixels (ILoveSketch, "Space Navigation":
// tumble by a virtual trackball, perspective changed by a dolly-zoom that keeps the object's size).
// The app turns mouse drags into these; the results become camera events.

#include "skein/view/camera.h"

namespace skein::view {

struct NavigationOptions {
  double orbitDegreesPerPixel = 0.3;  // trackball-like turn rate
  double zoomPerStep = 0.9;           // distance factor per scroll step (< 1 zooms in)
  double minPitchDegrees = 1.0;       // keep the view direction this far from the up axis
  // Virtual trackball radius as a fraction of half the smaller viewport side (Bell's trackball:
  // a sphere of this radius about the viewport centre, a hyperbolic sheet beyond r / sqrt 2).
  double trackballRadius = 0.8;
  double dollyZoomPerPixel = 0.0035;  // dolly-zoom: fov factor exp(-rate * dy), ~ x2 per 200 px up
  double minFovDeg = 2.0;             // dolly-zoom keeps the vertical fov within these, degrees
  double maxFovDeg = 120.0;
};

// Turns the eye around the target: dx pixels about the world up axis (camera.up), dy pixels about
// the camera's right axis; the pitch stays within minPitchDegrees of the poles.
Camera orbit(const Camera& camera, double dxPixels, double dyPixels,
             const NavigationOptions& options = {});

// The point of Bell's virtual trackball under a pixel, in camera coordinates (x right, y up, z
// towards the viewer) in units of the trackball radius: on the unit sphere within 1 / sqrt 2 of
// the viewport centre, on the hyperbolic sheet z = 1 / (2 |(x, y)|) beyond (continuous there).
Vec3 trackballPoint(const Camera& camera, const Vec2& pixel, const NavigationOptions& options = {});

// The trackball tumble of a drag from pixel p0 to p1: the scene turns about the target by the
// rotation taking trackballPoint(p0) to trackballPoint(p1) (axis p0 x p1, angle between them),
// so the camera turns rigidly (eye and up) by its inverse. `up` becomes the camera's true up,
// turned with it (it may roll, as a trackball does; always orthogonal to the view). A drag of
// zero length, or a degenerate turn, returns the camera unchanged.
Camera trackball(const Camera& camera, const Vec2& fromPixel, const Vec2& toPixel,
                 const NavigationOptions& options = {});

// Dolly-zoom: sets the vertical fov to fovYDeg (clamped to [minFovDeg, maxFovDeg]) and moves the
// eye along the view line so that distance * tan(fov / 2) stays the same: the plane through the
// target facing the camera keeps its size on screen while the perspective changes. Target, up
// and viewport are kept. An orthographic camera (no perspective to change) is returned unchanged.
Camera dollyZoom(const Camera& camera, double fovYDeg, const NavigationOptions& options = {});

// Dolly-zoom of a vertical drag of dyPixels (y down): fov * exp(-dollyZoomPerPixel * dy), so
// dragging up widens the fov (more perspective, the eye closer).
Camera dollyZoomDrag(const Camera& camera, double dyPixels, const NavigationOptions& options = {});

// Moves eye and target so that the point under the cursor at the target's depth follows it.
Camera pan(const Camera& camera, double dxPixels, double dyPixels);

// Moves the eye towards the target by zoomPerStep^steps (perspective), or scales the
// orthographic height by the same factor; the distance (height) stays within [1e-6, 1e9].
Camera dolly(const Camera& camera, double steps, const NavigationOptions& options = {});

}  // namespace skein::view
