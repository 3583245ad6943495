#include "skein/document/edit.h"

#include "skein/error.h"

#include <algorithm>
#include <optional>
#include <set>
#include <stdexcept>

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

const char* kindName(const Item& item) {
  return std::visit(
      [](const auto& x) -> const char* {
        using T = std::decay_t<decltype(x)>;
        return std::is_same_v<T, Curve>     ? "curve"
               : std::is_same_v<T, Surface> ? "surface"
                                            : "volume";
      },
      item);
}

// Finds the item with this id; returns where it is (with a copy of it).
std::optional<PlacedItem> findItem(const Document& doc, const Id& id) {
  for (const Layer& layer : doc.layers) {
    std::optional<PlacedItem> found;
    auto tryList = [&](const auto& list) {
      for (std::size_t i = 0; i < list.size() && !found; ++i) {
        if (list[i].id == id) {
          found = PlacedItem{layer.name, i, Item(list[i])};
        }
      }
    };
    tryList(layer.curves);
    tryList(layer.surfaces);
    tryList(layer.volumes);
    if (found) {
      return found;
    }
  }
  return std::nullopt;
}

// Finds and removes the item with this id; returns where it was.
std::optional<PlacedItem> takeItem(Document& doc, const Id& id) {
  std::optional<PlacedItem> found = findItem(doc, id);
  if (found) {
    std::visit(
        [&](const auto& item) {
          using T = std::decay_t<decltype(item)>;
          auto& list = listFor<T>(doc.layer(found->layer));
          list.erase(list.begin() + static_cast<std::ptrdiff_t>(found->index));
        },
        found->item);
  }
  return found;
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

// Every item of the document after the edit, by id, for reference checks: what exists now,
// minus removals, with replacements, plus additions.
struct ItemsAfter {
  std::set<Id> curves;
  std::set<Id> surfaces;
  std::set<Id> all;
  void add(const Item& item) {
    const Id& id = itemId(item);
    all.insert(id);
    if (std::holds_alternative<Curve>(item)) {
      curves.insert(id);
    } else if (std::holds_alternative<Surface>(item)) {
      surfaces.insert(id);
    }
  }
};

void checkReferences(const Document& doc, const Edit& edit, const std::set<Id>& removing) {
  ItemsAfter after;
  std::vector<Item> items;  // every item after the edit
  std::set<Id> replaced;
  for (const Item& r : edit.replacements) {
    replaced.insert(itemId(r));
  }
  for (const Layer& l : doc.layers) {
    auto collect = [&](const auto& list) {
      for (const auto& x : list) {
        if (!removing.contains(x.id) && !replaced.contains(x.id)) {
          after.add(Item(x));
          items.emplace_back(x);
        }
      }
    };
    collect(l.curves);
    collect(l.surfaces);
    collect(l.volumes);
  }
  for (const Item& r : edit.replacements) {
    after.add(r);
    items.push_back(r);
  }
  for (const PlacedItem& a : edit.additions) {
    after.add(a.item);
    items.push_back(a.item);
  }
  auto missing = [&](const Id& ref, const Item& owner) {
    std::string why = removing.contains(ref) ? "is removed by this edit" : "does not exist";
    throw InputError(std::string(kindName(owner)) + " '" + itemId(owner) + "' refers to '" + ref +
                     "', which " + why +
                     " (remove the dependent item too; the delete command does this)");
  };
  for (const Item& item : items) {
    if (const auto* s = std::get_if<Surface>(&item)) {
      for (const Id& b : s->boundary) {
        if (!after.curves.contains(b)) {
          missing(b, item);
        }
      }
    } else if (const auto* v = std::get_if<Volume>(&item)) {
      for (const Id& b : v->surfaces) {
        if (!after.surfaces.contains(b)) {
          missing(b, item);
        }
      }
    }
    if (const auto* c = std::get_if<Curve>(&item)) {
      for (const auto& [key, value] : c->data.values()) {
        for (const Id& ref : value->references()) {
          if (!after.all.contains(ref)) {
            missing(ref, item);
          }
        }
      }
    }
  }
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
      if (!after.all.contains(ref)) {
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
  if (const auto* s = std::get_if<Surface>(&item)) {
    out = s->boundary;
  } else if (const auto* v = std::get_if<Volume>(&item)) {
    out = v->surfaces;
  } else if (const auto* c = std::get_if<Curve>(&item)) {
    for (const auto& [key, value] : c->data.values()) {
      const std::vector<Id> refs = value->references();
      out.insert(out.end(), refs.begin(), refs.end());
    }
  }
  return out;
}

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
    const std::optional<PlacedItem> old = findItem(doc, itemId(r));
    if (!old) {
      throw InputError("edit: cannot replace '" + itemId(r) + "': no such item");
    }
    if (old->item.index() != r.index()) {
      throw InputError("edit: cannot replace " + std::string(kindName(old->item)) + " '" +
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

  AppliedEdit applied{edit, {}, {}, {}, {}};
  for (const std::string& name : edit.addedLayers) {
    doc.addLayer(name);
  }
  for (const Item& r : edit.replacements) {
    PlacedItem old = findItem(doc, itemId(r)).value();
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
