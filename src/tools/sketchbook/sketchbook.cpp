#include "skein/tools/sketchbook/sketchbook.h"

#include "skein/document/edit.h"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>

namespace skein::tools::sketchbook {

void Sketchbook::validate() const {
  std::set<int> seen;
  for (int p : pages) {
    if (p <= 0 || p >= nextNumber) {
      throw std::logic_error("sketchbook: page " + std::to_string(p) + " is not in [1, " +
                             std::to_string(nextNumber - 1) + "]");
    }
    if (!seen.insert(p).second) {
      throw std::logic_error("sketchbook: page " + std::to_string(p) + " appears twice");
    }
  }
  if (!seen.contains(current)) {
    throw std::logic_error("sketchbook: the current page " + std::to_string(current) +
                           " is not in the book");
  }
  for (const auto& [page, paper] : views) {
    if (!seen.contains(page)) {
      throw std::logic_error("sketchbook: a view of page " + std::to_string(page) +
                             ", which is not in the book");
    }
  }
}

int Sketchbook::position(int number) const {
  const auto it = std::find(pages.begin(), pages.end(), number);
  return it == pages.end() ? -1 : static_cast<int>(it - pages.begin());
}

nlohmann::json toJson(const Sketchbook& book) {
  nlohmann::json out = {{"pages", book.pages},
                        {"current", book.current},
                        {"next_number", book.nextNumber},
                        {"auto_rotate", book.autoRotate}};
  if (!book.views.empty()) {
    nlohmann::json views = nlohmann::json::object();
    for (const auto& [page, v] : book.views) {
      views[std::to_string(page)] = {
          {"centre", {v.centre.x(), v.centre.y()}}, {"scale", v.scale}, {"angle", v.angle}};
    }
    out["views"] = std::move(views);
  }
  return out;
}

std::optional<view::Camera> currentPageCamera(const document::Document& doc,
                                              const view::Camera& like) {
  return pageCamera(doc, sketchbookOf(doc).current, like);
}

std::optional<int> pageAfter(const Sketchbook& book) {
  const int at = book.position(book.current);
  if (at < 0 || at + 1 >= static_cast<int>(book.pages.size())) {
    return std::nullopt;
  }
  return book.pages[static_cast<std::size_t>(at) + 1];
}

std::optional<int> pageBefore(const Sketchbook& book) {
  const int at = book.position(book.current);
  if (at <= 0) {
    return std::nullopt;
  }
  return book.pages[static_cast<std::size_t>(at) - 1];
}

std::optional<view::Camera> pageCamera(const document::Document& doc, int page,
                                       const view::Camera& like) {
  const Sketchbook book = sketchbookOf(doc);
  const auto it = book.views.find(page);
  if (it == book.views.end() || !view::isPaperCamera(like)) {
    return std::nullopt;
  }
  view::PaperView v = it->second;
  v.width = like.width;
  v.height = like.height;
  view::PaperNavigationOptions navigation;
  navigation.eyeHeight = like.eye.z();
  view::Camera c = view::paperCamera(v, navigation);
  c.nearClip = like.nearClip;
  c.farClip = like.farClip;
  return c;
}

Sketchbook sketchbookOf(const document::Document& doc) {
  const auto* book = doc.toolState.get<Sketchbook>(kBookKey);
  return book != nullptr ? *book : Sketchbook{};
}

int pageOf(const Sketchbook& book, const document::Curve& curve) {
  const int* page = curve.data.get<int>(kPageKey);
  return page != nullptr ? *page : book.current;
}

bool onCurrentPage(const document::Document& doc, const document::Curve& curve) {
  const int* page = curve.data.get<int>(kPageKey);
  if (page == nullptr) {
    return true;
  }
  const auto* book = doc.toolState.get<Sketchbook>(kBookKey);
  return *page == (book != nullptr ? book->current : Sketchbook{}.current);
}

std::vector<document::Id> hiddenCurves(const document::Document& doc) {
  std::vector<document::Id> out;
  for (const document::Layer& layer : doc.layers) {
    for (const document::Curve& c : layer.curves) {
      if (!onCurrentPage(doc, c)) {
        out.push_back(c.id);
      }
    }
  }
  return out;
}

std::vector<document::Id> hiddenItems(const document::Document& doc) {
  return document::withDependents(doc, hiddenCurves(doc));
}

std::vector<const document::Curve*> pageCurves(const document::Document& doc, int page) {
  const Sketchbook book = sketchbookOf(doc);
  std::vector<const document::Curve*> out;
  for (const document::Layer& layer : doc.layers) {
    for (const document::Curve& c : layer.curves) {
      if (pageOf(book, c) == page) {
        out.push_back(&c);
      }
    }
  }
  return out;
}

void validateSketchbook(const document::Document& doc) {
  const Sketchbook book = sketchbookOf(doc);
  book.validate();
  for (const document::Layer& layer : doc.layers) {
    for (const document::Curve& c : layer.curves) {
      if (book.position(pageOf(book, c)) < 0) {
        throw std::logic_error("sketchbook: curve " + c.id + " is on page " +
                               std::to_string(pageOf(book, c)) + ", which the book does not have");
      }
    }
  }
}

bool autoRotationApplies(const document::Document& doc, const view::Camera& camera) {
  return sketchbookOf(doc).autoRotate && view::isPaperCamera(camera);
}

}  // namespace skein::tools::sketchbook
