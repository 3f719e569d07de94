#pragma once
// What the workstation's tests share: waiting for the viewport to draw, and a QApplication
// main (GUI tests run under Xvfb with the xcb platform: QOpenGLWidget crashes offscreen).

#include "gui/ViewportWidget.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QStandardPaths>

namespace mien::testing
{

// Processes events until the viewport has drawn `frames` frames, at most `timeoutMs`.
inline bool waitForFrames(const gui::ViewportWidget& viewport, int frames, int timeoutMs = 10000)
{
  QElapsedTimer timer;
  timer.start();
  while (viewport.framesDrawn() < frames && timer.elapsed() < timeoutMs)
  {
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  return viewport.framesDrawn() >= frames;
}

// Processes events for a while (timers, deferred work).
inline void settle(int ms = 50)
{
  QElapsedTimer timer;
  timer.start();
  while (timer.elapsed() < ms)
  {
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  }
}

} // namespace mien::testing
