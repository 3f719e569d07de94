// The workstation's response to a slider drag: from the slider's new value to the end of the
// frame that shows it (edit -> undo command -> pose evaluation -> VTK arrays -> paint), against
// the viewport's own frame time. Needs an X server: xvfb-run -a build/bench/mien_gui_bench.

#include "gui/ExpressionComposer.h"
#include "gui/FaceViewport.h"
#include "gui/MainWindow.h"
#include "gui/ViewportWidget.h"

#include <benchmark/benchmark.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QSlider>
#include <QStandardPaths>
#include <QSurfaceFormat>

#include <chrono>

namespace
{

mien::gui::MainWindow* window = nullptr;

// Processes events until the viewport has drawn a frame after `after` (false after 5 s).
bool waitForFrame(int after)
{
  QElapsedTimer timer;
  timer.start();
  while (window->viewport()->framesDrawn() <= after)
  {
    if (timer.elapsed() > 5000)
    {
      return false;
    }
    QApplication::processEvents(QEventLoop::AllEvents, 5);
  }
  return true;
}

// Milliseconds from `start` to when the viewport's last frame was shown (its swap done).
double msToFrameShown(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(window->viewport()->lastFrameShownAt() - start).count();
}

// One slider step of a sweep, as a user's drag makes them: value change to frame shown (the
// iteration time). `step_ms` is the whole step, until the event loop is free again: after the
// frame, the docks' own repaints of the step (the slider, its field, the muscle table).
void BM_SliderToFrame(benchmark::State& state)
{
  QSlider* slider = window->composer()->slider("Left_Zygomatic_Major");
  slider->setSliderDown(true);
  int value = slider->value(); // each run continues the sweep: the value always changes
  double frameMs = 0;
  double evaluationMs = 0;
  double editMs = 0;
  double stepMs = 0;
  for (auto _ : state)
  {
    const int drawn = window->viewport()->framesDrawn();
    value = (value + 37) % slider->maximum();
    QElapsedTimer timer;
    timer.start();
    const auto start = std::chrono::steady_clock::now();
    slider->setValue(value);
    editMs += static_cast<double>(timer.nsecsElapsed()) / 1e6; // the edit, up to the frame request
    if (!waitForFrame(drawn))
    {
      state.SkipWithError("no frame within 5 s of a slider change");
      break;
    }
    stepMs += static_cast<double>(timer.nsecsElapsed()) / 1e6;
    state.SetIterationTime(msToFrameShown(start) / 1e3);
    frameMs += window->viewport()->lastFrameMilliseconds();
    evaluationMs += window->viewport()->lastEvaluationMilliseconds();
  }
  slider->setSliderDown(false);
  state.counters["vtk_frame_ms"] = frameMs / static_cast<double>(state.iterations());
  state.counters["evaluate_ms"] = evaluationMs / static_cast<double>(state.iterations());
  state.counters["edit_ms"] = editMs / static_cast<double>(state.iterations());
  state.counters["step_ms"] = stepMs / static_cast<double>(state.iterations());
}
BENCHMARK(BM_SliderToFrame)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The viewport redrawing an unchanged face: the renderer's own frame time in the window.
void BM_RedrawOnly(benchmark::State& state)
{
  double frameMs = 0;
  for (auto _ : state)
  {
    const int drawn = window->viewport()->framesDrawn();
    const auto start = std::chrono::steady_clock::now();
    window->viewport()->requestFrame();
    if (!waitForFrame(drawn))
    {
      state.SkipWithError("no frame within 5 s of an update");
      break;
    }
    state.SetIterationTime(msToFrameShown(start) / 1e3);
    frameMs += window->viewport()->lastFrameMilliseconds();
  }
  state.counters["vtk_frame_ms"] = frameMs / static_cast<double>(state.iterations());
}
BENCHMARK(BM_RedrawOnly)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);

} // namespace

int main(int argc, char** argv)
{
  benchmark::Initialize(&argc, argv);
  QSurfaceFormat::setDefaultFormat(mien::gui::ViewportWidget::vtkSurfaceFormat());
  QStandardPaths::setTestModeEnabled(true); // the user's settings stay untouched
  QApplication application(argc, argv);
  mien::gui::MainWindow main;
  main.setInteractive(false);
  main.resize(1600, 1000);
  main.show();
  window = &main;
  waitForFrame(0);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
