// VTK's messages reach our sink, as plain text without the source path and object address, and
// never the terminal: with a sink set, a VTK warning prints nothing to stderr.

#include "render/VtkMessages.h"

#include <gtest/gtest.h>

#include <vtkOutputWindow.h>
#include <vtkSetGet.h>

#include <mutex>

namespace mien::render
{
namespace
{

TEST(VtkMessages, TheWindowsTextBecomesTheMessageAlone)
{
  EXPECT_EQ(vtkMessageText("ERROR: In /build/vtk9/Rendering/OpenGL2/vtkXOpenGLRenderWindow.cxx, line 279\n"
                           "vtkXOpenGLRenderWindow (0x55d0c0de1230): bad X server connection. DISPLAY=:99\n\n"),
            "vtkXOpenGLRenderWindow: bad X server connection. DISPLAY=:99");
  EXPECT_EQ(vtkMessageText("Generic Warning: In /src/a.cxx, line 3\nsomething odd\n\n"), "something odd");
  EXPECT_EQ(vtkMessageText("plain text (0x1) stays\n"), "plain text (0x1) stays");
}

TEST(VtkMessages, WarningsAndErrorsGoToTheSinkNotToStderr)
{
  std::mutex mutex;
  std::vector<VtkMessage> got;
  setVtkMessageSink([&](const VtkMessage& m) {
    const std::lock_guard lock(mutex);
    got.push_back(m);
  });
  testing::internal::CaptureStderr();
  vtkGenericWarningMacro("a test warning " << 42);
  vtkOutputWindow::GetInstance()->DisplayErrorText("an error of ours");
  const std::string printed = testing::internal::GetCapturedStderr();
  setVtkMessageSink({});
  EXPECT_EQ(printed, "");
  ASSERT_GE(got.size(), 2u);
  EXPECT_EQ(got.front().kind, VtkMessageKind::warning);
  EXPECT_EQ(got.front().text, "a test warning 42");
  EXPECT_EQ(got.back().kind, VtkMessageKind::error);
  EXPECT_EQ(got.back().text, "an error of ours");
}

// Before a program sets a sink, messages are kept, and the sink gets them when set.
TEST(VtkMessages, MessagesBeforeASinkAreKeptForIt)
{
  routeVtkMessages();
  setVtkMessageSink({});
  takeKeptVtkMessages();
  testing::internal::CaptureStderr();
  vtkGenericWarningMacro("early");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  std::vector<std::string> got;
  setVtkMessageSink([&](const VtkMessage& m) { got.push_back(m.text); });
  setVtkMessageSink({});
  EXPECT_EQ(got, std::vector<std::string>{"early"});
}

} // namespace
} // namespace mien::render
