#pragma once
// What the workstation's window tests share: the main window shown at a fixed size with its first
// frame drawn (a fixture), and synthesised mouse input sent to a widget as a user's would arrive.

#include "GuiTestSupport.h"
#include "gui/FaceViewport.h"
#include "gui/MainWindow.h"

#include <gtest/gtest.h>

#include <QMouseEvent>

#include <memory>

namespace mien::testing
{

inline void sendMouse(QWidget* w, QEvent::Type type, QPointF pos, Qt::MouseButton button, Qt::MouseButtons buttons,
                      Qt::KeyboardModifiers modifiers = Qt::NoModifier)
{
  QMouseEvent event(type, pos, w->mapToGlobal(pos), button, buttons, modifiers);
  QApplication::sendEvent(w, &event);
}

class WindowTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    window = std::make_unique<gui::MainWindow>();
    window->setInteractive(false);
    window->resize(1400, 900);
    window->show();
    ASSERT_TRUE(waitForFrames(*window->viewport(), 1));
  }
  void TearDown() override
  {
    window->close();
    window.reset();
  }
  gui::Session& session() { return window->session(); }
  std::unique_ptr<gui::MainWindow> window;
};

} // namespace mien::testing
