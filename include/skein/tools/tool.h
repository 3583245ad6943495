#pragma once
// The one interface every way of turning a stroke into geometry implements. A tool is a pure
// function from (document, scene, camera, stroke, options) to an edit, plus an incremental stroke
// operation that previews the stroke while it is drawn, plus the commands the engine defines.
// Engines (inking, sketch surfaces, layered curves, Skippy) live in folders of their own under
// tools/ and register in ToolRegistry::builtin().

#include "skein/document/edit.h"
#include "skein/json/json_reader.h"
#include "skein/mesh/triangle_mesh.h"
#include "skein/tools/preview.h"
#include "skein/tools/stroke_operation.h"
#include "skein/tools/tool_context.h"
#include "skein/tools/tool_options.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace skein::tools {

// A command an engine defines ("skip_depth"), with the argument names it takes.
struct CommandSpec {
  std::string name;
  std::vector<std::string> args;
  std::string help;  // one line for the app and for error messages
};

// A ready-made choice of options the app offers ("XY plane"); `options` as in a stroke event.
struct ToolPreset {
  std::string label;
  nlohmann::json options = nlohmann::json::object();
};

class Tool {
 public:
  virtual ~Tool() = default;
  Tool() = default;
  Tool(const Tool&) = delete;
  Tool& operator=(const Tool&) = delete;

  // The name events use for this tool ("plane").
  virtual std::string_view name() const = 0;
  // The version of the tool's algorithm; stroke events record it, and replaying an event made by
  // another version warns that the result may differ. Bump it when results change.
  virtual int version() const { return 1; }
  // A display name ("Plane").
  virtual std::string label() const { return std::string(name()); }
  // The fewest distinct stroke positions the tool takes: 2 (a curve) by default; 1 for a tool
  // that reads a tap (a click that does not move).
  virtual std::size_t minStrokePositions() const { return 2; }

  // The option names the tool knows; any other member of a stroke event is an error.
  virtual std::vector<std::string> optionNames() const = 0;
  // Parses options (only known names; see parseToolOptions) into the tool's options struct.
  // Throws InputError naming the field.
  virtual OptionsPtr parseOptions(const json::JsonReader& options) const = 0;
  // The choices the app offers for this tool in the current document (default: one, no options).
  virtual std::vector<ToolPreset> presets(const ToolContext& context) const;
  // Why the tool cannot apply now (nothing selected, no base geometry), or nullopt when it can.
  virtual std::optional<std::string> poll(const ToolContext& context) const;
  // What the sketch surface looks like for these options (a plane's grid), for the app to draw
  // while no stroke is drawn; world polylines.
  virtual std::vector<Polyline3> guides(const ToolContext& context,
                                        const ToolOptions& options) const;
  // The sketch surface as world triangles for a translucent fill (the patch the guides outline),
  // or an empty mesh (the default) when the tool has none to show.
  virtual mesh::TriangleMesh surfaceFill(const ToolContext& context,
                                         const ToolOptions& options) const;
  // How well context.camera shows the tool's sketch surface (ILoveSketch's sketchability,
  // view/sketchability.h), in [0, 1]; nullopt (the default) when the tool has no sketch surface
  // now (a tool without one, a two-curve method without a pending first stroke, a missing curve).
  // Never throws for a camera or document in which it is undefined.
  virtual std::optional<double> sketchability(const ToolContext& context,
                                              const ToolOptions& options) const;
  // Points the app marks on the sketch surface for these options while no stroke is drawn:
  // where existing curves cross it (strokes ending near one snap to it); world points. Default:
  // none.
  virtual std::vector<Vec3> markers(const ToolContext& context, const ToolOptions& options) const;

  // Turns a finished stroke into an edit whose new items have no ids yet (the session assigns
  // them). Precondition: request.stroke.validate() passes (the session checks it). Deterministic.
  // Throws InputError naming the option or stroke point that is wrong.
  virtual document::Edit apply(const ToolContext& context, const ToolRequest& request,
                               StageTimes& stages) const = 0;
  // A preview of a partial stroke (possibly one point), for ReplayOperation; never throws for
  // bad strokes, returns an empty preview instead. Default: empty.
  virtual Preview preview(const ToolContext& context, const ToolRequest& request) const;
  // Begins a stroke operation. Default: a ReplayOperation over preview() and apply(); engines
  // override it to preview incrementally and to reuse the work in finish().
  virtual std::unique_ptr<StrokeOperation> begin(const ToolContext& context,
                                                 StrokeStart start) const;

  // The commands this engine defines (none by default). Names are unique across tools.
  virtual std::vector<CommandSpec> commands() const { return {}; }
  // Turns one of commands() into an edit. `args` holds only names from its CommandSpec (the
  // session checks). Throws InputError naming the argument that is wrong.
  virtual document::Edit command(const ToolContext& context, const std::string& name,
                                 const json::JsonReader& args) const;
};

// Parses a stroke event's options for `tool`: an unknown name is an InputError naming it and
// listing the known ones ("bogus: tool 'plane' has no option 'bogus'; its options are: plane").
OptionsPtr parseToolOptions(const Tool& tool, const nlohmann::json& options);

// Stroke-event members that are the event's own, never a tool's option.
const std::vector<std::string>& reservedStrokeKeys();

}  // namespace skein::tools
