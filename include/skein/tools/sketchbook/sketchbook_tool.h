#pragma once
// Tool "sketchbook": the virtual sketchbook's commands (it takes no strokes, and the app offers
// it in no tool menu).
//   page_flip {}            turn the current page back (Fig. 3b): the page under it opens, or a
//                           new blank page after the last one;
//   page_tear {}            tear the current page off (Fig. 3c): it and its curves go (undo puts
//                           them back), and the page after it, or a new blank page, opens;
//   page_leaf {"page": N}   open page N, or {"direction": "back" | "forward"} the page before or
//                           after the current one in book order;
//   paper_auto_rotate {"on": true | false}   switch automatic paper rotation (Fig. 8).
// Leaving a page stamps its page on its curves, dries the wet curve, clears tool state that names
// them (a lasso selection), and keeps the paper view it is left in (in a paper camera); a blank
// page that is left is dropped from the book.
#include "skein/tools/sketchbook/sketchbook.h"
#include "skein/tools/tool.h"

namespace skein::tools::sketchbook {

class SketchbookTool final : public Tool {
 public:
  std::string_view name() const override { return "sketchbook"; }
  std::string label() const override { return "Sketchbook"; }
  std::vector<std::string> optionNames() const override { return {}; }
  OptionsPtr parseOptions(const json::JsonReader& options) const override;
  // None: the sketchbook is driven by its commands.
  std::vector<ToolPreset> presets(const ToolContext& context) const override;
  // Always throws InputError: the sketchbook takes no strokes.
  document::Edit apply(const ToolContext& context, const ToolRequest& request,
                       StageTimes& stages) const override;
  std::vector<CommandSpec> commands() const override;
  // Throws InputError for a blank page that cannot be flipped or torn, an unknown page, no page
  // in that direction, or bad arguments.
  document::Edit command(const ToolContext& context, const std::string& name,
                         const json::JsonReader& args) const override;
};

}  // namespace skein::tools::sketchbook
