#include "skein/tools/sketchbook/sketchbook_tool.h"

#include "skein/error.h"
#include "skein/tools/ink/ink_service.h"

#include <algorithm>
#include <string>

namespace skein::tools::sketchbook {
namespace {

std::string pageList(const Sketchbook& book) {
  std::string out;
  for (int p : book.pages) {
    out += (out.empty() ? "" : ", ") + std::to_string(p);
  }
  return out;
}

// Sets `key` in the edit's state changes, after the ones already there.
void setState(document::Edit& edit, const std::string& key, document::EngineDataPtr value) {
  edit.stateChanges.push_back({key, std::move(value)});
}

// The edit that leaves the current page: the wet curve dries, the page's curves get their page
// stamped, and tool state naming them is cleared. `book` loses the page when it is blank, and
// keeps the paper view it is left in.
document::Edit leavePage(const ToolContext& context, Sketchbook& book) {
  const document::Document& doc = context.document;
  document::Edit edit = ink::dryWetCurve(doc);
  std::vector<document::Id> ids;
  for (const document::Curve* c : pageCurves(doc, book.current)) {
    ids.push_back(c->id);
    if (c->data.get<int>(kPageKey) != nullptr) {
      continue;  // stamped already (a page opened again)
    }
    auto dried =
        std::find_if(edit.replacements.begin(), edit.replacements.end(),
                     [&c](const document::Item& i) { return document::itemId(i) == c->id; });
    document::Curve stamped =
        dried != edit.replacements.end() ? std::get<document::Curve>(*dried) : *c;
    stamped.data.set(kPageKey, document::makeData(kPageKey, book.current));
    if (dried != edit.replacements.end()) {
      *dried = std::move(stamped);
    } else {
      edit.replacements.emplace_back(std::move(stamped));
    }
  }
  for (document::StateChange& change : document::clearStateReferring(doc, ids)) {
    const bool cleared = std::any_of(
        edit.stateChanges.begin(), edit.stateChanges.end(),
        [&change](const document::StateChange& s) { return s.key == change.key && !s.value; });
    if (!cleared) {
      edit.stateChanges.push_back(std::move(change));
    }
  }
  if (ids.empty()) {
    std::erase(book.pages, book.current);  // a blank page is not kept
    book.views.erase(book.current);
  } else if (view::isPaperCamera(context.camera)) {
    book.views[book.current] = view::paperViewOf(context.camera);
  }
  return edit;
}

// Opens `page` (in the book) or, with -1, a new blank page after the last one.
void open(Sketchbook& book, int page) {
  if (page < 0) {
    page = book.nextNumber++;
    book.pages.push_back(page);
  }
  book.current = page;
}

bool blank(const document::Document& doc, int page) {
  return pageCurves(doc, page).empty();
}

}  // namespace

OptionsPtr SketchbookTool::parseOptions(const json::JsonReader& /*options*/) const {
  return std::make_shared<ToolOptions>();
}

std::vector<ToolPreset> SketchbookTool::presets(const ToolContext& /*context*/) const {
  return {};
}

document::Edit SketchbookTool::apply(const ToolContext& /*context*/, const ToolRequest& /*request*/,
                                     StageTimes& /*stages*/) const {
  throw InputError(
      "tool: 'sketchbook' takes no strokes; its commands are page_flip, page_tear, page_leaf and "
      "paper_auto_rotate");
}

std::vector<CommandSpec> SketchbookTool::commands() const {
  return {
      {"page_flip", {}, "turn the current page back: the next page, or a new blank one, opens"},
      {"page_tear", {}, "tear the current page and its curves off the sketchbook"},
      {"page_leaf",
       {"page", "direction"},
       R"(open page N ({"page": N}) or the one before or after ({"direction": "back"|"forward"}))"},
      {"paper_auto_rotate", {"on"}, R"(automatic paper rotation on or off ({"on": true|false}))"},
  };
}

document::Edit SketchbookTool::command(const ToolContext& context, const std::string& name,
                                       const json::JsonReader& args) const {
  const document::Document& doc = context.document;
  Sketchbook book = sketchbookOf(doc);
  document::Edit edit;
  if (name == "page_flip") {
    const int at = book.position(book.current);
    const bool last = at + 1 == static_cast<int>(book.pages.size());
    if (last && blank(doc, book.current)) {
      throw InputError("page_flip: page " + std::to_string(book.current) +
                       " is blank and the last page; there is nothing to save by flipping it");
    }
    const int next = last ? -1 : book.pages[static_cast<std::size_t>(at) + 1];
    edit = leavePage(context, book);
    open(book, next);
    edit.label = "flip page";
  } else if (name == "page_tear") {
    const std::vector<const document::Curve*> curves = pageCurves(doc, book.current);
    if (curves.empty()) {
      throw InputError("page_tear: page " + std::to_string(book.current) +
                       " is blank; there is nothing to tear off");
    }
    std::vector<document::Id> ids;
    for (const document::Curve* c : curves) {
      ids.push_back(c->id);
    }
    const auto at = static_cast<std::size_t>(book.position(book.current));
    const int next = at + 1 < book.pages.size() ? book.pages[at + 1] : -1;
    edit.removals = document::withDependents(doc, ids);
    edit.stateChanges = document::clearStateReferring(doc, edit.removals);
    std::erase(book.pages, book.current);
    book.views.erase(book.current);
    open(book, next);
    edit.label = "tear page";
  } else if (name == "page_leaf") {
    if (args.has("page") == args.has("direction")) {
      args.fail(R"({"page": N} or {"direction": "back" | "forward"})");
    }
    int target = 0;
    if (args.has("page")) {
      target = args["page"].integer();
      if (book.position(target) < 0) {
        throw InputError(args["page"].path() + ": no page " + std::to_string(target) +
                         "; the sketchbook's pages are " + pageList(book));
      }
      if (target == book.current) {
        throw InputError(args["page"].path() + ": page " + std::to_string(target) +
                         " is open already");
      }
    } else {
      const std::string direction = args["direction"].string();
      const int at = book.position(book.current);
      int to = at;
      if (direction == "back") {
        to = at - 1;
      } else if (direction == "forward") {
        to = at + 1;
      } else {
        args["direction"].fail(R"("back" or "forward")");
      }
      if (to < 0 || to >= static_cast<int>(book.pages.size())) {
        throw InputError(args["direction"].path() + ": page " + std::to_string(book.current) +
                         " is the " + (to < 0 ? "first" : "last") + " page; there is no page " +
                         (to < 0 ? "before" : "after") + " it");
      }
      target = book.pages[static_cast<std::size_t>(to)];
    }
    edit = leavePage(context, book);
    open(book, target);
    edit.label = "leaf to page " + std::to_string(target);
  } else if (name == "paper_auto_rotate") {
    const json::JsonReader on = args["on"];
    if (!on.value().is_boolean()) {
      on.fail("true or false");
    }
    book.autoRotate = on.value().get<bool>();
    edit.label = std::string("automatic paper rotation ") + (book.autoRotate ? "on" : "off");
  } else {
    return Tool::command(context, name, args);
  }
  setState(edit, kBookKey, document::makeData(kBookKey, book));
  return edit;
}

}  // namespace skein::tools::sketchbook
