#include "skein/tools/stroke_operation.h"

#include "skein/error.h"
#include "skein/tools/tool.h"

#include <utility>

namespace skein::tools {

document::DrawnStroke drawnStroke(const ToolContext& context, const ToolRequest& request) {
  return {request.stroke, context.camera};
}

StrokeOperation::StrokeOperation(ToolContext context, StrokeStart start)
    : context_(std::move(context)), start_(std::move(start)) {
  if (!start_.options) {
    throw std::logic_error("StrokeOperation: no options (parse them with parseToolOptions)");
  }
  stroke_.modifiers = start_.modifiers;
}

void StrokeOperation::extend(std::span<const document::StrokePoint> samples) {
  if (samples.empty()) {
    return;
  }
  const std::size_t first = stroke_.points.size();
  stroke_.points.insert(stroke_.points.end(), samples.begin(), samples.end());
  try {
    extended(first);
  } catch (const InputError&) {
    preview_ = {};  // previews never fail; finish() reports the problem
  }
}

bool StrokeOperation::setOptions(OptionsPtr options) {
  if (!options || !acceptsOptions()) {
    return false;
  }
  start_.options = std::move(options);
  if (!stroke_.points.empty()) {
    try {
      extended(0);
    } catch (const InputError&) {
      preview_ = {};
    }
  }
  return true;
}

ReplayOperation::ReplayOperation(const Tool& tool, const ToolContext& context, StrokeStart start)
    : StrokeOperation(context, std::move(start)), tool_(tool) {}

void ReplayOperation::extended(std::size_t /*firstNew*/) {
  preview_ = tool_.preview(context(), request());
}

document::Edit ReplayOperation::finish(StageTimes& stages) {
  return tool_.apply(context(), request(), stages);
}

}  // namespace skein::tools
