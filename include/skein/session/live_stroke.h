#pragma once
// A stroke being drawn in the app: the tool's stroke operation, fed samples as they arrive, and
// the stroke event it will become. Made by Session::beginStroke and handed back to
// Session::apply with the finished event, so that the tool's work while drawing is reused.

#include "skein/session/event.h"
#include "skein/tools/stroke_operation.h"

#include <cstdint>
#include <memory>
#include <span>

namespace skein::cache {
class DerivedCache;
}  // namespace skein::cache

namespace skein::session {

class Session;

class LiveStroke {
 public:
  LiveStroke(const LiveStroke&) = delete;
  LiveStroke& operator=(const LiveStroke&) = delete;
  ~LiveStroke();

  // Appends samples (see tools::StrokeOperation::extend); never throws for bad samples. It never
  // waits for a distance field still being built (cache::DerivedCache::NoWaiting): the preview
  // then goes without that reading, and Session::apply makes the edit afresh.
  void extend(std::span<const document::StrokePoint> samples);
  // The tool's current preview.
  const tools::Preview& preview() const;
  // The stroke event so far (its points are the samples fed in).
  const StrokeEvent& event() const { return event_; }
  // Replaces the stroke's options while it is drawn (the event's and the operation's), when its
  // tool's operation takes them (StrokeOperation::setOptions): false otherwise, changing nothing.
  // Throws InputError for options the tool rejects.
  bool setOptions(const nlohmann::json& options);
  // The camera the stroke is drawn in.
  const view::Camera& camera() const { return *camera_; }

 private:
  friend class Session;
  LiveStroke() = default;

  StrokeEvent event_;
  std::unique_ptr<view::Camera> camera_;  // stable address: the operation's context refers to it
  std::unique_ptr<tools::StrokeOperation> operation_;
  const tools::Tool* tool_ = nullptr;     // the session's tool (lives as long as the session)
  std::uint64_t revision_ = 0;            // the session's revision when the stroke began
  cache::DerivedCache* cache_ = nullptr;  // the session's
  bool incomplete_ = false;  // the operation missed a field not built yet: its work is not reused
};

}  // namespace skein::session
