// Autosave and recovery: a workstation with unsaved changes is killed (SIGKILL) after its
// autosave; the next start finds the recovery file and recovers exactly what was autosaved.
// The killed workstation is this test program itself, run again with only the child test.

#include "GuiTestSupport.h"
#include "gui/ExpressionComposer.h"
#include "gui/ExpressionLibraryPanel.h"
#include "gui/MainWindow.h"
#include "model/formats/ProjectFile.h"

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QProcess>
#include <QSettings>
#include <QSlider>

#include <filesystem>

namespace
{

using mien::gui::MainWindow;

// Parent and child keep their settings and recovery file under an application name of their
// own, so tests running at the same time (ctest -j) never see this recovery file or its settings.
const char* const recoveryAppName = "MienRecoveryTest";

struct OwnApplicationName
{
  QString previous = QCoreApplication::applicationName();
  OwnApplicationName() { QCoreApplication::setApplicationName(recoveryAppName); }
  ~OwnApplicationName() { QCoreApplication::setApplicationName(previous); }
};

// Run only by the parent test below: makes unsaved changes, then waits to be killed.
TEST(DISABLED_RecoveryChild, EditsThenWaitsToBeKilled)
{
  const OwnApplicationName name;
  QSettings().setValue("autosave/seconds", 1);
  MainWindow window;
  window.setInteractive(false);
  window.show();
  window.session().setPrimitive("jaw", 9.0f);
  window.library()->newFromCurrent("Before the crash");
  // A slider edit after the last library change: the working pose itself must survive.
  QSlider* slider = window.composer()->slider("Left_Zygomatic_Major");
  slider->setSliderDown(true);
  slider->setValue(slider->maximum() / 2);
  slider->setSliderDown(false);
  mien::testing::settle(60000); // killed long before this ends
}

TEST(Recovery, AfterTheWorkstationIsKilledItsAutosaveIsRecovered)
{
  const OwnApplicationName name;
  const std::filesystem::path recovery = MainWindow::recoveryPath();
  std::filesystem::remove(recovery);
  QProcess child;
  child.start(QCoreApplication::applicationFilePath(),
              {"--gtest_also_run_disabled_tests", "--gtest_filter=DISABLED_RecoveryChild.*"});
  ASSERT_TRUE(child.waitForStarted(10000));
  QElapsedTimer waited;
  waited.start();
  while (!std::filesystem::exists(recovery) && waited.elapsed() < 30000 && child.state() == QProcess::Running)
  {
    QApplication::processEvents(QEventLoop::AllEvents, 50);
  }
  ASSERT_TRUE(std::filesystem::exists(recovery)) << "autosave wrote " << recovery << " within 30 s";
  mien::testing::settle(200); // an autosave is atomic: any moment is a fine moment to kill
  child.kill();               // SIGKILL: no close event, no clean-up
  ASSERT_TRUE(child.waitForFinished(10000));
  EXPECT_EQ(child.exitStatus(), QProcess::CrashExit);
  ASSERT_TRUE(std::filesystem::exists(recovery)) << "a crash leaves the recovery file";

  // The recovery file is a complete project.
  const mien::model::LoadedProject saved = mien::model::loadProject(recovery);
  ASSERT_NE(saved.document.library.find("Before the crash"), nullptr);
  // ... with the working pose as the sliders left it.
  EXPECT_EQ(saved.document.pose.values.at("jaw"), 9.0f);
  ASSERT_EQ(saved.document.pose.values.count("Left_Zygomatic_Major"), 1u) << "the slider edit was autosaved";
  EXPECT_GT(saved.document.pose.values.at("Left_Zygomatic_Major"), 0.5f);

  MainWindow window;
  window.setInteractive(false);
  ASSERT_TRUE(window.recover());
  EXPECT_EQ(window.session().document(), saved.document);
  EXPECT_NE(window.session().document().library.find("Before the crash"), nullptr);
  EXPECT_TRUE(window.session().isModified()) << "recovered work is unsaved until saved";
  EXPECT_EQ(window.session().pose(), saved.document.pose) << "the recovered pose is the one being edited";
  EXPECT_GT(window.composer()->slider("Left_Zygomatic_Major")->value(), 0) << "and the sliders show it";
  std::filesystem::remove(recovery);
}

} // namespace
