// The document controller without a window: opening, naming, saving, the journal following the
// document, and recovering unsaved work after a crash. Documents never lose work.
#include "app/document_controller.h"

#include "skein/error.h"
#include "skein/io/model_export.h"
#include "skein/io/model_json.h"
#include "skein/io/session_replay.h"
#include "skein/io/text_file.h"

#include "support/test_output.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace skein::app {
namespace {

namespace fs = std::filesystem;
const fs::path kSessions = fs::path(skein::testing::testDataDir()) / "sessions";

session::CommandEvent undo() {
  return session::CommandEvent{"undo", nlohmann::json::object()};
}

std::string contents(const fs::path& p) {
  return io::readTextFile(p);
}

// Changes the current folder for one scope.
class InFolder {
 public:
  explicit InFolder(const fs::path& dir) : previous_(fs::current_path()) { fs::current_path(dir); }
  ~InFolder() { fs::current_path(previous_); }
  InFolder(const InFolder&) = delete;
  InFolder& operator=(const InFolder&) = delete;

 private:
  fs::path previous_;
};

// A copy of plane_basic.json (relative mesh paths made absolute by saving it there).
fs::path copyOfPlaneBasic(const fs::path& path) {
  DocumentController source(kSessions / "plane_basic.json", findDefaultScene(),
                            path.parent_path() / "source.journal.jsonl");
  EXPECT_TRUE(source.saveAs(path)) << source.status();
  return path;
}

TEST(DocumentController, ARelativePathIsMadeAbsoluteOnOpeningAndSavingWorksFromAnywhere) {
  const fs::path dir = skein::testing::freshTestDir();
  fs::create_directories(dir / "elsewhere");
  copyOfPlaneBasic(dir / "rel.json");
  std::unique_ptr<DocumentController> doc;
  {
    InFolder in(dir);
    doc = std::make_unique<DocumentController>(fs::path("rel.json"), findDefaultScene());
    EXPECT_TRUE(doc->documentPath().is_absolute());
    EXPECT_EQ(doc->documentPath(), dir / "rel.json");
    EXPECT_EQ(doc->journalPath(), dir / "rel.json.journal.jsonl");
    ASSERT_TRUE(doc->submit(undo()));
    ASSERT_TRUE(doc->save()) << doc->status();  // was "cannot make absolute path"
  }
  InFolder elsewhere(dir / "elsewhere");
  ASSERT_TRUE(doc->submit(undo()));
  ASSERT_TRUE(doc->save()) << doc->status();
  EXPECT_FALSE(fs::exists(dir / "elsewhere" / "rel.json"));
  EXPECT_EQ(io::readSessionFile(dir / "rel.json").events.size(), doc->session().events().size());
  // A relative save-as name is taken from the current folder, once.
  ASSERT_TRUE(doc->saveAs("again.json")) << doc->status();
  EXPECT_EQ(doc->documentPath(), dir / "elsewhere" / "again.json");
  EXPECT_EQ(io::replaySessionFile(dir / "elsewhere" / "again.json")->document().curveCount(),
            doc->session().document().curveCount());
}

TEST(DocumentController, TheExportMenuWritesEachFormatBesideTheDocument) {
  const fs::path dir = skein::testing::freshTestDir();
  DocumentController doc(copyOfPlaneBasic(dir / "sketch.json"), findDefaultScene());
  EXPECT_EQ(doc.exportPath(io::ExportFormat::Step), dir / "sketch.step");
  EXPECT_EQ(doc.exportPath(io::ExportFormat::Glb), dir / "sketch.glb");
  for (const io::ExportFormat format :
       {io::ExportFormat::Obj, io::ExportFormat::Ply, io::ExportFormat::Glb, io::ExportFormat::Step,
        io::ExportFormat::Iges}) {
    const fs::path path = doc.exportPath(format);
    ASSERT_TRUE(doc.exportTo(path)) << doc.status();
    EXPECT_EQ(doc.status(), "exported " + path.string());
    EXPECT_EQ(contents(path), io::exportBytes(doc.session().document(), format));
  }
  EXPECT_TRUE(contents(dir / "sketch.step").starts_with("ISO-10303-21;"));
  // Exporting is not an event: the document stays saved.
  EXPECT_FALSE(doc.dirty());
  // Nothing to export, or an unknown extension: the status says why and nothing is written.
  EXPECT_FALSE(doc.exportTo(doc.exportPath(io::ExportFormat::Vtu)));
  EXPECT_NE(doc.status().find("not exported: " + (dir / "sketch.vtu").string() +
                              ": VTU export: expected a volume with hexahedral elements"),
            std::string::npos)
      << doc.status();
  EXPECT_FALSE(fs::exists(dir / "sketch.vtu"));
  {
    InFolder in(dir);
    EXPECT_FALSE(doc.exportTo("chosen.fbx"));
    EXPECT_NE(doc.status().find("expected an export file extension"), std::string::npos);
    ASSERT_TRUE(doc.exportTo("chosen.PLY")) << doc.status();  // relative to the working folder
  }
  EXPECT_TRUE(contents(dir / "chosen.PLY").starts_with("ply\n"));
  EXPECT_FALSE(fs::exists(dir / "chosen.fbx"));
}

TEST(DocumentController, AnUntitledDocumentNeverReplacesAnEarlierSketch) {
  const fs::path dir = skein::testing::freshTestDir();
  std::ofstream(dir / "untitled.skein.json") << "an earlier sketch\n";
  InFolder in(dir);
  DocumentController second(std::nullopt, findDefaultScene());
  EXPECT_EQ(second.documentPath(), dir / "untitled-2.skein.json");
  EXPECT_TRUE(second.documentPath().is_absolute());
  ASSERT_TRUE(second.save()) << second.status();
  EXPECT_EQ(contents(dir / "untitled.skein.json"), "an earlier sketch\n");
  EXPECT_TRUE(fs::exists(dir / "untitled-2.skein.json"));
  ASSERT_TRUE(second.save()) << second.status();  // its own file now: saved again in place
  EXPECT_EQ(second.documentPath(), dir / "untitled-2.skein.json");

  // The name picked on opening is taken before the first save: the next free name, and the
  // journal follows.
  DocumentController third(std::nullopt, findDefaultScene());
  EXPECT_EQ(third.documentPath(), dir / "untitled-3.skein.json");
  ASSERT_TRUE(third.submit(undo()));
  std::ofstream(dir / "untitled-3.skein.json") << "written by someone else\n";
  ASSERT_TRUE(third.save()) << third.status();
  EXPECT_EQ(contents(dir / "untitled-3.skein.json"), "written by someone else\n");
  EXPECT_EQ(third.documentPath(), dir / "untitled-4.skein.json");
  EXPECT_EQ(third.journalPath(), dir / "untitled-4.skein.json.journal.jsonl");
  EXPECT_FALSE(fs::exists(dir / "untitled-3.skein.json.journal.jsonl"));
  EXPECT_EQ(io::readSessionFile(third.journalPath()).events, third.session().events());
}

TEST(DocumentController, SaveAsRefusesToReplaceAFileTheDocumentDidNotOpenOrSave) {
  const fs::path dir = skein::testing::freshTestDir();
  const fs::path a = copyOfPlaneBasic(dir / "a.json");
  std::ofstream(dir / "b.json") << "precious\n";
  DocumentController doc(a, findDefaultScene());
  ASSERT_TRUE(doc.submit(undo()));
  EXPECT_FALSE(doc.saveAs(dir / "b.json"));
  EXPECT_EQ(contents(dir / "b.json"), "precious\n");
  ASSERT_TRUE(doc.refusedOverwrite().has_value());
  EXPECT_EQ(*doc.refusedOverwrite(), dir / "b.json");
  EXPECT_NE(doc.status().find("already exists"), std::string::npos) << doc.status();
  EXPECT_EQ(doc.takeRefusedOverwrite(), dir / "b.json");  // the app asks once per refusal
  EXPECT_FALSE(doc.takeRefusedOverwrite().has_value());
  EXPECT_EQ(doc.documentPath(), a);
  EXPECT_TRUE(doc.dirty());
  // Confirmed (the app asks): replaced.
  ASSERT_TRUE(doc.saveAs(dir / "b.json", true)) << doc.status();
  EXPECT_FALSE(doc.refusedOverwrite().has_value());
  EXPECT_EQ(io::readSessionFile(dir / "b.json").events.size(), doc.session().events().size());
  // Files it opened or saved are its own: no question.
  ASSERT_TRUE(doc.submit(undo()));
  EXPECT_TRUE(doc.save()) << doc.status();
  EXPECT_TRUE(doc.saveAs(a)) << doc.status();
  // save() refuses too, when the document's own name is a file it never wrote.
  DocumentController mesh(fs::path(skein::testing::testDataDir()) / "meshes" / "pyramid.obj",
                          findDefaultScene(), dir / "mesh.journal.jsonl");
  EXPECT_FALSE(mesh.saveAs(a));
  EXPECT_EQ(io::readSessionFile(a).events.size(), doc.session().events().size());
}

TEST(DocumentController, TheJournalFollowsTheDocumentOnSaveAs) {
  const fs::path dir = skein::testing::freshTestDir();
  const fs::path doc = copyOfPlaneBasic(dir / "doc.json");
  {
    DocumentController c(doc, findDefaultScene());
    ASSERT_TRUE(c.submit(undo()));
    ASSERT_TRUE(c.saveAs(dir / "renamed.json")) << c.status();
    EXPECT_EQ(c.journalPath(), dir / "renamed.json.journal.jsonl");
    EXPECT_FALSE(fs::exists(dir / "doc.json.journal.jsonl"));  // removed once the new one is in
    // The new journal has every event, and gets the next ones.
    ASSERT_TRUE(c.submit(undo()));
    const auto journalled = io::readSessionFile(c.journalPath()).events;
    EXPECT_EQ(journalled, c.session().events());
  }  // a crash: the last undo is only in the journal
  DocumentController reopened(dir / "renamed.json", findDefaultScene());
  ASSERT_TRUE(reopened.pendingRecovery().has_value());
  EXPECT_EQ(reopened.pendingRecovery()->unsaved, 1U);
  ASSERT_TRUE(reopened.resolveRecovery(RecoveryChoice::Recover)) << reopened.status();
  const auto saved = io::readSessionFile(dir / "renamed.json").events;
  EXPECT_EQ(reopened.session().events().size(), saved.size() + 1);
  // The old document opens cleanly: its journal went with the document.
  DocumentController old(doc, findDefaultScene());
  EXPECT_FALSE(old.pendingRecovery().has_value());
}

TEST(DocumentController, RecoveryIsOfferedAndRecoversUnderTheDocumentsName) {
  const fs::path dir = skein::testing::freshTestDir();
  const fs::path doc = copyOfPlaneBasic(dir / "doc.json");
  const fs::path journal = dir / "doc.json.journal.jsonl";
  std::size_t crashedEvents = 0;
  {
    DocumentController crashed(doc, findDefaultScene());
    ASSERT_TRUE(crashed.submit(undo()));
    ASSERT_TRUE(crashed.submit(undo()));
    crashedEvents = crashed.session().events().size();
  }
  DocumentController c(doc, findDefaultScene());
  ASSERT_TRUE(c.pendingRecovery().has_value());
  const PendingRecovery pending = *c.pendingRecovery();
  EXPECT_EQ(pending.backup, fs::path(journal.string() + ".bak"));
  EXPECT_TRUE(fs::exists(pending.backup));
  EXPECT_EQ(pending.journalled, crashedEvents);
  EXPECT_EQ(pending.unsaved, 2U);
  EXPECT_TRUE(pending.problem.empty());
  EXPECT_EQ(pending.modified.size(), 16U) << pending.modified;  // "2026-12-14 14:30"
  const std::string question = recoveryQuestion(pending, c.documentPath());
  EXPECT_NE(question.find("Recover unsaved work from " + pending.modified), std::string::npos);
  EXPECT_NE(question.find("2 of its"), std::string::npos) << question;
  EXPECT_FALSE(c.dirty());

  ASSERT_TRUE(c.resolveRecovery(RecoveryChoice::Recover)) << c.status();
  EXPECT_FALSE(c.pendingRecovery().has_value());
  EXPECT_EQ(c.documentPath(), doc);
  EXPECT_TRUE(c.dirty());
  EXPECT_EQ(c.session().events().size(), crashedEvents);
  EXPECT_FALSE(fs::exists(pending.backup));  // the new journal holds it all
  EXPECT_EQ(io::readSessionFile(c.journalPath()).events, c.session().events());
  ASSERT_TRUE(c.save()) << c.status();
  EXPECT_FALSE(c.dirty());
  EXPECT_EQ(io::readSessionFile(doc).events, c.session().events());
  EXPECT_FALSE(c.resolveRecovery(RecoveryChoice::Recover));  // nothing pending any more
}

TEST(DocumentController, KeepingOrDiscardingARecoveryLeavesTheBackup) {
  const fs::path dir = skein::testing::freshTestDir();
  const fs::path doc = copyOfPlaneBasic(dir / "doc.json");
  for (const RecoveryChoice choice : {RecoveryChoice::KeepAsBackup, RecoveryChoice::Discard}) {
    {
      DocumentController crashed(doc, findDefaultScene());
      ASSERT_TRUE(crashed.submit(undo()));
    }
    DocumentController c(doc, findDefaultScene());
    ASSERT_TRUE(c.pendingRecovery().has_value());
    const fs::path backup = c.pendingRecovery()->backup;
    ASSERT_TRUE(c.resolveRecovery(choice));
    EXPECT_FALSE(c.pendingRecovery().has_value());
    EXPECT_TRUE(fs::exists(backup));
    EXPECT_NE(c.status().find(backup.string()), std::string::npos) << c.status();
    EXPECT_FALSE(c.dirty());
  }
  EXPECT_TRUE(fs::exists(dir / "doc.json.journal.jsonl.bak"));
  EXPECT_TRUE(fs::exists(dir / "doc.json.journal.jsonl.1.bak"));
  // Opening a backup recovers its document under the document's own name, unsaved.
  DocumentController fromBackup(dir / "doc.json.journal.jsonl.1.bak", findDefaultScene());
  EXPECT_EQ(fromBackup.documentPath(), doc);
  EXPECT_TRUE(fromBackup.dirty());
  EXPECT_TRUE(fromBackup.save()) << fromBackup.status();
  // A journal named otherwise belongs to no document: "y.json" is not replaced without asking.
  fs::copy_file(dir / "doc.json.journal.jsonl.bak", dir / "y.jsonl");
  std::ofstream(dir / "y.json") << "precious\n";
  DocumentController other(dir / "y.jsonl", findDefaultScene());
  EXPECT_EQ(other.documentPath(), dir / "y.json");
  EXPECT_FALSE(other.save());
  EXPECT_EQ(contents(dir / "y.json"), "precious\n");
}

TEST(DocumentController, RecoveringRefusesOnceTheDocumentHasChanged) {
  const fs::path dir = skein::testing::freshTestDir();
  const fs::path doc = copyOfPlaneBasic(dir / "doc.json");
  {
    DocumentController crashed(doc, findDefaultScene());
    ASSERT_TRUE(crashed.submit(undo()));
  }
  DocumentController c(doc, findDefaultScene());
  ASSERT_TRUE(c.pendingRecovery().has_value());
  ASSERT_TRUE(c.submit(undo()));
  EXPECT_FALSE(c.resolveRecovery(RecoveryChoice::Recover));
  EXPECT_NE(c.status().find("open " + c.pendingRecovery()->backup.string()), std::string::npos)
      << c.status();
  EXPECT_TRUE(fs::exists(c.pendingRecovery()->backup));
}

TEST(DocumentController, AnUnreadableEarlierJournalIsKeptAndNamedInThePrompt) {
  const fs::path dir = skein::testing::freshTestDir();
  const fs::path doc = copyOfPlaneBasic(dir / "doc.json");
  std::ofstream(dir / "doc.json.journal.jsonl") << "not a journal\n";
  DocumentController c(doc, findDefaultScene());
  ASSERT_TRUE(c.pendingRecovery().has_value());
  EXPECT_FALSE(c.pendingRecovery()->problem.empty());
  EXPECT_NE(recoveryQuestion(*c.pendingRecovery(), doc).find("cannot be read"), std::string::npos);
  EXPECT_FALSE(c.resolveRecovery(RecoveryChoice::Recover));
  EXPECT_TRUE(fs::exists(c.pendingRecovery()->backup));
  EXPECT_TRUE(c.resolveRecovery(RecoveryChoice::KeepAsBackup));
}

TEST(DocumentController, DiscardingOnQuitKeepsTheJournalAsABackupWithoutAPrompt) {
  const fs::path dir = skein::testing::freshTestDir();
  const fs::path doc = copyOfPlaneBasic(dir / "doc.json");
  std::optional<fs::path> backup;
  {
    DocumentController c(doc, findDefaultScene());
    ASSERT_TRUE(c.submit(undo()));
    backup = c.discardUnsaved();
  }
  ASSERT_TRUE(backup.has_value());
  EXPECT_TRUE(fs::exists(*backup));
  DocumentController again(doc, findDefaultScene());
  EXPECT_FALSE(again.pendingRecovery().has_value());
}

TEST(DocumentController, SavingElsewhereKeepsRelativeMeshPathsWorking) {
  const fs::path dir = skein::testing::freshTestDir();
  fs::create_directories(dir / "elsewhere");
  const fs::path sessions = fs::path(skein::testing::testDataDir()) / "sessions";
  DocumentController doc(sessions / "plane_basic.json", findDefaultScene(), dir / "j.jsonl");
  ASSERT_TRUE(doc.saveAs(dir / "elsewhere" / "copy.json")) << doc.status();
  const auto replayed = io::replaySessionFile(dir / "elsewhere" / "copy.json");
  const auto& meshes = replayed->document().layers[0].meshes;
  ASSERT_EQ(meshes.size(), 2U);
  EXPECT_EQ(*meshes[1].mesh, *doc.session().document().layers[0].meshes[1].mesh);
  EXPECT_EQ(io::modelToJson(replayed->document())["curves"],
            io::modelToJson(doc.session().document())["curves"]);
}

TEST(DocumentController, OpeningKeepsAJournalWithUnsavedWork) {
  const fs::path dir = skein::testing::freshTestDir();
  const fs::path sessions = fs::path(skein::testing::testDataDir()) / "sessions";
  const fs::path doc = dir / "doc.json";
  {
    DocumentController first(sessions / "plane_basic.json", findDefaultScene(),
                             dir / "first.jsonl");
    ASSERT_TRUE(first.saveAs(doc));
  }
  const fs::path journal = dir / "doc.json.journal.jsonl";
  {
    DocumentController second(doc, findDefaultScene());  // writes doc.json.journal.jsonl
    EXPECT_EQ(second.journalPath(), journal);
    second.submit(session::CommandEvent{"undo", nlohmann::json::object()});  // unsaved: a "crash"
  }
  {
    DocumentController third(doc, findDefaultScene());
    EXPECT_TRUE(fs::exists(journal.string() + ".bak"));
    EXPECT_TRUE(third.pendingRecovery().has_value());
    EXPECT_NE(third.status().find("unsaved work"), std::string::npos) << third.status();
    // The kept journal recovers the lost undo.
    DocumentController recovered(fs::path(journal.string() + ".bak"), findDefaultScene(),
                                 dir / "r.journal.jsonl");
    EXPECT_EQ(recovered.session().document().curveCount(), 2U);
  }
  {
    DocumentController crashAgain(doc, findDefaultScene());
    crashAgain.submit(session::CommandEvent{"undo", nlohmann::json::object()});
  }
  {
    DocumentController fourth(doc, findDefaultScene());  // a second crash: a second backup
    EXPECT_TRUE(fs::exists(journal.string() + ".bak"));
    EXPECT_TRUE(fs::exists(journal.string() + ".1.bak"));
  }
  fs::remove(journal.string() + ".bak");
  fs::remove(journal.string() + ".1.bak");
  {
    DocumentController fifth(doc, findDefaultScene());  // a clean journal is not kept
    EXPECT_FALSE(fs::exists(journal.string() + ".bak"));
  }
}

TEST(DocumentController, OpensAMeshAsTheBaseLayerOfANewDocument) {
  const fs::path dir = skein::testing::freshTestDir();
  fs::copy_file(fs::path(skein::testing::testDataDir()) / "meshes" / "pyramid.obj",
                dir / "pyramid.obj");
  DocumentController doc(dir / "pyramid.obj", findDefaultScene());
  EXPECT_EQ(doc.documentPath(), dir / "pyramid.skein.json");
  EXPECT_EQ(doc.journalPath(), dir / "pyramid.skein.json.journal.jsonl");
  ASSERT_EQ(doc.session().document().layers.size(), 1U);
  EXPECT_EQ(doc.session().document().layers[0].meshes.at(0).mesh->triangles.size(), 6U);
  EXPECT_TRUE(doc.session().events().empty());  // opening a mesh is not an event
  ASSERT_TRUE(doc.save()) << doc.status();
  EXPECT_EQ(io::replaySessionFile(dir / "pyramid.skein.json")->rayScene().objectCount(), 1U);
  // The document names its mesh relative to itself, so the two can move together.
  const nlohmann::json saved = nlohmann::json::parse(contents(dir / "pyramid.skein.json"));
  EXPECT_EQ(saved["layers"][0]["meshes"][0]["source"], "pyramid.obj");
  fs::create_directories(dir / "moved");
  fs::rename(dir / "pyramid.obj", dir / "moved" / "pyramid.obj");
  fs::rename(dir / "pyramid.skein.json", dir / "moved" / "pyramid.skein.json");
  EXPECT_EQ(io::replaySessionFile(dir / "moved" / "pyramid.skein.json")->rayScene().objectCount(),
            1U);
  fs::rename(dir / "moved" / "pyramid.obj", dir / "pyramid.obj");
  fs::rename(dir / "moved" / "pyramid.skein.json", dir / "pyramid.skein.json");
  // Opening the mesh again starts a new document beside it rather than overwriting that one.
  DocumentController again(dir / "pyramid.obj", findDefaultScene());
  EXPECT_EQ(again.documentPath(), dir / "pyramid-2.skein.json");
}

}  // namespace
}  // namespace skein::app
