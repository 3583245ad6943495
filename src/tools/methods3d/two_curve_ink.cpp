#include "skein/tools/methods3d/two_curve_ink.h"

#include "skein/error.h"
#include "skein/geometry/stroke_average.h"
#include "skein/tools/ink/wet_curve.h"
#include "skein/tools/plane/plane_tool.h"

#include <algorithm>
#include <cassert>

namespace skein::tools::methods3d {
namespace {

const FirstStroke* inkOf(const document::Curve& c) {
  return c.data.get<FirstStroke>(kTwoCurveInkKey);
}

bool isInkOf(const document::Curve& c, const TwoCurveMethod& method) {
  return isTwoCurveInk(c) && c.tool == method.inkTool && inkOf(c) != nullptr;
}

// The wet curve the ink service's edit leaves (the last change of ink.wet), or nullptr.
const ink::WetCurve* wetAfter(const document::Edit& edit) {
  const ink::WetCurve* out = nullptr;
  for (const document::StateChange& s : edit.stateChanges) {
    if (s.key == ink::kWetCurveKey) {
      const auto* typed = dynamic_cast<const document::TypedData<ink::WetCurve>*>(s.value.get());
      out = typed != nullptr ? &typed->value() : nullptr;
    }
  }
  return out;
}

document::Curve* replacementOf(document::Edit& edit, const document::Id& id) {
  for (document::Item& r : edit.replacements) {
    if (document::itemId(r) == id) {
      return std::get_if<document::Curve>(&r);
    }
  }
  return nullptr;
}

void dropReplacement(document::Edit& edit, const document::Id& id) {
  std::erase_if(edit.replacements,
                [&id](const document::Item& r) { return document::itemId(r) == id; });
}

// The 2D curves of the method in the document other than `keep` are done (dried): each leaves
// the document; a first curve becomes the pending first curve, a second one ends the pair (its
// 3D curves were built at its strokes). Returns the pending first curve after that.
std::optional<FirstStroke> settle(const document::Document& doc, const TwoCurveMethod& method,
                                  const std::optional<document::Id>& keep, document::Edit& edit) {
  std::optional<FirstStroke> state;
  if (const auto* pending = doc.toolState.get<FirstStroke>(method.key)) {
    state = *pending;
  }
  for (const document::Layer& layer : doc.layers) {
    for (const document::Curve& c : layer.curves) {
      if (!isInkOf(c, method) || (keep && c.id == *keep)) {
        continue;
      }
      dropReplacement(edit, c.id);
      edit.removals.push_back(c.id);
      if (state) {
        state.reset();  // the second curve dried: the pair is done
      } else {
        state = *inkOf(c);  // the first curve dried: it is the pending first curve
      }
    }
  }
  return state;
}

// The state change that leaves `state` under the key, when it differs from the document's.
void setState(const document::Document& doc, const std::string& key,
              const std::optional<FirstStroke>& state, document::Edit& edit) {
  const auto* before = doc.toolState.get<FirstStroke>(key);
  if (before == nullptr && !state) {
    return;
  }
  if (before != nullptr && state && *before == *state) {
    return;
  }
  edit.stateChanges.push_back({key, state ? document::makeData(key, *state) : nullptr});
}

}  // namespace

bool isTwoCurveInk(const document::Curve& c) {
  return c.type == kTwoCurveInkType;
}

ink::InkOptions twoCurveInkOptions() {
  ink::InkOptions o;
  o.average.fit = twoCurveFitOptions();
  o.average.refitTolerance = twoCurveFitOptions().tolerance;
  o.worldSpline = false;
  return o;
}

document::Edit twoCurveStroke(const ToolContext& context, const ToolRequest& request,
                              const TwoCurveMethod& method, const ink::InkOptions& options) {
  const document::Document& doc = context.document;
  const view::Camera& camera = context.camera;
  const geometry::Plane onPlane = plane::viewPlane(camera, camera.target);
  const ink::Projector project = [&camera, &onPlane](const std::vector<Vec2>& pixels) {
    return plane::projectOntoPlane(camera, pixels, onPlane);
  };
  // No world splines: the 2D curves are never oversketched, repaired or connected to (and with no
  // outcome, nothing connects).
  ink::InkOptions inkOptions = options;
  inkOptions.worldSpline = false;
  const ToolRequest inner{request.stroke, request.options, request.layer, nullptr};
  FirstStroke curve;
  std::optional<document::Id> refined;
  bool wetNow = false;
  document::Edit edit;
  if (!context.atMs) {
    // A stroke without a time comes long after the last: whatever is wet dries, and its curve is
    // dry at once (what the ink service does, without making the curve only to take it back).
    edit = ink::dryWetCurve(doc);
    curve.drawn = drawnStroke(context, request);
    curve.layer = request.layer;
    const std::vector<Vec2> px = request.stroke.distinctPositions();
    plane::projectOntoPlane(camera, px, onPlane);  // every sample must reach the view plane
    curve.fitted =
        geometry::startEstimate<2>(geometry::Polyline2(px.begin(), px.end()), inkOptions.average)
            .curve;
  } else {
    edit = ink::inkStroke(context, inner, method.inkTool, "view plane", kTwoCurveInkType, project,
                          inkOptions);
    // Which 2D curve the stroke is part of: the wet one it refined, or a new one.
    const auto* wetBefore = doc.toolState.get<ink::WetCurve>(ink::kWetCurveKey);
    const ink::WetCurve* wet = wetAfter(edit);
    if (wetBefore != nullptr && wet != nullptr && wet->curve == wetBefore->curve &&
        wetBefore->tool == method.inkTool) {
      refined = wet->curve;
    }
    const document::Id newId = doc.peekId(document::ItemKind::Curve);
    wetNow = wet != nullptr && wet->curve == (refined ? *refined : newId);
    assert(wetNow);  // a timed stroke leaves its curve wet
    document::Curve* inked = nullptr;
    if (refined) {
      const document::Curve* old = doc.findCurve(*refined);
      assert(old != nullptr && inkOf(*old) != nullptr);
      curve = *inkOf(*old);
      curve.later.push_back(drawnStroke(context, request));
      curve.fitted = wet->estimate.curve;
      inked = replacementOf(edit, *refined);
    } else {
      curve.drawn = drawnStroke(context, request);
      curve.layer = request.layer;
      curve.fitted = wet->estimate.curve;
      for (document::PlacedItem& a : edit.additions) {
        auto* c = std::get_if<document::Curve>(&a.item);
        if (c != nullptr && isTwoCurveInk(*c)) {
          inked = c;
        }
      }
    }
    assert(inked != nullptr);
    inked->data.set(kTwoCurveInkKey, document::makeData(kTwoCurveInkKey, curve));
  }

  std::optional<FirstStroke> state = settle(doc, method, refined, edit);
  edit.label = method.what + " stroke";
  if (!state) {
    // A stroke of the first curve.
    if (request.outcome != nullptr) {
      request.outcome->detail = method.what + ": first curve, stroke " +
                                std::to_string(1 + curve.later.size()) +
                                (wetNow ? " (wet)" : " (dry)");
    }
    if (!wetNow) {
      state = curve;  // dry at once: the pending first curve
    }
    setState(doc, method.key, state, edit);
    return edit;
  }
  // A stroke of the second curve: the 3D curves are built now, and again at each refinement.
  if (const std::optional<std::string> why = method.refuseSecond(state->drawn.camera, camera)) {
    throw InputError(*why);
  }
  std::vector<document::Curve> curves = method.build(*state, curve, request.outcome);
  if (request.outcome != nullptr) {
    request.outcome->detail += "; second curve, stroke " + std::to_string(1 + curve.later.size()) +
                               (wetNow ? " (wet)" : " (dry)");
  }
  edit.label = method.what + " pair";
  if (!wetNow) {
    state.reset();  // dry at once: the pair is done
  }
  const bool inPlace = refined && state && state->built.size() == curves.size() &&
                       std::all_of(state->built.begin(), state->built.end(),
                                   [&doc](const document::Id& id) { return doc.findCurve(id); });
  if (inPlace) {
    for (std::size_t i = 0; i < curves.size(); ++i) {
      curves[i].id = state->built[i];
      edit.replacements.emplace_back(std::move(curves[i]));
    }
  } else {
    const std::size_t k = edit.additions.size();
    std::vector<document::Id> ids;
    for (std::size_t i = 0; i < curves.size(); ++i) {
      ids.push_back(doc.peekId(document::ItemKind::Curve, k + i));
      edit.additions.push_back({request.layer, 0, std::move(curves[i])});
    }
    if (state) {
      for (const document::Id& id : state->built) {
        if (doc.findCurve(id) != nullptr) {
          edit.removals.push_back(id);  // built for another number of curves
        }
      }
      state->built = ids;
    }
  }
  setState(doc, method.key, state, edit);
  return edit;
}

document::Edit dryTwoCurveInk(const document::Document& doc, const TwoCurveMethod& method) {
  document::Edit edit = ink::dryWetCurve(doc);
  const std::optional<FirstStroke> state = settle(doc, method, std::nullopt, edit);
  setState(doc, method.key, state, edit);
  if (!edit.empty() && edit.label.empty()) {
    edit.label = "dry ink";
  }
  return edit;
}

std::optional<FirstStroke> firstCurve(const document::Document& doc, const TwoCurveMethod& method) {
  if (const auto* pending = doc.toolState.get<FirstStroke>(method.key)) {
    return *pending;
  }
  for (const document::Layer& layer : doc.layers) {
    for (const document::Curve& c : layer.curves) {
      if (isInkOf(c, method)) {
        return *inkOf(c);
      }
    }
  }
  return std::nullopt;
}

}  // namespace skein::tools::methods3d
