#pragma once
// An edit is the undoable change a tool or command makes to a document: layers to add, items to
// add, items to replace in place (same id, same position), items to remove, and tool state to
// set. Applying an edit returns what it needs to be reverted exactly.
//
// References are checked: an edit that would leave a surface bounded by a removed curve, a volume
// made from a removed surface, or engine data / tool state naming a removed item is rejected.
// The delete command first widens its removals with withDependents(), so deleting a curve also
// deletes the surfaces it bounds and the volumes made from them, and clears state naming them.

#include "skein/document/document.h"

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace skein::document {

using Item = std::variant<Curve, Surface, Volume>;

// An item placed in a layer at a position of its kind's list.
struct PlacedItem {
  std::string layer;
  std::size_t index = 0;
  Item item;
};

// A tool-state value to set; a null value erases the key.
struct StateChange {
  std::string key;
  EngineDataPtr value;
};

// A change of one layer's visibility, lock or position (unset members stay as they are).
struct LayerChange {
  std::string layer;                  // an existing (or added in the same edit) layer
  std::optional<bool> visible;        // drawn or not
  std::optional<bool> locked;         // refuses strokes or not
  std::optional<std::size_t> moveTo;  // its new index, bottom = 0, < the layer count

  bool operator==(const LayerChange&) const = default;
};

struct Edit {
  std::string label;                     // what the user did, for the undo history ("plane stroke")
  std::vector<std::string> addedLayers;  // appended on top, in this order, before the items
  std::vector<PlacedItem> additions;     // index is ignored: items are appended in this order
  std::vector<Item> replacements;        // each replaces the item with its id, where it is
  std::vector<Id> removals;              // ids of curves, surfaces or volumes to remove
  std::vector<StateChange> stateChanges;  // applied in order
  std::vector<LayerChange> layerChanges;  // after the added layers, before the items, in order

  // True when the edit changes nothing.
  bool empty() const {
    return addedLayers.empty() && additions.empty() && replacements.empty() && removals.empty() &&
           stateChanges.empty() && layerChanges.empty();
  }
};

// What applyEdit() did, enough to revert it.
struct AppliedEdit {
  Edit edit;
  std::vector<PlacedItem> added;       // where each addition went
  std::vector<PlacedItem> replaced;    // the old values, where they were, in replacement order
  std::vector<PlacedItem> removed;     // what was removed and from where, in removal order
  std::vector<StateChange> oldState;   // the previous values of the changed keys, in change order
  std::vector<LayerChange> oldLayers;  // each changed layer's previous state, in change order
};

// Applies an edit. Ids in additions must be set (Document::allocateId), unused and distinct; a
// replacement must name an existing item of the same kind; removals must name distinct existing
// items; no id may be both replaced and removed; added layer names must be new; and every
// reference must hold afterwards. Throws InputError (document unchanged) otherwise.
AppliedEdit applyEdit(Document& doc, const Edit& edit);

// Undoes an applied edit, restoring the document to exactly its state before applyEdit().
// Precondition: the document is in the state applyEdit() left it in (later edits reverted).
void revertEdit(Document& doc, const AppliedEdit& applied);

// The id of an item.
const Id& itemId(const Item& item);
// The ids an item refers to: a surface's boundary curves, a volume's surfaces, and the
// references of a curve's engine data.
std::vector<Id> itemReferences(const Item& item);

// `ids` plus every item that refers to one of them, transitively (a surface bounded by a removed
// curve, a volume made from a removed surface), in a deterministic order: `ids` first, then
// dependents in document order.
std::vector<Id> withDependents(const Document& doc, const std::vector<Id>& ids);
// State changes that erase every tool-state key whose value refers to one of `ids`.
std::vector<StateChange> clearStateReferring(const Document& doc, const std::vector<Id>& ids);

}  // namespace skein::document
