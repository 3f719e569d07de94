#pragma once
// A VTK render window hosted in a native child window of the Qt6 workstation. Debian's VTK 9.1
// Qt module is built for Qt5, so this does what VTK's QVTKRenderWindowAdapter does (see
// PLATFORM.md): a vtkGenericOpenGLRenderWindow that draws with our context into its own
// framebuffer, blitted into the window on every frame. VTK never renders on its own: its render
// requests become requestFrame(), so Qt decides when a frame is drawn.
//
// Why a QOpenGLWindow in QWidget::createWindowContainer and not a QOpenGLWidget: a QOpenGLWidget
// makes its whole top-level window compose through OpenGL on every frame, and on a software
// renderer that cost more than VTK's own render (a slider step took 2.3x the viewport's render).
// A native child window swaps alone; the docks around it are not repainted. The price: the
// window's mouse, wheel and key events arrive at the child window, which hands them to this
// widget (so subclasses and tests see ordinary QWidget events), and QWidget::grab() cannot see
// into it (grabFramebuffer() reads the frame; the workstation's --screenshot puts the two
// together).

#include <QEvent>
#include <QImage>
#include <QSurfaceFormat>
#include <QWidget>

#include <vtkSmartPointer.h>

#include <chrono>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkRenderer;

namespace mien::gui
{

class ViewportWindow;

class ViewportWidget : public QWidget
{
  Q_OBJECT

public:
  explicit ViewportWidget(QWidget* parent = nullptr);
  ~ViewportWidget() override;

  // The OpenGL context VTK's OpenGL2 backend needs: 3.2 core, RGBA8, depth, no multisampling.
  // Set it as the default (QSurfaceFormat::setDefaultFormat) before the QApplication exists.
  static QSurfaceFormat vtkSurfaceFormat();

  vtkRenderer* renderer() const;
  // Drawn over renderer() with its camera (editing handles that must show through the skin).
  vtkRenderer* overlay() const;
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  vtkGenericRenderWindowInteractor* interactor() const;

  // Asks for a frame: drawn at the window's next update (several requests make one frame).
  void requestFrame();
  // The view as it is now, drawn afresh and read back (device pixels); null before the window
  // has been shown.
  QImage grabFramebuffer();

  // Frames shown so far (drawn and swapped) and how long VTK's render and the blit of the last
  // one took, for the response measurements and for tests that wait for a frame.
  int framesDrawn() const { return framesDrawn_; }
  double lastFrameMilliseconds() const { return lastFrameMs_; }
  // When the last frame was shown (its swap done): what a response is measured to.
  std::chrono::steady_clock::time_point lastFrameShownAt() const { return lastFrameShownAt_; }

  // Display coordinates VTK uses (device pixels, origin bottom left) of a widget position.
  QPointF toDisplay(const QPointF& widgetPosition) const;

signals:
  void frameDrawn();

protected:
  // VTK's context, for releasing graphics resources.
  void makeCurrent();
  void doneCurrent();

  // Mouse, wheel and key events go to VTK's interactor (the camera) unless a subclass takes them.
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void forwardMouse(QMouseEvent* event);
  bool event(QEvent* event) override;

private:
  friend class ViewportWindow;
  void initializeGraphics();
  void resizeGraphics();
  void paintGraphics(unsigned framebuffer);
  void frameShown();
  void drawFrame();
  static QEvent::Type frameEventType(); // the posted event that draws a requested frame
  void releaseGraphics();
  double pixelRatio() const;

  ViewportWindow* window_ = nullptr; // owned by its container, a child of this widget
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> vtkWindow_;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkRenderer> overlay_;
  int framesDrawn_ = 0;
  bool framePending_ = false; // a frame has been asked for and not drawn yet
  double lastFrameMs_ = 0;
  std::chrono::steady_clock::time_point lastFrameShownAt_;
};

} // namespace mien::gui
