#pragma once
// How the renderer draws a document: colours, line width and which kinds of items are shown.

#include <array>

namespace skein::render {

// An RGBA colour: sRGB-encoded components in [0, 1], alpha = opacity.
using Color = std::array<float, 4>;

struct RenderStyle {
  Color background{0.94f, 0.93f, 0.91f, 1.0f};    // light warm grey, like paper
  Color meshColor{0.66f, 0.68f, 0.71f, 1.0f};     // soft grey of scene meshes, lit; always opaque
  Color curveColor{0.09f, 0.12f, 0.26f, 1.0f};    // dark ink blue of sketched curves
  float curveWidth = 3.0f;                        // pixels; curves, previews and strokes
  Color previewColor{0.96f, 0.49f, 0.09f, 1.0f};  // orange: the curve a stroke would make
  Color strokeColor{0.27f, 0.38f, 0.66f, 1.0f};   // lighter blue: the 2D stroke being drawn
  Color loopColor{0.05f, 0.60f, 0.32f, 1.0f};     // green: the 2D loop a stroke would close
  Color patchPreviewColor{0.20f, 0.72f, 0.40f, 0.35f};  // translucent green: its patch
  Color guideColor{0.30f, 0.45f, 0.80f, 0.35f};    // faint blue: the active sketch plane's grid
  float guideWidth = 1.5f;                         // pixels
  Color surfaceColor{0.55f, 0.75f, 0.96f, 0.45f};  // translucent light blue: surfaces, volumes
  float hiddenCurveAlpha = 0.4f;  // opacity of curve parts hidden behind meshes; 0: not drawn
  float hiddenCurveDash = 12.0f;  // pixels: dash period of hidden curve parts (half drawn); 0 solid
  // How much ambient occlusion darkens scene meshes (Skippy's depth cue): 0 = none (not computed),
  // 1 = fully; computed once per mesh on the CPU (scene::meshAmbientOcclusion).
  float ambientOcclusion = 0.7f;
  bool showMeshes = true;    // scene meshes
  bool showCurves = true;    // sketched curves (not previews or strokes, always drawn)
  bool showSurfaces = true;  // sketched surfaces and volumes

  bool operator==(const RenderStyle&) const = default;
};

}  // namespace skein::render
