#pragma once
// A stroke being drawn: the tool is fed samples as they arrive, keeps its preview up to date
// incrementally, and finishes into the stroke's edit. The session begins operations
// (Session::beginStroke) and, when the finished stroke is applied, reuses the operation's work.

#include "skein/document/edit.h"
#include "skein/tools/preview.h"
#include "skein/tools/tool_context.h"

#include <span>
#include <string>
#include <vector>

namespace skein::tools {

class Tool;

// How a stroke starts: the tool's parsed options, the target layer and the modifiers held.
struct StrokeStart {
  OptionsPtr options;
  std::string layer;
  std::vector<std::string> modifiers;
};

class StrokeOperation {
 public:
  // `context` must stay valid (the session and the camera it refers to) while the operation lives.
  StrokeOperation(ToolContext context, StrokeStart start);
  virtual ~StrokeOperation() = default;
  StrokeOperation(const StrokeOperation&) = delete;
  StrokeOperation& operator=(const StrokeOperation&) = delete;

  // Appends samples (viewport pixels, ms since the stroke's start, pressure) and updates the
  // preview from the new samples. Never throws for bad samples: the preview skips what it cannot
  // use, and finish() reports it.
  void extend(std::span<const document::StrokePoint> samples);
  // The current preview; cheap to call every frame.
  const Preview& preview() const { return preview_; }
  // The stroke so far.
  const document::Stroke& stroke() const { return stroke_; }
  const ToolContext& context() const { return context_; }
  const StrokeStart& start() const { return start_; }

  // The edit of the whole stroke. It must equal Tool::apply() on the same stroke, bit for bit:
  // replay applies events with apply(), the app with finish(). Precondition: the stroke passes
  // Stroke::validate(). Throws InputError like apply().
  virtual document::Edit finish(StageTimes& stages) = 0;
  // What finish() reported beyond its edit (see StrokeOutcome).
  const StrokeOutcome& outcome() const { return outcome_; }
  // Replaces the stroke's options while it is drawn (the skip tool's depth steps from the wheel)
  // and updates the preview; finish() then equals apply() with `options`. Returns false, changing
  // nothing, for operations that cannot (the default). Precondition: `options` parsed for the
  // same tool.
  bool setOptions(OptionsPtr options);

 protected:
  // Whether this operation takes new options mid-stroke (see setOptions); false by default.
  virtual bool acceptsOptions() const { return false; }
  // Called by extend() after stroke() grew by the samples from index `firstNew` on.
  virtual void extended(std::size_t firstNew) = 0;
  // The request for the whole stroke so far; finish() passes it to the tool's apply().
  ToolRequest request() { return {stroke_, *start_.options, start_.layer, &outcome_}; }

  Preview preview_;
  StrokeOutcome outcome_;

 private:
  ToolContext context_;
  StrokeStart start_;
  document::Stroke stroke_;
};

// The fallback operation for tools without an incremental one: each extend() recomputes
// Tool::preview() from the whole stroke, and finish() calls Tool::apply().
class ReplayOperation final : public StrokeOperation {
 public:
  ReplayOperation(const Tool& tool, const ToolContext& context, StrokeStart start);
  document::Edit finish(StageTimes& stages) override;

 private:
  void extended(std::size_t firstNew) override;
  const Tool& tool_;
};

}  // namespace skein::tools
