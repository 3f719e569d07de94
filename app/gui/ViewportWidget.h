#pragma once
// A VTK render window hosted in a Qt6 QOpenGLWidget. Debian's VTK 9.1 Qt module is built for
// Qt5, so this does what VTK's QVTKRenderWindowAdapter does (see PLATFORM.md): a
// vtkGenericOpenGLRenderWindow that draws with the widget's context into its own framebuffer,
// blitted into the widget's on every paint. VTK never renders on its own: its render requests
// become QWidget::update(), so Qt decides when a frame is drawn.

#include <QOpenGLWidget>
#include <QSurfaceFormat>

#include <vtkSmartPointer.h>

#include <functional>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkRenderer;
class vtkInteractorObserver;

namespace mien::gui
{

class ViewportWidget : public QOpenGLWidget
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

  // Frames drawn so far and how long the last one took (VTK's Render plus the blit), for the
  // response measurements and for tests that wait for a frame.
  int framesDrawn() const { return framesDrawn_; }
  double lastFrameMilliseconds() const { return lastFrameMs_; }

  // Display coordinates VTK uses (device pixels, origin bottom left) of a widget position.
  QPointF toDisplay(const QPointF& widgetPosition) const;

signals:
  void frameDrawn();

protected:
  void initializeGL() override;
  void resizeGL(int width, int height) override;
  void paintGL() override;

  // Mouse, wheel and key events go to VTK's interactor (the camera) unless a subclass takes them.
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void forwardMouse(QMouseEvent* event);

private:
  void releaseGraphics();

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkRenderer> overlay_;
  QMetaObject::Connection contextWatch_; // the context's end releases VTK's resources
  int framesDrawn_ = 0;
  double lastFrameMs_ = 0;
};

} // namespace mien::gui
