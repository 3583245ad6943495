#include "skein/document/edit.h"

#include "skein/error.h"

#include <algorithm>
#include <array>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

namespace skein::document {
namespace {

template <typename T>
std::vector<T>& listFor(Layer& layer);
template <>
std::vector<Curve>& listFor<Curve>(Layer& layer) {
  return layer.curves;
}
template <>
std::vector<Surface>& listFor<Surface>(Layer& layer) {
  return layer.surfaces;
}
template <>
std::vector<Volume>& listFor<Volume>(Layer& layer) {
  return layer.volumes;
}

template <typename T>
constexpr const char* kindNameOf() {
  return std::is_same_v<T, Curve> ? "curve" : std::is_same_v<T, Surface> ? "surface" : "volume";
}

const char* kindName(const Item& item) {
  return std::visit([](const auto& x) { return kindNameOf<std::decay_t<decltype(x)>>(); }, item);
}

// Where an item is: its layer, its index in its kind's list, and its kind (Item's index).
struct Location {
  std::size_t layer = 0;
  std::size_t index = 0;
  std::size_t kind = 0;
};

std::optional<Location> locate(const Document& doc, const Id& id) {
  for (std::size_t l = 0; l < doc.layers.size(); ++l) {
    const Layer& layer = doc.layers[l];
    std::optional<Location> found;
    auto tryList = [&](const auto& list, std::size_t kind) {
      for (std::size_t i = 0; i < list.size() && !found; ++i) {
        if (list[i].id == id) {
          found = Location{l, i, kind};
        }
      }
    };
    tryList(layer.curves, 0);
    tryList(layer.surfaces, 1);
    tryList(layer.volumes, 2);
    if (found) {
      return found;
    }
  }
  return std::nullopt;
}

// Copies (or, from a non-const document, moves) the item at `at` out as a PlacedItem.
template <typename Doc>
PlacedItem itemAt(Doc& doc, const Location& at) {
  auto& layer = doc.layers[at.layer];
  auto take = [&](auto& list) -> Item {
    if constexpr (std::is_const_v<Doc>) {
      return Item(list[at.index]);
    } else {
      return Item(std::move(list[at.index]));
    }
  };
  Item item = at.kind == 0   ? take(layer.curves)
              : at.kind == 1 ? take(layer.surfaces)
                             : take(layer.volumes);
  return PlacedItem{layer.name, at.index, std::move(item)};
}

// Finds and removes the item with this id; returns where it was.
std::optional<PlacedItem> takeItem(Document& doc, const Id& id) {
  const std::optional<Location> at = locate(doc, id);
  if (!at) {
    return std::nullopt;
  }
  PlacedItem placed = itemAt(doc, *at);
  std::visit(
      [&](const auto& item) {
        using T = std::decay_t<decltype(item)>;
        auto& list = listFor<T>(doc.layers[at->layer]);
        list.erase(list.begin() + static_cast<std::ptrdiff_t>(at->index));
      },
      placed.item);
  return placed;
}

void insertAt(Document& doc, const PlacedItem& placed) {
  Layer& layer = doc.layer(placed.layer);
  std::visit(
      [&](const auto& item) {
        using T = std::decay_t<decltype(item)>;
        auto& list = listFor<T>(layer);
        list.insert(list.begin() + static_cast<std::ptrdiff_t>(placed.index), item);
      },
      placed.item);
}

// Overwrites the item at its place (same layer, same index); the kinds must match.
void putAt(Document& doc, const PlacedItem& placed) {
  Layer& layer = doc.layer(placed.layer);
  std::visit(
      [&](const auto& item) {
        using T = std::decay_t<decltype(item)>;
        listFor<T>(layer).at(placed.index) = item;
      },
      placed.item);
}

// Checks that every reference holds once the edit is applied: the items that stay (not removed,
// not replaced), the replacements and the additions, read in place (nothing is copied).
void checkReferences(const Document& doc, const Edit& edit, const std::set<Id>& removing) {
  std::set<Id> replaced;
  for (const Item& r : edit.replacements) {
    replaced.insert(itemId(r));
  }
  const auto stays = [&](const Id& id) { return !removing.contains(id) && !replaced.contains(id); };
  // Visits every item of the document after the edit.
  const auto forEachAfter = [&](const auto& visit) {
    for (const Layer& l : doc.layers) {
      for (const Curve& x : l.curves) {
        if (stays(x.id)) {
          visit(x);
        }
      }
      for (const Surface& x : l.surfaces) {
        if (stays(x.id)) {
          visit(x);
        }
      }
      for (const Volume& x : l.volumes) {
        if (stays(x.id)) {
          visit(x);
        }
      }
    }
    for (const Item& r : edit.replacements) {
      std::visit(visit, r);
    }
    for (const PlacedItem& a : edit.additions) {
      std::visit(visit, a.item);
    }
  };
  std::set<Id> curves;
  std::set<Id> surfaces;
  std::set<Id> all;
  forEachAfter([&](const auto& x) {
    using T = std::decay_t<decltype(x)>;
    all.insert(x.id);
    if constexpr (std::is_same_v<T, Curve>) {
      curves.insert(x.id);
    } else if constexpr (std::is_same_v<T, Surface>) {
      surfaces.insert(x.id);
    }
  });
  forEachAfter([&](const auto& x) {
    using T = std::decay_t<decltype(x)>;
    auto require = [&](const Id& ref, const std::set<Id>& among) {
      if (!among.contains(ref)) {
        const std::string why =
            removing.contains(ref) ? "is removed by this edit" : "does not exist";
        throw InputError(std::string(kindNameOf<T>()) + " '" + x.id + "' refers to '" + ref +
                         "', which " + why +
                         " (remove the dependent item too; the delete command does this)");
      }
    };
    if constexpr (std::is_same_v<T, Surface>) {
      for (const Id& b : x.boundary) {
        require(b, curves);
      }
    } else if constexpr (std::is_same_v<T, Volume>) {
      for (const Id& b : x.surfaces) {
        require(b, surfaces);
      }
    }
    for (const auto& [key, value] : x.data.values()) {  // curves, surfaces and volumes alike
      for (const Id& ref : value->references()) {
        require(ref, all);
      }
    }
  });
  // Tool state after the edit.
  DataMap state = doc.toolState;
  for (const StateChange& change : edit.stateChanges) {
    if (change.key.empty()) {
      throw InputError("edit: a tool-state change has an empty key");
    }
    state.set(change.key, change.value);
  }
  for (const auto& [key, value] : state.values()) {
    for (const Id& ref : value->references()) {
      if (!all.contains(ref)) {
        throw InputError("tool state '" + key + "' refers to '" + ref +
                         "', which is removed or does not exist");
      }
    }
  }
}

}  // namespace

const Id& itemId(const Item& item) {
  return std::visit([](const auto& x) -> const Id& { return x.id; }, item);
}

std::vector<Id> itemReferences(const Item& item) {
  std::vector<Id> out;
  auto addDataRefs = [&out](const DataMap& data) {
    for (const auto& [key, value] : data.values()) {
      const std::vector<Id> refs = value->references();
      out.insert(out.end(), refs.begin(), refs.end());
    }
  };
  if (const auto* s = std::get_if<Surface>(&item)) {
    out = s->boundary;
    addDataRefs(s->data);
  } else if (const auto* v = std::get_if<Volume>(&item)) {
    out = v->surfaces;
    addDataRefs(v->data);
  } else if (const auto* c = std::get_if<Curve>(&item)) {
    addDataRefs(c->data);
  }
  return out;
}

namespace {

// Moves the layer at index `from` to index `to`, keeping the order of the others.
void moveLayer(Document& doc, std::size_t from, std::size_t to) {
  Layer moved = std::move(doc.layers[from]);
  doc.layers.erase(doc.layers.begin() + static_cast<std::ptrdiff_t>(from));
  doc.layers.insert(doc.layers.begin() + static_cast<std::ptrdiff_t>(to), std::move(moved));
}

}  // namespace

AppliedEdit applyEdit(Document& doc, const Edit& edit) {
  // Check everything first so that a bad edit leaves the document untouched.
  std::set<std::string> newLayers;
  for (const std::string& name : edit.addedLayers) {
    if (name.empty() || doc.hasLayer(name) || !newLayers.insert(name).second) {
      throw InputError("edit: layer name '" + name + "' is empty or already used");
    }
  }
  auto layerExists = [&](const std::string& name) {
    if (!newLayers.contains(name)) {
      doc.layer(name);  // throws for an unknown layer
    }
  };
  std::set<Id> seen;
  for (const PlacedItem& a : edit.additions) {
    layerExists(a.layer);
    if (itemId(a.item).empty()) {
      throw InputError("edit: an added item has no id");
    }
    if (doc.layerOf(itemId(a.item)) != nullptr || !seen.insert(itemId(a.item)).second) {
      throw InputError("edit: id '" + itemId(a.item) + "' is already in the document");
    }
  }
  std::set<Id> replacing;
  for (const Item& r : edit.replacements) {
    const std::optional<Location> old = locate(doc, itemId(r));
    if (!old) {
      throw InputError("edit: cannot replace '" + itemId(r) + "': no such item");
    }
    if (old->kind != r.index()) {
      constexpr std::array<const char*, 3> kKinds = {"curve", "surface", "volume"};
      throw InputError("edit: cannot replace " + std::string(kKinds.at(old->kind)) + " '" +
                       itemId(r) + "' with a " + kindName(r));
    }
    if (!replacing.insert(itemId(r)).second) {
      throw InputError("edit: '" + itemId(r) + "' is replaced twice");
    }
  }
  std::set<Id> removing;
  for (const Id& id : edit.removals) {
    if (doc.layerOf(id) == nullptr) {
      throw InputError("no curve, surface or volume with id '" + id + "'");
    }
    if (!removing.insert(id).second) {
      throw InputError("id '" + id + "' is listed twice");
    }
    if (replacing.contains(id)) {
      throw InputError("edit: '" + id + "' is both replaced and removed");
    }
  }
  checkReferences(doc, edit, removing);
  const std::size_t layerCount = doc.layers.size() + edit.addedLayers.size();
  for (const LayerChange& change : edit.layerChanges) {
    layerExists(change.layer);
    if (change.moveTo && *change.moveTo >= layerCount) {
      throw InputError("edit: cannot move layer '" + change.layer + "' to index " +
                       std::to_string(*change.moveTo) + "; expected an index below " +
                       std::to_string(layerCount));
    }
  }

  AppliedEdit applied{edit, {}, {}, {}, {}, {}};
  for (const std::string& name : edit.addedLayers) {
    doc.addLayer(name);
  }
  for (const LayerChange& change : edit.layerChanges) {
    const std::size_t at = doc.layerIndex(change.layer);
    Layer& l = doc.layers[at];
    applied.oldLayers.push_back({change.layer, l.visible, l.locked, at});
    l.visible = change.visible.value_or(l.visible);
    l.locked = change.locked.value_or(l.locked);
    if (change.moveTo && *change.moveTo != at) {
      moveLayer(doc, at, *change.moveTo);
    }
  }
  for (const Item& r : edit.replacements) {
    PlacedItem old = itemAt(std::as_const(doc), locate(doc, itemId(r)).value());
    putAt(doc, PlacedItem{old.layer, old.index, r});
    applied.replaced.push_back(std::move(old));
  }
  for (const Id& id : edit.removals) {
    applied.removed.push_back(takeItem(doc, id).value());
  }
  for (const PlacedItem& a : edit.additions) {
    Layer& layer = doc.layer(a.layer);
    std::visit(
        [&](const auto& item) {
          using T = std::decay_t<decltype(item)>;
          auto& list = listFor<T>(layer);
          applied.added.push_back(PlacedItem{a.layer, list.size(), a.item});
          list.push_back(item);
        },
        a.item);
  }
  for (const StateChange& change : edit.stateChanges) {
    applied.oldState.push_back({change.key, doc.toolState.find(change.key)});
    doc.toolState.set(change.key, change.value);
  }
  return applied;
}

void revertEdit(Document& doc, const AppliedEdit& applied) {
  for (auto it = applied.oldState.rbegin(); it != applied.oldState.rend(); ++it) {
    doc.toolState.set(it->key, it->value);
  }
  for (auto it = applied.added.rbegin(); it != applied.added.rend(); ++it) {
    if (!takeItem(doc, itemId(it->item))) {
      throw std::logic_error("revertEdit: added item '" + itemId(it->item) + "' is missing");
    }
  }
  for (auto it = applied.removed.rbegin(); it != applied.removed.rend(); ++it) {
    insertAt(doc, *it);
  }
  for (auto it = applied.replaced.rbegin(); it != applied.replaced.rend(); ++it) {
    putAt(doc, *it);
  }
  for (auto it = applied.oldLayers.rbegin(); it != applied.oldLayers.rend(); ++it) {
    const std::size_t at = doc.layerIndex(it->layer);
    Layer& l = doc.layers[at];
    l.visible = it->visible.value_or(l.visible);
    l.locked = it->locked.value_or(l.locked);
    if (it->moveTo && *it->moveTo != at) {
      moveLayer(doc, at, *it->moveTo);
    }
  }
  for (auto it = applied.edit.addedLayers.rbegin(); it != applied.edit.addedLayers.rend(); ++it) {
    if (doc.layers.empty() || doc.layers.back().name != *it) {
      throw std::logic_error("revertEdit: added layer '" + *it + "' is not on top");
    }
    doc.layers.pop_back();
  }
}

std::vector<Id> withDependents(const Document& doc, const std::vector<Id>& ids) {
  std::vector<Id> out = ids;
  std::set<Id> in(ids.begin(), ids.end());
  for (bool grew = true; grew;) {
    grew = false;
    for (const Layer& l : doc.layers) {
      auto visit = [&](const auto& list) {
        for (const auto& x : list) {
          if (in.contains(x.id)) {
            continue;
          }
          const std::vector<Id> refs = itemReferences(Item(x));
          if (std::ranges::any_of(refs, [&in](const Id& r) { return in.contains(r); })) {
            in.insert(x.id);
            out.push_back(x.id);
            grew = true;
          }
        }
      };
      visit(l.curves);
      visit(l.surfaces);
      visit(l.volumes);
    }
  }
  return out;
}

std::vector<StateChange> clearStateReferring(const Document& doc, const std::vector<Id>& ids) {
  const std::set<Id> gone(ids.begin(), ids.end());
  std::vector<StateChange> out;
  for (const auto& [key, value] : doc.toolState.values()) {
    const std::vector<Id> refs = value->references();
    if (std::ranges::any_of(refs, [&gone](const Id& r) { return gone.contains(r); })) {
      out.push_back({key, nullptr});
    }
  }
  return out;
}

}  // namespace skein::document
