#pragma once
// The OpenGL 3.3 core renderer of a sketch: scene meshes, sketched surfaces, volumes and curves,
// and the in-progress overlay. The app draws with it into its window, the CLI into PNG files.

#include "skein/document/document.h"
#include "skein/mesh/triangle_mesh.h"
#include "skein/render/image.h"
#include "skein/render/render_style.h"
#include "skein/types.h"
#include "skein/view/camera.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace skein::render {

// World polylines drawn in one colour like curves (depth-tested, over the document's curves):
// the wet curve in its drying colour, its faint stroke curves.
struct TintedCurves {
  std::vector<Polyline3> lines;
  Color color{0.0f, 0.0f, 0.0f, 1.0f};
};

// World triangles drawn translucent in one colour (lit like surfaces, hidden behind meshes,
// writing no depth): the active sketch surface's fill.
struct TintedSurface {
  mesh::TriangleMesh mesh;
  Color color{0.0f, 0.0f, 0.0f, 1.0f};  // alpha = opacity
};

// Transient things drawn over the document while the user works.
struct Overlay {
  std::vector<TintedCurves> tinted;  // drawn after the curves, in order
  std::vector<Polyline3> guides;  // world polylines in the guide colour (the sketch plane's grid),
                                  // hidden behind meshes
  // The guides' opacity instead of the style's guide alpha (the sketch surface's sketchability).
  std::optional<float> guideOpacity;
  std::vector<TintedSurface> fills;          // drawn after the document's surfaces, in order
  std::vector<Polyline3> previewCurves;      // world polylines in the preview colour, never hidden
  std::vector<std::vector<Vec2>> strokes2d;  // viewport-pixel polylines (y down), drawn on top
  // Viewport-pixel polylines (y down) of loops about to close, drawn on top of the strokes in the
  // style's loopColor (Preview::loops).
  std::vector<std::vector<Vec2>> loops2d;
  std::vector<document::Id> hiddenItems;  // curves, surfaces, volumes not to draw (other pages)
};

class Renderer {
 public:
  // Compiles the shaders. Requires a current OpenGL 3.3 core context that stays current for every
  // later call, destructor included. Throws Error without one, or with the log of a bad shader.
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws a frame into the bound framebuffer over glViewport(0, 0, camera.width, camera.height):
  // clears it to the background, then draws the scene (meshes, surfaces and volumes, curves),
  // then the overlay over it (fills, guides, tinted curves, previews, strokes, loops). Scene
  // meshes are uploaded once and kept while their TriangleMesh is alive. With the camera's
  // default clip range, near/far are fitted to what is drawn. Resets the GL state it uses to the
  // GL defaults afterwards (see renderer.cpp); the viewport stays set.
  void draw(const document::Document& doc, const view::Camera& camera, const RenderStyle& style,
            const Overlay& overlay = {});
  // As draw(), the same picture, but the scene is kept offscreen (colour, depth and stencil) and
  // drawn again only when `revision` (which must change whenever `doc` does), the camera, the
  // style, overlay.hiddenItems, the target's sample count or the fitted depth range (the overlay
  // outgrew it) changed since the last call; otherwise it is copied into the bound framebuffer
  // and only the overlay is drawn over it. A frame while a stroke is drawn then costs the copy
  // and the overlay, whatever the scene's size. Falls back to draw() where the copy is refused.
  void drawCached(const document::Document& doc, std::uint64_t revision, const view::Camera& camera,
                  const RenderStyle& style, const Overlay& overlay = {});
  // Drops the kept scene and the window's picture (drawKept() then shows the background), e.g.
  // when frames are drawn with draw() for a while and it would be stale.
  void forgetKeptScene();
  // How many times drawCached() has drawn the scene (not copied it).
  std::size_t sceneDraws() const;
  // From now on, scene meshes of more than `triangles` triangles are drawn by a decimated
  // stand-in of at most that many (mesh::decimate), made in the background on first need: the
  // full mesh is drawn until it is ready, and while it has no ambient occlusion of its own. 0
  // (the default) draws the full meshes. For the frames while the view moves on a big scene.
  void setStandIns(std::size_t triangles);
  // True when stand-ins are wanted and one is ready (the next frames draw it).
  bool drawsStandIns() const;

  // Draws the scene drawCached() keeps (its last scene, without the overlay) into the bound
  // framebuffer's (0, 0)-(width, height), else the window's picture (keepWindowPicture) of that
  // size, else the style's background, and `strokes` (viewport pixels, y down) over it in the
  // stroke colour: the frames while the document cannot be read (it is being changed on another
  // thread) show the scene as it was and the strokes drawn meanwhile. True when the kept scene
  // (or the window's picture) was drawn.
  bool drawKept(const std::vector<std::vector<Vec2>>& strokes, const RenderStyle& style, int width,
                int height);
  // Copies what the window shows (the default framebuffer's front buffer, the last frame
  // presented) at (0, 0)-(width, height): drawKept() shows it when no scene is kept at that size,
  // so that on a scene drawn in full each frame (none kept) the frames while the document is busy
  // still show the scene as it was. False when the copy is refused (no window: a headless
  // context), keeping nothing. Leaves framebuffer 0 bound.
  bool keepWindowPicture(int width, int height);
  // Ambient occlusion computed in the background (the app): the meshes are drawn without it
  // until it is ready, and drawCached() draws the scene again then. Off by default: draw()
  // waits for it (a picture to write).
  void setOcclusionInBackground(bool on);
  // True while an ambient occlusion started for the scene last drawn is not yet uploaded.
  bool occlusionPending() const;

  // Number of scene meshes that currently have GPU buffers.
  std::size_t cachedMeshCount() const;

  struct Impl;  // renderer.cpp's (GL types stay out of this header)

 private:
  std::unique_ptr<Impl> impl_;
};

// Reads the colour of the bound GL_READ_FRAMEBUFFER (0, 0)-(width, height) into an Image, top
// row first. Requires a current context; throws Error when the read-back fails.
Image readFramebuffer(int width, int height);

// Renders one picture offscreen in a HeadlessContext of the camera's viewport size. Throws Error
// when no headless OpenGL context can be made.
Image renderToImage(const document::Document& doc, const view::Camera& camera,
                    const RenderStyle& style = {}, const Overlay& overlay = {});

}  // namespace skein::render
