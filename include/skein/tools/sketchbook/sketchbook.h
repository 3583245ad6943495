#pragma once
// The virtual sketchbook (ILoveSketch, Fig. 3): pages of paper, each with its own curves. The
// book is tool state "sketchbook.book": its pages in book order (oldest first, Fig. 3d), the
// current one, and whether the paper turns itself (automatic paper rotation). A curve belongs to
// the page its "sketchbook.page" data names, or, without one, to the current page: new curves
// land on the current page with no help from the tools that draw them, and a page is stamped on
// its curves when the book leaves it. Curves of other pages are hidden: not drawn, and not seen by
// the gesture queries (scratch-out, lasso) or by inking (oversketch, repair, connection).
#include "skein/document/document.h"
#include "skein/view/paper_view.h"

#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <vector>

namespace skein::tools::sketchbook {

// The tool-state key of the book, and the per-curve key of a curve's page.
inline constexpr const char* kBookKey = "sketchbook.book";
inline constexpr const char* kPageKey = "sketchbook.page";

// The pause after a curve's first stroke before the paper turns itself (ms): the designer's 3 s
// (ILoveSketch, Fig. 8; it was 2 x the stroke's duration). Automatic rotation waits this long
// (session::AutoRotationOptions), and the ink of that stroke holds this much longer
// (ink::InkOptions), so that the strokes after the rotation still refine it.
inline constexpr double kAutoRotationPauseMs = 3000.0;

struct Sketchbook {
  std::vector<int> pages{1};  // page numbers in book order, oldest first; holds `current`
  int current = 1;            // the page open on the desk
  int nextNumber = 2;         // the number the next new page gets (numbers are never reused)
  bool autoRotate = true;     // automatic paper rotation after a pause (Fig. 8)
  // The paper view each page was left in (when the book left it in a paper camera), so that a
  // page opens as it was left; the app turns it into a camera event.
  std::map<int, view::PaperView> views;
  bool operator==(const Sketchbook&) const = default;

  // Throws std::logic_error unless pages are distinct, positive and below nextNumber, and hold
  // `current`, and views are of pages in the book.
  void validate() const;
  // The position of page `number` in book order, or -1.
  int position(int number) const;
};

nlohmann::json toJson(const Sketchbook& book);

// The document's book, or the default one (a single page 1, automatic rotation on).
Sketchbook sketchbookOf(const document::Document& doc);

// The page a curve belongs to in `book`.
int pageOf(const Sketchbook& book, const document::Curve& curve);

// True when the curve is on the current page (shown, and seen by gestures).
bool onCurrentPage(const document::Document& doc, const document::Curve& curve);

// The ids of every curve not on the current page, in document order.
std::vector<document::Id> hiddenCurves(const document::Document& doc);

// hiddenCurves() and what is built on them (the surfaces they bound, the volumes made of those),
// for the renderer to leave out.
std::vector<document::Id> hiddenItems(const document::Document& doc);

// The curves of page `page`, in document order.
std::vector<const document::Curve*> pageCurves(const document::Document& doc, int page);

// The camera that shows the current page as it was left, for a viewport of `like`'s size and with
// its eye height and clip range; nullopt when the page has no view or `like` is not a paper
// camera.
std::optional<view::Camera> currentPageCamera(const document::Document& doc,
                                              const view::Camera& like);
// The same for page `page` of the book (any page, open or not).
std::optional<view::Camera> pageCamera(const document::Document& doc, int page,
                                       const view::Camera& like);

// The page beneath the current one as it turns: the page after it, which a flip, a tear or a leaf
// forward opens (nullopt: a flip or tear opens a new blank page), or, leafing back, the page before
// it (nullopt on the first page).
std::optional<int> pageAfter(const Sketchbook& book);
std::optional<int> pageBefore(const Sketchbook& book);

// Whether automatic paper rotation applies to a stroke drawn in `camera`: the book's automatic
// rotation is on and the camera is the paper's (view::isPaperCamera). The one predicate that both
// the rotation (session::pendingAutoRotation) and the ink's drying (a first stroke holds through
// the pause) use.
bool autoRotationApplies(const document::Document& doc, const view::Camera& camera);

// Throws std::logic_error when the book is invalid or a curve names a page it does not have.
void validateSketchbook(const document::Document& doc);

}  // namespace skein::tools::sketchbook
