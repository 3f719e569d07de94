// File ▸ Import clip… as the workstation does it: a lip-sync track and a capture take become
// clips of the document in one undo step each, shown in the curve editor; a bad take is refused
// by name and changes nothing.

#include "WindowTest.h"
#include "gui/AnimationPanel.h"
#include "gui/FaceViewport.h"
#include "gui/LogPanel.h"
#include "gui/MainWindow.h"

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTemporaryDir>

#include <filesystem>
#include <fstream>

namespace
{

const std::filesystem::path takes = std::filesystem::path(MIEN_SOURCE_DIR) / "tests" / "data" / "takes";

class ImportClip : public mien::testing::WindowTest
{
};

TEST_F(ImportClip, TakesBecomeClipsInOneUndoStepEach)
{
  mien::gui::Session& session = window->session();
  const size_t before = session.document().clips.size();
  ASSERT_TRUE(window->importClip(takes / "rhubarb-sentence.tsv"));
  ASSERT_EQ(session.document().clips.size(), before + 1);
  const mien::model::Clip& lipSync = session.document().clips.back();
  EXPECT_EQ(lipSync.name, "rhubarb-sentence");
  EXPECT_EQ(lipSync.curves.count("jaw"), 1u) << "the mouth opens on the vowels";
  EXPECT_EQ(window->animation()->clipIndex(), static_cast<int>(before)) << "the curve editor shows it";
  EXPECT_EQ(session.undoStack()->count(), 1);
  // The same take again: a name of its own.
  ASSERT_TRUE(window->importClip(takes / "rhubarb-sentence.tsv"));
  EXPECT_EQ(session.document().clips.back().name, "rhubarb-sentence 2");
  ASSERT_TRUE(window->importClip(takes / "livelink-smile.csv"));
  ASSERT_TRUE(window->importClip(takes / "papagayo-sentence.pgo")); // a Papagayo document, by the registry
  EXPECT_EQ(session.document().clips.back().name, "papagayo-sentence");
  EXPECT_EQ(session.undoStack()->count(), 4);
  while (session.undoStack()->canUndo())
  {
    session.undoStack()->undo();
  }
  EXPECT_EQ(session.document().clips.size(), before);
}

TEST_F(ImportClip, ABadTakeIsRefusedByNameAndChangesNothing)
{
  QTemporaryDir dir;
  const std::string path = dir.filePath("broken.csv").toStdString();
  std::ifstream good(takes / "livelink-smile.csv");
  std::string header;
  std::string first;
  std::getline(good, header);
  std::getline(good, first);
  std::ofstream(path) << header << '\n' << first.substr(0, first.find(',') + 1) << "not a number,1,2\n";
  mien::gui::Session& session = window->session();
  const auto clips = session.document().clips;
  QSignalSpy messages(window->log(), &mien::gui::LogPanel::warned);
  EXPECT_FALSE(window->importClip(path));
  EXPECT_EQ(session.document().clips, clips);
  EXPECT_EQ(session.undoStack()->count(), 0);
  ASSERT_FALSE(messages.isEmpty());
  EXPECT_TRUE(messages.back().at(0).toString().contains("broken.csv:2"))
    << messages.back().at(0).toString().toStdString();
}

} // namespace
