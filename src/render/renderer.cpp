// Passes of Renderer::draw(), in order:
//  1. opaque scene meshes: depth test and write;
//  2. surfaces and volumes: translucent, depth-tested against the meshes, no depth write;
//  3. curves, hidden parts: faint and dashed (by screen arc length), only where a mesh is in
//     front (depth test GREATER), each pixel at most once (stencil), so overlapping segment ends
//     do not add up;
//  4. curves, visible parts: depth-tested against the meshes, no depth write;
//  5. preview curves, then 2D strokes: no depth test.
// Lines are thick: a geometry shader turns each segment into a screen-space rectangle that
// covers its round-capped capsule (width + antialiasing margin), and the fragment shader keeps
// the capsule with an antialiased rim. Consecutive capsules overlap, so joins are round.
// Scene meshes are shaded with per-vertex ambient occlusion (scene::sceneAmbientOcclusion, each
// mesh occluded by all; computed when the set of scene meshes changes), Skippy's depth cue;
// vertex attribute 1 carries it (1 = open).
// Curves lie on meshes; to keep them visible there, line vertices are pulled towards the eye by
// depthPullPixels() pixel sizes, in view space so that their screen position does not change.
// (A slope-scaled polygon offset on the meshes instead lets back faces show through at edges.)
//
// GL state set by draw() and reset to the GL defaults at its end: depth test (off), depth func
// (LESS), depth mask (on), blending (off, func ONE/ZERO), stencil test (off, func ALWAYS, op
// KEEP, write mask all ones), program, vertex array and array buffer bindings (0). Scissor test
// and face culling are disabled at the start and left off. The viewport and the clear colour,
// depth and stencil values stay as draw() set them.

#include "skein/render/renderer.h"

#include "skein/error.h"
#include "skein/geometry/bounding_box.h"
#include "skein/mesh/decimate.h"
#include "skein/render/headless_context.h"
#include "skein/scene/ambient_occlusion.h"
#include "skein/scene/background.h"

#include <epoxy/gl.h>

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace skein::render {
namespace {

constexpr GLuint kAllBits = ~GLuint{0};

// How far curve vertices move towards the eye, in pixel sizes at their depth: the line's half
// width on faces tilted by up to 63 degrees (tan = 2), plus a pixel for the sag of chords.
double depthPullPixels(double halfWidth) {
  return 1.0 + 2.0 * halfWidth;
}

constexpr const char* kMeshVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in float occlusion;  // ambient occlusion's open share, 1 = open
uniform mat4 view;
uniform mat4 projection;
out vec3 viewPosition;
out float openShare;
void main() {
  vec4 p = view * vec4(position, 1.0);
  viewPosition = p.xyz;
  openShare = occlusion;
  gl_Position = projection * p;
}
)";

// Flat shading: the face normal from screen-space derivatives always faces the eye, so both
// sides of a face are lit by the headlight, darkened by the ambient occlusion. Lighting is done on
// linear colour.
constexpr const char* kMeshFragmentShader = R"(#version 330 core
in vec3 viewPosition;
in float openShare;
uniform vec4 color;
uniform bool orthographic;
uniform float occlusionStrength;
out vec4 fragColor;
void main() {
  vec3 normal = cross(dFdx(viewPosition), dFdy(viewPosition));
  float length2 = dot(normal, normal);
  normal = length2 > 0.0 ? normal * inversesqrt(length2) : vec3(0.0, 0.0, 1.0);
  vec3 toEye = orthographic ? vec3(0.0, 0.0, 1.0) : normalize(-viewPosition);
  float facing = abs(dot(normal, toEye));
  vec3 base = pow(color.rgb, vec3(2.2));
  float ao = mix(1.0, clamp(openShare, 0.0, 1.0), occlusionStrength);
  vec3 lit = (base * (0.12 + 0.88 * facing) + vec3(0.12 * pow(facing, 40.0))) * ao;
  fragColor = vec4(pow(lit, vec3(1.0 / 2.2)), color.a);
}
)";

constexpr const char* kLineVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in float arc;  // screen arc length from the line's start, pixels
out float vertexArc;
uniform mat4 view;
uniform mat4 projection;
uniform float depthScale;  // view-space scale about the eye (perspective depth pull)
uniform float depthShift;  // view-space shift towards the eye (orthographic depth pull)
void main() {
  vec4 p = view * vec4(position, 1.0);
  p.xyz *= depthScale;
  p.z += depthShift;
  vertexArc = arc;
  gl_Position = projection * p;
}
)";

constexpr const char* kLineGeometryShader = R"(#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 viewportSize;
uniform float halfWidth;
in float vertexArc[];
flat out vec2 segmentStart;  // window coordinates (pixels, y up) of the clipped segment
flat out vec2 segmentEnd;
flat out float arcStart;  // screen arc length at the clipped segment's ends
flat out float arcEnd;

vec2 start;
vec2 end;
float arcA;
float arcB;

vec2 toWindow(vec4 clip) { return (clip.xy / clip.w * 0.5 + 0.5) * viewportSize; }

// Emits a rectangle corner at a window position with the depth of the segment end `clip`.
void corner(vec2 window, vec4 clip) {
  segmentStart = start;
  segmentEnd = end;
  arcStart = arcA;
  arcEnd = arcB;
  gl_Position = vec4((window / viewportSize * 2.0 - 1.0) * clip.w, clip.z, clip.w);
  EmitVertex();
}

void main() {
  vec4 a = gl_in[0].gl_Position;
  vec4 b = gl_in[1].gl_Position;
  // Clip against the near plane (z = -w) so that both ends have a window position.
  float da = a.z + a.w;
  float db = b.z + b.w;
  if (da < 0.0 && db < 0.0) return;
  arcA = vertexArc[0];
  arcB = vertexArc[1];
  if (da < 0.0) {
    a = mix(a, b, da / (da - db));
    arcA = mix(arcA, arcB, da / (da - db));
  } else if (db < 0.0) {
    b = mix(b, a, db / (db - da));
    arcB = mix(arcB, arcA, db / (db - da));
  }
  start = toWindow(a);
  end = toWindow(b);
  vec2 along = end - start;
  float len = length(along);
  along = (len > 1e-4 ? along / len : vec2(1.0, 0.0)) * (halfWidth + 1.0);
  vec2 side = vec2(-along.y, along.x);
  corner(start - along + side, a);
  corner(start - along - side, a);
  corner(end + along + side, b);
  corner(end + along - side, b);
  EndPrimitive();
}
)";

// dashPeriod > 0: dashes of half the period along the line's screen arc length.
constexpr const char* kLineFragmentShader = R"(#version 330 core
flat in vec2 segmentStart;
flat in vec2 segmentEnd;
flat in float arcStart;
flat in float arcEnd;
uniform vec4 color;
uniform float halfWidth;
uniform float dashPeriod;
out vec4 fragColor;
void main() {
  vec2 ab = segmentEnd - segmentStart;
  vec2 ap = gl_FragCoord.xy - segmentStart;
  float t = clamp(dot(ap, ab) / max(dot(ab, ab), 1e-8), 0.0, 1.0);
  if (dashPeriod > 0.0 && fract(mix(arcStart, arcEnd, t) / dashPeriod) > 0.5) discard;
  float coverage = clamp(halfWidth + 0.5 - length(ap - t * ab), 0.0, 1.0);
  if (coverage <= 0.0) discard;
  fragColor = vec4(color.rgb, color.a * coverage);
}
)";

GLuint compileShader(GLenum stage, const char* source, const std::string& name) {
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    throw Error("OpenGL: expected the " + name + " shader to compile, found errors:\n" + log);
  }
  return shader;
}

// A linked shader program; the geometry stage is optional.
class Program {
 public:
  Program(const std::string& name, const char* vertex, const char* geometry, const char* fragment)
      : id_(glCreateProgram()) {
    std::vector<GLuint> shaders;
    try {
      shaders.push_back(compileShader(GL_VERTEX_SHADER, vertex, name + " vertex"));
      if (geometry != nullptr) {
        shaders.push_back(compileShader(GL_GEOMETRY_SHADER, geometry, name + " geometry"));
      }
      shaders.push_back(compileShader(GL_FRAGMENT_SHADER, fragment, name + " fragment"));
    } catch (...) {
      for (const GLuint shader : shaders) {
        glDeleteShader(shader);
      }
      glDeleteProgram(id_);
      throw;
    }
    for (const GLuint shader : shaders) {
      glAttachShader(id_, shader);
    }
    glLinkProgram(id_);
    for (const GLuint shader : shaders) {
      glDetachShader(id_, shader);
      glDeleteShader(shader);
    }
    GLint ok = GL_FALSE;
    glGetProgramiv(id_, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
      GLint length = 0;
      glGetProgramiv(id_, GL_INFO_LOG_LENGTH, &length);
      std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
      glGetProgramInfoLog(id_, length, nullptr, log.data());
      glDeleteProgram(id_);
      throw Error("OpenGL: expected the " + name + " program to link, found errors:\n" + log);
    }
  }
  ~Program() { glDeleteProgram(id_); }
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  void use() const { glUseProgram(id_); }
  // The following setters require use() first.
  void set(const char* name, const Eigen::Matrix4f& m) const {
    glUniformMatrix4fv(glGetUniformLocation(id_, name), 1, GL_FALSE, m.data());
  }
  void set(const char* name, const Color& c) const {
    glUniform4fv(glGetUniformLocation(id_, name), 1, c.data());
  }
  void set(const char* name, float x) const { glUniform1f(glGetUniformLocation(id_, name), x); }
  void set(const char* name, float x, float y) const {
    glUniform2f(glGetUniformLocation(id_, name), x, y);
  }
  void set(const char* name, bool b) const {
    glUniform1i(glGetUniformLocation(id_, name), b ? 1 : 0);
  }
  void setSampler(const char* name, int unit) const {
    glUniform1i(glGetUniformLocation(id_, name), unit);
  }

 private:
  GLuint id_;
};

// A vertex array of float3 positions (attribute 0), an optional float per vertex (attribute 1;
// without one, the generic value set by glVertexAttrib1f applies) and an optional uint32 index
// buffer.
class GeometryBuffer {
 public:
  GeometryBuffer() {
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glGenBuffers(1, &attributeVbo_);
    glGenBuffers(1, &ebo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
  }
  ~GeometryBuffer() {
    glDeleteVertexArrays(1, &vao_);
    glDeleteBuffers(1, &vbo_);
    glDeleteBuffers(1, &attributeVbo_);
    glDeleteBuffers(1, &ebo_);
  }
  GeometryBuffer(const GeometryBuffer&) = delete;
  GeometryBuffer& operator=(const GeometryBuffer&) = delete;

  // Replaces the contents; `usage` is GL_STATIC_DRAW or GL_STREAM_DRAW; `attribute` is empty or
  // has a value per vertex. Leaves the array bound.
  void upload(const std::vector<float>& positions, const std::vector<std::uint32_t>& indices,
              GLenum usage, const std::vector<float>& attribute = {}) {
    uploadAttribute(attribute, usage);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(positions.size() * sizeof(float)),
                 positions.data(), usage);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
                 usage);
    indexCount_ = static_cast<GLsizei>(indices.size());
  }
  // Replaces the per-vertex attribute alone (empty: none). Leaves the array bound.
  // NOLINTNEXTLINE(readability-make-member-function-const): it changes the GPU buffer
  void uploadAttribute(const std::vector<float>& attribute, GLenum usage) {
    glBindVertexArray(vao_);
    if (attribute.empty()) {
      glDisableVertexAttribArray(1);
      return;
    }
    glBindBuffer(GL_ARRAY_BUFFER, attributeVbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(attribute.size() * sizeof(float)),
                 attribute.data(), usage);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, sizeof(float), nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
  }
  void bind() const { glBindVertexArray(vao_); }
  // Draws the indexed triangles; requires bind().
  void drawTriangles() const {
    if (indexCount_ > 0) {
      glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
    }
  }

 private:
  GLuint vao_ = 0;
  GLuint vbo_ = 0;
  GLuint attributeVbo_ = 0;
  GLuint ebo_ = 0;
  GLsizei indexCount_ = 0;
};

// Triangles as float positions and indices; triangles with an index out of range are left out.
void appendTriangles(const std::vector<Vec3>& vertices, const std::vector<Vec3i>& triangles,
                     std::vector<float>& positions, std::vector<std::uint32_t>& indices,
                     geometry::BoundingBox& bounds) {
  const auto base = static_cast<std::uint32_t>(positions.size() / 3);
  for (const Vec3& v : vertices) {
    positions.insert(positions.end(), {static_cast<float>(v.x()), static_cast<float>(v.y()),
                                       static_cast<float>(v.z())});
    bounds.extend(v);
  }
  const auto count = static_cast<int>(vertices.size());
  for (const Vec3i& t : triangles) {
    if ((t.array() >= 0).all() && (t.array() < count).all()) {
      for (int k = 0; k < 3; ++k) {
        indices.push_back(base + static_cast<std::uint32_t>(t[k]));
      }
    }
  }
}

// The triangles of one overlay fill, in one colour.
struct FillGeometry {
  Color color{0.0f, 0.0f, 0.0f, 1.0f};
  std::vector<float> positions;
  std::vector<std::uint32_t> indices;
};

// A range of the line vertex buffer drawn as one polyline.
struct LineRun {
  GLint first = 0;
  GLsizei count = 0;
  GLenum mode = GL_LINE_STRIP;
  float width = 1.0f;  // times the line width in force (a curve's drawn pressure)
};

// The per-frame geometry besides the cached meshes.
struct FrameGeometry {
  std::vector<float> triangles;  // surfaces and volumes
  std::vector<std::uint32_t> triangleIndices;
  std::vector<float> lines;  // curves, previews and strokes, as runs into this buffer
  std::vector<float> arcs;   // per line vertex: screen arc length from its run's start, pixels
  const view::Camera* camera = nullptr;  // projects world lines for their arc lengths
  std::vector<LineRun> guides;
  std::vector<LineRun> curves;
  std::vector<LineRun> previews;
  std::vector<LineRun> strokes;
  std::vector<LineRun> loops;
  std::vector<std::pair<Color, std::vector<LineRun>>> tinted;
  geometry::BoundingBox bounds;  // of the 3D items to draw

  // Adds a polyline of Vec3 (world) or Vec2 (pixel, z = 0) points; a single point becomes a dot.
  template <typename Point>
  void addLine(const std::vector<Point>& points, bool closed, std::vector<LineRun>& runs,
               float width = 1.0f) {
    if (points.empty()) {
      return;
    }
    const auto first = static_cast<GLint>(lines.size() / 3);
    double arc = 0.0;
    std::optional<Vec2> previous;
    for (const Point& p : points) {
      const std::optional<Vec2> pixel = screenPosition(p);
      if (pixel && previous) {
        arc += (*pixel - *previous).norm();
      }
      previous = pixel ? pixel : previous;
      addVertex(p);
      arcs.push_back(static_cast<float>(arc));
    }
    if (points.size() == 1) {
      addVertex(points.front());
      arcs.push_back(0.0F);
      runs.push_back({first, 2, GL_LINES, width});
    } else {
      runs.push_back({first, static_cast<GLsizei>(points.size()),
                      closed ? GLenum{GL_LINE_LOOP} : GLenum{GL_LINE_STRIP}, width});
    }
  }

  // Where a point lands on the screen (pixels); none behind the eye.
  std::optional<Vec2> screenPosition(const Vec3& p) const {
    if (camera == nullptr ||
        (camera->projection == view::Projection::Perspective && camera->viewDepth(p) <= 1e-9)) {
      return std::nullopt;
    }
    return Vec2(camera->project(p).head<2>());
  }
  static std::optional<Vec2> screenPosition(const Vec2& p) { return p; }

  void addVertex(const Vec3& p) {
    lines.insert(lines.end(),
                 {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())});
    bounds.extend(p);
  }
  void addVertex(const Vec2& p) {
    lines.insert(lines.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f});
  }
};

// Draws the runs with the bound line program, each at `halfWidth` times its own width (set
// through `lines`' "halfWidth" uniform only for runs of another width).
void drawRuns(const std::vector<LineRun>& runs, const Program& lines, float halfWidth) {
  float scaled = 1.0f;
  for (const LineRun& run : runs) {
    if (run.width != scaled) {
      scaled = run.width;
      lines.set("halfWidth", halfWidth * scaled);
    }
    glDrawArrays(run.mode, run.first, run.count);
  }
  if (scaled != 1.0f) {
    lines.set("halfWidth", halfWidth);
  }
}

// The camera with near/far fitted to `bounds` when it has the default clip range, for depth
// precision; unchanged otherwise or when nothing lies in front of the eye. The near plane keeps
// a wide margin so that curves pulled towards the eye are not clipped.
view::Camera fitDepthRange(const view::Camera& camera, const geometry::BoundingBox& bounds) {
  const view::Camera defaults;
  if (bounds.empty() || camera.nearClip != defaults.nearClip ||
      camera.farClip != defaults.farClip) {
    return camera;
  }
  const double radius = 0.5 * bounds.diagonal();
  const double centre = camera.viewDepth(bounds.center());
  const double farClip = 1.05 * (centre + radius);
  if (!std::isfinite(farClip) || farClip <= 0.0) {
    return camera;
  }
  view::Camera fitted = camera;
  fitted.farClip = farClip;
  fitted.nearClip = std::max(0.5 * (centre - radius), 1e-4 * farClip);
  return fitted;
}

}  // namespace

struct Renderer::Impl {
  // GPU buffers of one scene mesh, valid while the mesh is alive.
  struct CachedMesh {
    std::weak_ptr<const mesh::TriangleMesh> mesh;
    GeometryBuffer buffer;
    geometry::BoundingBox bounds;
    bool occlusion = false;  // the buffer holds the mesh's ambient occlusion
  };

  Program meshProgram{"mesh", kMeshVertexShader, nullptr, kMeshFragmentShader};
  Program lineProgram{"line", kLineVertexShader, kLineGeometryShader, kLineFragmentShader};
  GeometryBuffer frameTriangles;
  GeometryBuffer frameLines;
  std::unordered_map<const mesh::TriangleMesh*, CachedMesh> meshCache;

  // Decimated stand-ins of big scene meshes (setStandIns), made in the background on first use.
  struct StandIn {
    std::weak_ptr<const mesh::TriangleMesh> of;
    std::shared_future<std::shared_ptr<const mesh::TriangleMesh>> mesh;
  };
  std::unordered_map<const mesh::TriangleMesh*, StandIn> standIns;
  std::size_t standInTriangles = 0;  // 0: full meshes

  // How many stand-ins are ready (when stand-ins are wanted), so a kept scene drawn before one
  // was ready is drawn again with it.
  std::size_t readyStandIns() const {
    if (standInTriangles == 0) {
      return 0;
    }
    std::size_t n = 0;
    for (const auto& [mesh, entry] : standIns) {
      n += entry.mesh.valid() &&
                   entry.mesh.wait_for(std::chrono::seconds(0)) == std::future_status::ready
               ? 1
               : 0;
    }
    return n;
  }

  // The stand-in of `mesh` when one is wanted and ready (null otherwise: the full mesh is
  // drawn); starts making it when none is under way.
  std::shared_ptr<const mesh::TriangleMesh> standInOf(
      const std::shared_ptr<const mesh::TriangleMesh>& mesh) {
    if (standInTriangles == 0 || mesh->triangles.size() <= standInTriangles) {
      return nullptr;
    }
    auto [it, inserted] = standIns.try_emplace(mesh.get());
    StandIn& entry = it->second;
    if (inserted || entry.of.expired()) {
      entry.of = mesh;
      const std::size_t target = standInTriangles;
      entry.mesh = std::async(std::launch::async,
                              [mesh, target]() -> std::shared_ptr<const mesh::TriangleMesh> {
                                try {
                                  return std::make_shared<const mesh::TriangleMesh>(
                                      mesh::decimate(*mesh, {target, 1.0, false}).mesh);
                                } catch (const InputError&) {
                                  return nullptr;  // one decimate refuses: drawn in full
                                }
                              })
                       .share();
    }
    if (entry.mesh.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
      return nullptr;
    }
    return entry.mesh.get();
  }

  // The scene meshes whose ambient occlusion the cached buffers hold, in draw order.
  std::vector<const mesh::TriangleMesh*> occlusionScene;

  // The cached buffers of `mesh`, uploaded on first use (or when the address was reused).
  CachedMesh& cached(const std::shared_ptr<const mesh::TriangleMesh>& mesh) {
    auto [it, inserted] = meshCache.try_emplace(mesh.get());
    CachedMesh& entry = it->second;
    if (inserted || entry.mesh.expired()) {
      std::vector<float> positions;
      std::vector<std::uint32_t> indices;
      entry.bounds = {};
      appendTriangles(mesh->vertices, mesh->triangles, positions, indices, entry.bounds);
      entry.buffer.upload(positions, indices, GL_STATIC_DRAW);
      entry.occlusion = false;
      entry.mesh = mesh;
    }
    return entry;
  }

  // Computes the ambient occlusion of the scene meshes (each occluded by all) when they changed
  // since the last time, and uploads it into their buffers. In the background (setOcclusion-
  // InBackground) the meshes are drawn open until it is ready; otherwise it is waited for.
  using Occlusion = std::vector<std::vector<float>>;
  struct OcclusionJob {
    std::vector<const mesh::TriangleMesh*> scene;
    std::shared_future<Occlusion> result;
  };
  std::optional<OcclusionJob> occlusionJob;
  std::vector<std::shared_future<Occlusion>> retiredOcclusion;  // replaced jobs still running
  bool occlusionInBackground = false;
  std::size_t occlusionUploads = 0;  // goes up with each upload (a kept scene is then redrawn)

  void updateOcclusion(const std::vector<std::shared_ptr<const mesh::TriangleMesh>>& sceneMeshes,
                       const std::vector<CachedMesh*>& entries) {
    std::vector<const mesh::TriangleMesh*> current;
    bool complete = true;
    for (std::size_t i = 0; i < sceneMeshes.size(); ++i) {
      current.push_back(sceneMeshes[i].get());
      complete = complete && entries[i]->occlusion;
    }
    if (complete && current == occlusionScene) {
      return;
    }
    std::erase_if(retiredOcclusion, [](const std::shared_future<Occlusion>& f) {
      return f.wait_for(std::chrono::seconds(0)) != std::future_status::timeout;  // or deferred
    });
    if (!occlusionJob || occlusionJob->scene != current) {
      if (occlusionJob) {
        retiredOcclusion.push_back(occlusionJob->result);
      }
      occlusionJob = OcclusionJob{current, {}};
      const bool background = occlusionInBackground;
      // The meshes held by the computation itself: a replaced job may outlive its scene.
      const auto compute = [meshes = sceneMeshes, background]() -> Occlusion {
        std::vector<const mesh::TriangleMesh*> all;
        for (const auto& m : meshes) {
          all.push_back(m.get());
        }
        Occlusion out(all.size());
        try {
          if (background) {  // a core left to the drawing thread
            scene::runLeavingOneCore([&] { out = scene::sceneAmbientOcclusion(all); });
          } else {
            out = scene::sceneAmbientOcclusion(all);
          }
        } catch (const InputError&) {
          // a mesh the ray scene refuses: drawn without
        }
        return out;
      };
      occlusionJob->result =
          std::async(background ? std::launch::async : std::launch::deferred, compute).share();
    }
    if (occlusionInBackground &&
        occlusionJob->result.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
      return;  // drawn open until it is ready
    }
    const Occlusion& open = occlusionJob->result.get();
    for (std::size_t i = 0; i < entries.size(); ++i) {
      entries[i]->buffer.uploadAttribute(open[i], GL_STATIC_DRAW);
      entries[i]->occlusion = true;
    }
    occlusionScene = current;
    occlusionJob.reset();
    ++occlusionUploads;
  }

  // True when an occlusion computed in the background is ready to upload.
  bool occlusionReady() const {
    return occlusionJob &&
           occlusionJob->result.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
  }

  void dropExpiredMeshes() {
    std::erase_if(meshCache, [](const auto& item) { return item.second.mesh.expired(); });
    std::erase_if(standIns, [](const auto& item) {
      return item.second.of.expired() &&
             item.second.mesh.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
    });
  }

  // The scene drawCached() keeps: drawn into its own framebuffer (colour, depth and stencil, as
  // many samples as the target) for one key and fitted camera.
  struct SceneKey {
    std::uint64_t revision = 0;
    view::Camera camera;
    RenderStyle style;
    std::vector<document::Id> hidden;
    GLint samples = 0;
    std::size_t standInTriangles = 0;
    std::size_t standInsReady = 0;  // a stand-in that became ready replaces its mesh
    std::size_t occlusionUploads = 0;
    bool occlusionReady = false;  // one computed in the background waits to be uploaded
    bool operator==(const SceneKey&) const = default;
  };
  struct KeptScene {
    SceneKey key;
    view::Camera fitted;
    geometry::BoundingBox bounds;  // of the scene's items, without the overlay
    bool valid = false;
    GLuint framebuffer = 0;
    GLuint colour = 0;
    GLuint depth = 0;
    int width = 0;
    int height = 0;
    GLint samples = -1;
  } scene;
  // What the window showed (keepWindowPicture): one sample a pixel, colour only.
  struct WindowPicture {
    bool valid = false;
    GLuint framebuffer = 0;
    GLuint colour = 0;
    int width = 0;
    int height = 0;
  } picture;
  std::size_t sceneDraws = 0;
  bool sceneBroken = false;  // the kept scene cannot be copied to the target: never again

  // Binds the kept scene's framebuffer for drawing, (re)made at this size and sample count;
  // false when it cannot be made (or copied, sceneBroken).
  bool sceneTarget(int width, int height, GLint samples) {
    if (sceneBroken) {
      return false;
    }
    KeptScene& k = scene;
    if (k.framebuffer == 0 || k.width != width || k.height != height || k.samples != samples) {
      if (k.framebuffer == 0) {
        glGenFramebuffers(1, &k.framebuffer);
        glGenRenderbuffers(1, &k.colour);
        glGenRenderbuffers(1, &k.depth);
      }
      glBindRenderbuffer(GL_RENDERBUFFER, k.colour);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
      glBindRenderbuffer(GL_RENDERBUFFER, k.depth);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, width,
                                       height);
      glBindRenderbuffer(GL_RENDERBUFFER, 0);
      glBindFramebuffer(GL_FRAMEBUFFER, k.framebuffer);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, k.colour);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                k.depth);
      k.width = width;
      k.height = height;
      k.samples = samples;
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        sceneBroken = true;
        return false;
      }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, k.framebuffer);
    return true;
  }

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    glDeleteFramebuffers(1, &scene.framebuffer);
    glDeleteRenderbuffers(1, &scene.colour);
    glDeleteRenderbuffers(1, &scene.depth);
    glDeleteFramebuffers(1, &picture.framebuffer);
    glDeleteRenderbuffers(1, &picture.colour);
  }
};

Renderer::Renderer() {
  const int version = epoxy_gl_version();
  if (version == 0) {
    throw Error("Renderer: expected a current OpenGL 3.3 core context, found no current context");
  }
  if (version < 33 || !epoxy_is_desktop_gl()) {
    throw Error("Renderer: expected a current OpenGL 3.3 core context, found OpenGL " +
                std::string(epoxy_is_desktop_gl() ? "" : "ES ") + std::to_string(version / 10) +
                "." + std::to_string(version % 10));
  }
  impl_ = std::make_unique<Impl>();
}

Renderer::~Renderer() = default;

std::size_t Renderer::cachedMeshCount() const {
  return impl_->meshCache.size();
}

bool Renderer::drawKept(const std::vector<std::vector<Vec2>>& strokes, const RenderStyle& style,
                        int width, int height) {
  Impl& impl = *impl_;
  GLint target = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLES, &samples);
  const Impl::KeptScene& k = impl.scene;
  bool kept = k.valid && k.width == width && k.height == height && k.samples == samples;
  glViewport(0, 0, width, height);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  // Copies `source`'s colour into the target; false when the copy is refused.
  const auto copyFrom = [&](GLuint source) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(target));
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
    return glGetError() == GL_NO_ERROR;
  };
  kept = kept && copyFrom(k.framebuffer);
  const Impl::WindowPicture& picture = impl.picture;
  if (!kept && picture.valid && picture.width == width && picture.height == height) {
    kept = copyFrom(picture.framebuffer);
  }
  if (!kept) {
    glClearColor(style.background[0], style.background[1], style.background[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  if (!strokes.empty()) {
    // The strokes being drawn meanwhile: pixel coordinates (y down) straight to clip space.
    FrameGeometry frame;
    for (const std::vector<Vec2>& stroke : strokes) {
      frame.addLine(stroke, false, frame.strokes);
    }
    Eigen::Matrix4f pixelToClip = Eigen::Matrix4f::Zero();
    pixelToClip(0, 0) = 2.0f / static_cast<float>(width);
    pixelToClip(0, 3) = -1.0f;
    pixelToClip(1, 1) = -2.0f / static_cast<float>(height);
    pixelToClip(1, 3) = 1.0f;
    pixelToClip(3, 3) = 1.0f;
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    const Program& lines = impl.lineProgram;
    lines.use();
    lines.set("view", Eigen::Matrix4f(Eigen::Matrix4f::Identity()));
    lines.set("projection", pixelToClip);
    lines.set("depthScale", 1.0f);
    lines.set("depthShift", 0.0f);
    lines.set("viewportSize", static_cast<float>(width), static_cast<float>(height));
    lines.set("halfWidth", static_cast<float>(0.5 * style.curveWidth));
    lines.set("dashPeriod", 0.0f);
    lines.set("color", style.strokeColor);
    impl.frameLines.upload(frame.lines, {}, GL_STREAM_DRAW, frame.arcs);
    drawRuns(frame.strokes, lines, static_cast<float>(0.5 * style.curveWidth));
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
  }
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glUseProgram(0);
  return kept;
}

namespace {

// The document's part of a frame: its scene meshes' cached buffers, its surfaces' and volumes'
// triangles and its curves, for one camera.
struct SceneGeometry {
  FrameGeometry frame;
  std::vector<Renderer::Impl::CachedMesh*> meshes;
  std::vector<Renderer::Impl::CachedMesh*> standIns;  // drawn for big meshes (setStandIns)
  std::vector<std::shared_ptr<const mesh::TriangleMesh>> sceneMeshes;
};

// The overlay's part of a frame: its lines (tinted, guides, previews, strokes, loops) and fills.
struct OverlayGeometry {
  FrameGeometry frame;
  std::vector<FillGeometry> fills;
};

// The projection of a pass: the camera with its depth range fitted to what the frame draws.
struct PassCamera {
  view::Camera fitted;
  Eigen::Matrix4f view;
  Eigen::Matrix4f projection;
  bool orthographic = false;
};

PassCamera passCamera(const view::Camera& camera, const geometry::BoundingBox& bounds) {
  PassCamera out{fitDepthRange(camera, bounds), {}, {}, false};
  out.view = out.fitted.viewMatrix().cast<float>();
  out.projection = out.fitted.projectionMatrix().cast<float>();
  out.orthographic = camera.projection == view::Projection::Orthographic;
  return out;
}

// The line program set up for world lines through `pass`, at the style's curve width.
void useLines(const Program& lines, const PassCamera& pass, const view::Camera& camera,
              const RenderStyle& style) {
  const auto halfWidth = static_cast<float>(0.5 * style.curveWidth);
  const double pull = depthPullPixels(halfWidth) * camera.pixelSizeAt(1.0);
  lines.use();
  lines.set("view", pass.view);
  lines.set("projection", pass.projection);
  lines.set("depthScale", static_cast<float>(pass.orthographic ? 1.0 : 1.0 - pull));
  lines.set("depthShift", static_cast<float>(pass.orthographic ? pull : 0.0));
  lines.set("viewportSize", static_cast<float>(camera.width), static_cast<float>(camera.height));
  lines.set("halfWidth", halfWidth);
  lines.set("dashPeriod", 0.0f);
}

// The GL state every pass starts from: the viewport, depth test on, blending set up (off).
void beginPass(const view::Camera& camera) {
  glViewport(0, 0, camera.width, camera.height);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

// Resets the GL state the passes use to the GL defaults.
void endPass() {
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glUseProgram(0);
  glDisable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ZERO);
  glDisable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 0, kAllBits);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glVertexAttrib1f(1, 0.0f);  // the generic attribute's default
}

// The scene of `doc` as `camera` sees it (hidden items left out).
SceneGeometry gatherScene(Renderer::Impl& impl, const document::Document& doc,
                          const view::Camera& camera, const RenderStyle& style,
                          const std::vector<document::Id>& hiddenItems) {
  SceneGeometry scene;
  scene.frame.camera = &camera;
  const std::unordered_set<document::Id> hidden(hiddenItems.begin(), hiddenItems.end());
  for (const document::Layer& layer : doc.layers) {
    if (!layer.visible) {
      continue;  // a hidden layer is not drawn
    }
    if (style.showMeshes) {
      for (const document::SceneMesh& sceneMesh : layer.meshes) {
        if (!sceneMesh.mesh) {
          continue;
        }
        if (const auto standIn = impl.standInOf(sceneMesh.mesh)) {
          // Kept alive by impl.standIns; no ambient occlusion of its own (drawn open).
          scene.standIns.push_back(&impl.cached(standIn));
          scene.frame.bounds.extend(scene.standIns.back()->bounds);
          continue;
        }
        scene.meshes.push_back(&impl.cached(sceneMesh.mesh));
        scene.sceneMeshes.push_back(sceneMesh.mesh);
        scene.frame.bounds.extend(scene.meshes.back()->bounds);
      }
    }
    if (style.showSurfaces) {
      for (const document::Surface& s : layer.surfaces) {
        if (!hidden.contains(s.id)) {
          appendTriangles(s.vertices, s.triangles, scene.frame.triangles,
                          scene.frame.triangleIndices, scene.frame.bounds);
        }
      }
      for (const document::Volume& v : layer.volumes) {
        if (!hidden.contains(v.id)) {
          appendTriangles(v.vertices, v.triangles, scene.frame.triangles,
                          scene.frame.triangleIndices, scene.frame.bounds);
        }
      }
    }
    if (style.showCurves) {
      for (const document::Curve& curve : layer.curves) {
        if (!hidden.contains(curve.id)) {
          // As wide as it was pressed (a mouse gives 1); a light pen's line stays visible.
          const auto width = static_cast<float>(std::max(0.2, document::drawnPressure(curve)));
          scene.frame.addLine(curve.points, curve.closed, scene.frame.curves, width);
        }
      }
    }
  }
  if (style.ambientOcclusion > 0.0f && !scene.meshes.empty()) {
    impl.updateOcclusion(scene.sceneMeshes, scene.meshes);
  }
  return scene;
}

OverlayGeometry gatherOverlay(const view::Camera& camera, const Overlay& overlay) {
  OverlayGeometry out;
  FrameGeometry& frame = out.frame;
  frame.camera = &camera;
  for (const TintedCurves& group : overlay.tinted) {
    frame.tinted.emplace_back(group.color, std::vector<LineRun>{});
    for (const Polyline3& line : group.lines) {
      frame.addLine(line, false, frame.tinted.back().second);
    }
  }
  for (const Polyline3& guide : overlay.guides) {
    frame.addLine(guide, false, frame.guides);
  }
  out.fills.resize(overlay.fills.size());
  for (std::size_t i = 0; i < out.fills.size(); ++i) {
    const TintedSurface& fill = overlay.fills[i];
    out.fills[i].color = fill.color;
    appendTriangles(fill.mesh.vertices, fill.mesh.triangles, out.fills[i].positions,
                    out.fills[i].indices, frame.bounds);
  }
  for (const Polyline3& preview : overlay.previewCurves) {
    frame.addLine(preview, false, frame.previews);
  }
  for (const std::vector<Vec2>& stroke : overlay.strokes2d) {
    frame.addLine(stroke, false, frame.strokes);
  }
  for (const std::vector<Vec2>& loop : overlay.loops2d) {
    frame.addLine(loop, false, frame.loops);
  }
  return out;
}

// Clears the bound framebuffer and draws the scene: meshes, then surfaces and volumes (blended,
// writing no depth), then the curves' hidden parts (faint, dashed, each pixel once: stencil) and
// their visible parts.
void drawScenePass(Renderer::Impl& impl, const SceneGeometry& scene, const PassCamera& pass,
                   const view::Camera& camera, const RenderStyle& style) {
  beginPass(camera);
  glDepthMask(GL_TRUE);
  glStencilMask(kAllBits);
  glClearColor(style.background[0], style.background[1], style.background[2], style.background[3]);
  glClearDepth(1.0);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

  impl.meshProgram.use();
  impl.meshProgram.set("view", pass.view);
  impl.meshProgram.set("projection", pass.projection);
  impl.meshProgram.set("orthographic", pass.orthographic);
  impl.meshProgram.set("occlusionStrength", style.ambientOcclusion);
  glVertexAttrib1f(1, 1.0f);  // open, for what has no occlusion of its own
  if (!scene.meshes.empty() || !scene.standIns.empty()) {
    const Color& c = style.meshColor;
    impl.meshProgram.set("color", Color{c[0], c[1], c[2], 1.0f});
    for (const Renderer::Impl::CachedMesh* mesh : scene.meshes) {
      mesh->buffer.bind();
      mesh->buffer.drawTriangles();
    }
    for (const Renderer::Impl::CachedMesh* mesh : scene.standIns) {
      mesh->buffer.bind();
      mesh->buffer.drawTriangles();
    }
  }
  glEnable(GL_BLEND);
  glDepthMask(GL_FALSE);
  if (!scene.frame.triangleIndices.empty()) {
    impl.meshProgram.set("color", style.surfaceColor);
    impl.frameTriangles.upload(scene.frame.triangles, scene.frame.triangleIndices, GL_STREAM_DRAW);
    impl.frameTriangles.drawTriangles();
  }
  if (!scene.frame.lines.empty()) {
    const Program& lines = impl.lineProgram;
    useLines(lines, pass, camera, style);
    const auto curveHalf = static_cast<float>(0.5 * style.curveWidth);
    impl.frameLines.upload(scene.frame.lines, {}, GL_STREAM_DRAW, scene.frame.arcs);
    if (style.hiddenCurveAlpha > 0.0f && !(scene.meshes.empty() && scene.standIns.empty()) &&
        !scene.frame.curves.empty()) {
      const Color& c = style.curveColor;
      lines.set("color", Color{c[0], c[1], c[2], c[3] * style.hiddenCurveAlpha});
      glDepthFunc(GL_GREATER);
      glEnable(GL_STENCIL_TEST);
      glStencilFunc(GL_EQUAL, 0, kAllBits);
      glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
      lines.set("dashPeriod", style.hiddenCurveDash);
      drawRuns(scene.frame.curves, lines, curveHalf);
      lines.set("dashPeriod", 0.0f);
      glDisable(GL_STENCIL_TEST);
      glStencilFunc(GL_ALWAYS, 0, kAllBits);
      glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    }
    glDepthFunc(GL_LEQUAL);
    lines.set("color", style.curveColor);
    drawRuns(scene.frame.curves, lines, curveHalf);
  }
  endPass();
}

// Draws the overlay over the scene in the bound framebuffer (its depth: the scene's): fills
// (blended, hidden behind meshes), guides and tinted curves (depth-tested), then previews,
// strokes and loops over everything.
void drawOverlayPass(Renderer::Impl& impl, const OverlayGeometry& overlay,
                     std::optional<float> guideOpacity, const PassCamera& pass,
                     const view::Camera& camera, const RenderStyle& style) {
  beginPass(camera);
  glEnable(GL_BLEND);
  glDepthMask(GL_FALSE);
  impl.meshProgram.use();
  impl.meshProgram.set("view", pass.view);
  impl.meshProgram.set("projection", pass.projection);
  impl.meshProgram.set("orthographic", pass.orthographic);
  impl.meshProgram.set("occlusionStrength", style.ambientOcclusion);
  glVertexAttrib1f(1, 1.0f);
  for (const FillGeometry& fill : overlay.fills) {
    if (!fill.indices.empty()) {
      impl.meshProgram.set("color", fill.color);
      impl.frameTriangles.upload(fill.positions, fill.indices, GL_STREAM_DRAW);
      impl.frameTriangles.drawTriangles();
    }
  }
  const FrameGeometry& frame = overlay.frame;
  if (!frame.lines.empty()) {
    const Program& lines = impl.lineProgram;
    useLines(lines, pass, camera, style);
    const auto curveHalf = static_cast<float>(0.5 * style.curveWidth);
    impl.frameLines.upload(frame.lines, {}, GL_STREAM_DRAW, frame.arcs);
    glDepthFunc(GL_LEQUAL);
    if (!frame.guides.empty()) {
      lines.set("halfWidth", static_cast<float>(0.5 * style.guideWidth));
      const Color& g = style.guideColor;
      lines.set("color", Color{g[0], g[1], g[2], guideOpacity.value_or(g[3])});
      drawRuns(frame.guides, lines, static_cast<float>(0.5 * style.guideWidth));
      lines.set("halfWidth", static_cast<float>(0.5 * style.curveWidth));
    }
    for (const auto& [color, runs] : frame.tinted) {
      lines.set("color", color);
      drawRuns(runs, lines, curveHalf);
    }
    glDisable(GL_DEPTH_TEST);
    lines.set("color", style.previewColor);
    drawRuns(frame.previews, lines, curveHalf);
    // Strokes: pixel coordinates (y down) straight to clip space.
    Eigen::Matrix4f pixelToClip = Eigen::Matrix4f::Zero();
    pixelToClip(0, 0) = 2.0f / static_cast<float>(camera.width);
    pixelToClip(0, 3) = -1.0f;
    pixelToClip(1, 1) = -2.0f / static_cast<float>(camera.height);
    pixelToClip(1, 3) = 1.0f;
    pixelToClip(3, 3) = 1.0f;
    lines.set("view", Eigen::Matrix4f(Eigen::Matrix4f::Identity()));
    lines.set("projection", pixelToClip);
    lines.set("depthScale", 1.0f);
    lines.set("depthShift", 0.0f);
    lines.set("color", style.strokeColor);
    drawRuns(frame.strokes, lines, curveHalf);
    lines.set("color", style.loopColor);
    drawRuns(frame.loops, lines, curveHalf);
  }
  endPass();
}

}  // namespace

void Renderer::draw(const document::Document& doc, const view::Camera& camera,
                    const RenderStyle& style, const Overlay& overlay) {
  Impl& impl = *impl_;
  const SceneGeometry scene = gatherScene(impl, doc, camera, style, overlay.hiddenItems);
  const OverlayGeometry extra = gatherOverlay(camera, overlay);
  geometry::BoundingBox bounds = scene.frame.bounds;
  bounds.extend(extra.frame.bounds);
  const PassCamera pass = passCamera(camera, bounds);
  drawScenePass(impl, scene, pass, camera, style);
  drawOverlayPass(impl, extra, overlay.guideOpacity, pass, camera, style);
  impl.dropExpiredMeshes();
}

void Renderer::drawCached(const document::Document& doc, std::uint64_t revision,
                          const view::Camera& camera, const RenderStyle& style,
                          const Overlay& overlay) {
  Impl& impl = *impl_;
  GLint target = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLES, &samples);
  const Impl::SceneKey key{revision,
                           camera,
                           style,
                           overlay.hiddenItems,
                           samples,
                           impl.standInTriangles,
                           impl.readyStandIns(),
                           impl.occlusionUploads,
                           impl.occlusionReady()};
  const OverlayGeometry extra = gatherOverlay(camera, overlay);
  std::optional<SceneGeometry> scene;
  const bool sameScene = impl.scene.valid && impl.scene.key == key;
  if (!sameScene) {
    scene = gatherScene(impl, doc, camera, style, overlay.hiddenItems);
  }
  geometry::BoundingBox bounds = sameScene ? impl.scene.bounds : scene->frame.bounds;
  const geometry::BoundingBox sceneBounds = bounds;
  bounds.extend(extra.frame.bounds);
  const PassCamera pass = passCamera(camera, bounds);
  if (!sameScene || !(impl.scene.fitted == pass.fitted)) {
    if (!scene) {
      scene = gatherScene(impl, doc, camera, style, overlay.hiddenItems);
    }
    if (!impl.sceneTarget(camera.width, camera.height, samples)) {
      glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
      impl.scene.valid = false;
      draw(doc, camera, style, overlay);  // no offscreen scene here: every frame in full
      return;
    }
    drawScenePass(impl, *scene, pass, camera, style);
    impl.scene.key = key;
    // As drawn: gatherScene uploaded a ready occlusion, and one still pending was not drawn
    // (its being ready later is a change).
    impl.scene.key.occlusionUploads = impl.occlusionUploads;
    impl.scene.key.occlusionReady = false;
    impl.scene.fitted = pass.fitted;
    impl.scene.bounds = sceneBounds;
    impl.scene.valid = true;
    ++impl.sceneDraws;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, impl.scene.framebuffer);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(target));
  glBlitFramebuffer(0, 0, camera.width, camera.height, 0, 0, camera.width, camera.height,
                    GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
  if (glGetError() != GL_NO_ERROR) {  // the target's formats do not match: draw in full
    impl.sceneBroken = true;
    impl.scene.valid = false;
    draw(doc, camera, style, overlay);
    return;
  }
  drawOverlayPass(impl, extra, overlay.guideOpacity, pass, camera, style);
  impl.dropExpiredMeshes();
}

void Renderer::forgetKeptScene() {
  impl_->scene.valid = false;
  impl_->picture.valid = false;
}

bool Renderer::keepWindowPicture(int width, int height) {
  Impl::WindowPicture& p = impl_->picture;
  p.valid = false;
  if (width <= 0 || height <= 0) {
    return false;
  }
  while (glGetError() != GL_NO_ERROR) {
  }
  if (p.framebuffer == 0 || p.width != width || p.height != height) {
    if (p.framebuffer == 0) {
      glGenFramebuffers(1, &p.framebuffer);
      glGenRenderbuffers(1, &p.colour);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, p.colour);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, p.framebuffer);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, p.colour);
    p.width = width;
    p.height = height;
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      return false;
    }
  }
  // The window's front buffer; a multisampled one is resolved by the copy.
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_FRONT);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, p.framebuffer);
  glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glReadBuffer(GL_BACK);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  p.valid = glGetError() == GL_NO_ERROR;
  while (glGetError() != GL_NO_ERROR) {  // no error left for the next check to find
  }
  return p.valid;
}

std::size_t Renderer::sceneDraws() const {
  return impl_->sceneDraws;
}

void Renderer::setOcclusionInBackground(bool on) {
  impl_->occlusionInBackground = on;
}

bool Renderer::occlusionPending() const {
  return impl_->occlusionJob.has_value();
}

void Renderer::setStandIns(std::size_t triangles) {
  impl_->standInTriangles = triangles;
}

bool Renderer::drawsStandIns() const {
  return impl_->standInTriangles > 0 && impl_->readyStandIns() > 0;
}

Image renderToImage(const document::Document& doc, const view::Camera& camera,
                    const RenderStyle& style, const Overlay& overlay) {
  HeadlessContext context(camera.width, camera.height);
  context.bind();
  Renderer renderer;
  renderer.draw(doc, camera, style, overlay);
  return context.read();
}

Image readFramebuffer(int width, int height) {
  Image image{width, height,
              std::vector<std::uint8_t>(4 * static_cast<std::size_t>(width) * height)};
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
    throw Error("OpenGL: reading the framebuffer back failed with error " + std::to_string(error));
  }
  // GL's row 0 is the bottom row; Image's is the top row.
  const auto rowBytes = static_cast<std::ptrdiff_t>(4) * width;
  for (int top = 0, bottom = height - 1; top < bottom; ++top, --bottom) {
    std::swap_ranges(image.rgba.begin() + top * rowBytes, image.rgba.begin() + (top + 1) * rowBytes,
                     image.rgba.begin() + bottom * rowBytes);
  }
  return image;
}

}  // namespace skein::render
