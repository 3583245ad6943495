// Edits applied directly to documents: replacement in place, references, tool state, layers,
// and exact reverts. validate() runs after every edit and every revert.
#include "skein/document/edit.h"
#include "skein/error.h"

#include <gtest/gtest.h>

namespace skein::document {
namespace {

// A selection as tool state: it refers to the curve it names.
struct Selection {
  Id curve;
  double along = 0.0;
  bool operator==(const Selection&) const = default;
};
nlohmann::json toJson(const Selection& s) {
  return {{"curve", s.curve}, {"along", s.along}};
}
std::vector<Id> referencesOf(const Selection& s) {
  return {s.curve};
}

Curve line(const Id& id, double y) {
  Curve c;
  c.id = id;
  c.points = {{0, y, 0}, {1, y, 0}};
  c.tool = "plane";
  c.type = "planar";
  return c;
}

Surface patch(const Id& id, std::vector<Id> boundary) {
  Surface s;
  s.id = id;
  s.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  s.triangles = {{0, 1, 2}};
  s.boundary = std::move(boundary);
  return s;
}

// A document with curves c1, c2, c3 on "base", surface s1 bounded by c1 and c2, volume v1 made
// from s1, and a layer "top" above.
Document sample() {
  Document doc;
  doc.addLayer("base");
  doc.addLayer("top");
  Edit e;
  for (int i = 1; i <= 3; ++i) {
    e.additions.push_back({"base", 0, line(doc.allocateId(ItemKind::Curve), i)});
  }
  e.additions.push_back({"base", 0, patch(doc.allocateId(ItemKind::Surface), {"c1", "c2"})});
  Volume v;
  v.id = doc.allocateId(ItemKind::Volume);
  v.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  v.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  v.surfaces = {"s1"};
  e.additions.push_back({"top", 0, v});
  applyEdit(doc, e);
  doc.validate();
  return doc;
}

TEST(Edit, AReplacementKeepsTheIdAndThePositionAndRevertsExactly) {
  Document doc = sample();
  const Document before = doc;
  Curve moved = line("c2", 7.0);
  moved.data.set("ink.weight", makeData<double>("ink.weight", 0.5));
  Edit e;
  e.replacements.push_back(moved);
  const AppliedEdit applied = applyEdit(doc, e);
  doc.validate();
  ASSERT_EQ(doc.layer("base").curves.size(), 3U);
  EXPECT_EQ(doc.layer("base").curves[1].id, "c2");  // same place in its list
  EXPECT_EQ(doc.layer("base").curves[1].points[0].y(), 7.0);
  EXPECT_EQ(*doc.layer("base").curves[1].data.get<double>("ink.weight"), 0.5);
  EXPECT_EQ(doc.findSurface("s1")->boundary, (std::vector<Id>{"c1", "c2"}));  // still holds
  revertEdit(doc, applied);
  doc.validate();
  EXPECT_EQ(doc, before);
}

TEST(Edit, ReplacingAndRemovingInOneEditRevertsToTheSameOrder) {
  Document doc = sample();
  const Id added = doc.allocateId(ItemKind::Curve);  // id counters are the session's business
  const Document before = doc;
  Edit e;
  e.replacements.push_back(line("c3", 9.0));
  e.removals = {"s1", "v1"};  // the volume goes with its surface
  e.additions.push_back({"top", 0, line(added, 4.0)});
  const AppliedEdit applied = applyEdit(doc, e);
  doc.validate();
  EXPECT_EQ(doc.layer("base").curves[2].points[0].y(), 9.0);
  EXPECT_EQ(doc.findSurface("s1"), nullptr);
  revertEdit(doc, applied);
  doc.validate();
  EXPECT_EQ(doc, before);
}

TEST(Edit, BadReplacementsAreRejectedAndLeaveTheDocumentAlone) {
  Document doc = sample();
  const Document before = doc;
  Edit missing;
  missing.replacements.push_back(line("c9", 0));
  EXPECT_THROW(applyEdit(doc, missing), InputError);
  Edit wrongKind;
  wrongKind.replacements.push_back(patch("c1", {}));
  EXPECT_THROW(applyEdit(doc, wrongKind), InputError);
  Edit twice;
  twice.replacements = {line("c1", 0), line("c1", 1)};
  EXPECT_THROW(applyEdit(doc, twice), InputError);
  Edit both;
  both.replacements.push_back(line("c3", 0));
  both.removals.push_back("c3");
  EXPECT_THROW(applyEdit(doc, both), InputError);
  EXPECT_EQ(doc, before);
}

TEST(Edit, RemovingACurveThatBoundsASurfaceIsRejected) {
  Document doc = sample();
  const Document before = doc;
  Edit e;
  e.removals.push_back("c1");
  try {
    applyEdit(doc, e);
    FAIL() << "expected an InputError";
  } catch (const InputError& err) {
    const std::string what = err.what();
    EXPECT_NE(what.find("surface 's1' refers to 'c1', which is removed"), std::string::npos)
        << what;
  }
  // Removing the surface alone leaves the volume made from it dangling: rejected too.
  e.removals = {"s1"};
  EXPECT_THROW(applyEdit(doc, e), InputError);
  // A replacement cannot point a surface at a curve that does not exist.
  Edit r;
  r.replacements.push_back(patch("s1", {"c1", "c42"}));
  EXPECT_THROW(applyEdit(doc, r), InputError);
  EXPECT_EQ(doc, before);
}

TEST(Edit, WithDependentsCascadesFromCurvesToSurfacesToVolumes) {
  const Document doc = sample();
  EXPECT_EQ(withDependents(doc, {"c2"}), (std::vector<Id>{"c2", "s1", "v1"}));
  EXPECT_EQ(withDependents(doc, {"c3"}), (std::vector<Id>{"c3"}));
  EXPECT_EQ(withDependents(doc, {"v1", "c1"}), (std::vector<Id>{"v1", "c1", "s1"}));
  Document copy = doc;
  Edit e;
  e.removals = withDependents(copy, {"c1"});
  applyEdit(copy, e);
  copy.validate();
  EXPECT_EQ(copy.curveCount(), 2U);
}

TEST(Edit, ToolStateIsUndoableAndItsReferencesAreChecked) {
  Document doc = sample();
  const Document before = doc;
  Edit select;
  select.stateChanges.push_back(
      {"auto.selection", makeData("auto.selection", Selection{"c3", 0.25})});
  const AppliedEdit a = applyEdit(doc, select);
  doc.validate();
  ASSERT_NE(doc.toolState.get<Selection>("auto.selection"), nullptr);
  EXPECT_EQ(doc.toolState.get<Selection>("auto.selection")->along, 0.25);
  EXPECT_EQ(doc.toolState.get<double>("auto.selection"), nullptr);  // another type: none

  // Removing the selected curve while the selection names it is rejected...
  Edit remove;
  remove.removals = {"c3"};
  EXPECT_THROW(applyEdit(doc, remove), InputError);
  // ...unless the same edit clears the state, as clearStateReferring() does.
  remove.stateChanges = clearStateReferring(doc, remove.removals);
  ASSERT_EQ(remove.stateChanges.size(), 1U);
  const AppliedEdit b = applyEdit(doc, remove);
  doc.validate();
  EXPECT_EQ(doc.toolState.find("auto.selection"), nullptr);

  revertEdit(doc, b);
  EXPECT_EQ(doc.toolState.get<Selection>("auto.selection")->curve, "c3");
  revertEdit(doc, a);
  doc.validate();
  EXPECT_EQ(doc, before);

  Edit dangling;
  dangling.stateChanges.push_back({"auto.selection", makeData("auto.selection", Selection{"c77"})});
  EXPECT_THROW(applyEdit(doc, dangling), InputError);
}

TEST(Edit, EngineDataComparesByValue) {
  DataMap a;
  DataMap b;
  a.set("x.heights", makeData("x.heights", std::vector<double>{1, 2}));
  b.set("x.heights", makeData("x.heights", std::vector<double>{1, 2}));
  EXPECT_EQ(a, b);  // different pointers, same value
  b.set("x.heights", makeData("x.heights", std::vector<double>{1, 3}));
  EXPECT_NE(a, b);
  b.set("x.heights", makeData("x.other_kind", std::vector<double>{1, 2}));
  EXPECT_NE(a, b);
  b.set("x.heights", nullptr);
  EXPECT_TRUE(b.empty());
  EXPECT_EQ(a.find("x.heights")->toJson(), nlohmann::json({1.0, 2.0}));
}

TEST(Edit, AddedLayersGoOnTopAndComeOffOnRevert) {
  Document doc = sample();
  const Id added = doc.allocateId(ItemKind::Curve);
  const Document before = doc;
  Edit e;
  e.addedLayers = {"armour"};
  e.additions.push_back({"armour", 0, line(added, 5)});
  const AppliedEdit applied = applyEdit(doc, e);
  doc.validate();
  EXPECT_EQ(doc.layers.back().name, "armour");
  EXPECT_EQ(doc.layer("armour").curves.size(), 1U);
  revertEdit(doc, applied);
  doc.validate();
  EXPECT_EQ(doc, before);
  Edit taken;
  taken.addedLayers = {"top"};
  EXPECT_THROW(applyEdit(doc, taken), InputError);
  EXPECT_EQ(doc.layers.size(), before.layers.size());
}

TEST(Document, PeekIdNamesTheIdsToComeWithoutTakingThem) {
  Document doc = sample();  // c1..c3, s1, v1 taken
  EXPECT_EQ(doc.peekId(ItemKind::Curve), "c4");
  EXPECT_EQ(doc.peekId(ItemKind::Curve, 2), "c6");
  EXPECT_EQ(doc.peekId(ItemKind::Surface), "s2");
  EXPECT_EQ(doc.allocateId(ItemKind::Curve), "c4");
  EXPECT_EQ(doc.peekId(ItemKind::Curve), "c5");
}

TEST(Document, ValidateChecksEveryReference) {
  Document doc = sample();
  doc.layer("top").volumes[0].surfaces = {"s9"};
  EXPECT_THROW(doc.validate(), std::logic_error);
  doc = sample();
  doc.toolState.set("auto.selection", makeData("auto.selection", Selection{"c8"}));
  EXPECT_THROW(doc.validate(), std::logic_error);
  doc = sample();
  doc.layer("base").curves[0].data.set("x.sel", makeData("x.sel", Selection{"s7"}));
  EXPECT_THROW(doc.validate(), std::logic_error);
  doc = sample();
  doc.layer("base").surfaces[0].data.set("x.sel", makeData("x.sel", Selection{"c9"}));
  EXPECT_THROW(doc.validate(), std::logic_error);
  doc = sample();
  doc.layer("top").volumes[0].data.set("x.sel", makeData("x.sel", Selection{"c9"}));
  EXPECT_THROW(doc.validate(), std::logic_error);
}

TEST(Document, ValidateChecksPatchGridsAndHexahedra) {
  Document doc = sample();
  Surface& s = doc.layer("base").surfaces[0];
  s.grid = {1, 3};  // 3 vertices: a 1 x 3 grid is consistent
  doc.validate();
  s.grid = {2, 2};  // 4 grid vertices, 3 present
  EXPECT_THROW(doc.validate(), std::logic_error);
  doc = sample();
  Volume& v = doc.layer("top").volumes[0];
  v.hex.vertices.assign(8, Vec3::Zero());
  v.hex.cells.push_back({0, 1, 2, 3, 4, 5, 6, 7});
  doc.validate();
  v.hex.cells.push_back({0, 1, 2, 3, 4, 5, 6, 8});  // vertex 8 of 8
  EXPECT_THROW(doc.validate(), std::logic_error);
}

TEST(Edit, AddedSurfaceDataMustReferToLiveItems) {
  Document doc = sample();
  Surface s = patch(doc.allocateId(ItemKind::Surface), {"c1"});
  s.data.set("x.sel", makeData("x.sel", Selection{"c7"}));
  Edit e;
  e.additions.push_back({"base", 0, s});
  const Document before = doc;
  EXPECT_THROW(applyEdit(doc, e), InputError);
  EXPECT_EQ(doc, before);
  e.additions[0] = {"base", 0, patch(s.id, {"c1"})};
  std::get<Surface>(e.additions[0].item).data.set("x.sel", makeData("x.sel", Selection{"c3"}));
  applyEdit(doc, e);
  doc.validate();
  const std::vector<Id> refs = itemReferences(doc.layer("base").surfaces.back());
  EXPECT_EQ(refs, (std::vector<Id>{"c1", "c3"}));
}

}  // namespace
}  // namespace skein::document
