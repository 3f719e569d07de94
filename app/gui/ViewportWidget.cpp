#include "gui/ViewportWidget.h"

#include "render/OffscreenRenderer.h" // setUpLook: the same look as the headless renders

#include <QElapsedTimer>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

namespace mien::gui
{

QSurfaceFormat ViewportWidget::vtkSurfaceFormat()
{
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(0);
  format.setSamples(0);
  return format;
}

ViewportWidget::ViewportWidget(QWidget* parent)
  : QOpenGLWidget(parent)
  , window_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New())
  , interactor_(vtkSmartPointer<vtkGenericRenderWindowInteractor>::New())
  , renderer_(vtkSmartPointer<vtkRenderer>::New())
  , overlay_(vtkSmartPointer<vtkRenderer>::New())
{
  setFormat(vtkSurfaceFormat());
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setMinimumSize(200, 200);

  render::setUpLook(renderer_);
  window_->AddRenderer(renderer_);
  // Layer 1 keeps the colour of layer 0 and clears only depth: its props draw over the scene.
  window_->SetNumberOfLayers(2);
  overlay_->SetLayer(1);
  overlay_->SetActiveCamera(renderer_->GetActiveCamera());
  overlay_->InteractiveOff();
  window_->AddRenderer(overlay_);
  window_->SetReadyForRendering(false); // until initializeGL
  window_->SetMultiSamples(0);
  // Frame() copies the render framebuffer into the display framebuffer (which paintGL blits)
  // only when swapping buffers is on.
  window_->SwapBuffersOn();

  // VTK asks to make its context current and whether it is: both mean the widget's context.
  auto makeCurrent = vtkSmartPointer<vtkCallbackCommand>::New();
  makeCurrent->SetClientData(this);
  makeCurrent->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    // Only when it is not current already: QOpenGLWidget::makeCurrent() also rebinds the widget's
    // FBO, which in the middle of VTK's render puts VTK's cached framebuffer binding out of step
    // (VTK then attached its buffers to the widget's FBO and nothing showed).
    auto* widget = static_cast<ViewportWidget*>(self);
    if (QOpenGLContext::currentContext() != widget->context())
    {
      widget->makeCurrent();
    }
  });
  window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, makeCurrent);
  auto isCurrent = vtkSmartPointer<vtkCallbackCommand>::New();
  isCurrent->SetClientData(this);
  isCurrent->SetCallback([](vtkObject*, unsigned long, void* self, void* answer) {
    auto* widget = static_cast<ViewportWidget*>(self);
    *static_cast<bool*>(answer) = widget->context() != nullptr &&
                                  QOpenGLContext::currentContext() == widget->context();
  });
  window_->AddObserver(vtkCommand::WindowIsCurrentEvent, isCurrent);

  // The interactor never renders itself; its requests become Qt paints.
  interactor_->SetRenderWindow(window_);
  interactor_->EnableRenderOff();
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  interactor_->SetInteractorStyle(style);
  auto renderRequest = vtkSmartPointer<vtkCallbackCommand>::New();
  renderRequest->SetClientData(this);
  renderRequest->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<ViewportWidget*>(self)->update();
  });
  interactor_->AddObserver(vtkCommand::RenderEvent, renderRequest);
  interactor_->Initialize();
}

ViewportWidget::~ViewportWidget()
{
  // QOpenGLWidget's destructor destroys the context after this object is gone: no callback then.
  disconnect(contextWatch_);
  makeCurrent();
  releaseGraphics();
  doneCurrent();
}

vtkRenderer* ViewportWidget::renderer() const
{
  return renderer_;
}

vtkRenderer* ViewportWidget::overlay() const
{
  return overlay_;
}

vtkGenericOpenGLRenderWindow* ViewportWidget::renderWindow() const
{
  return window_;
}

vtkGenericRenderWindowInteractor* ViewportWidget::interactor() const
{
  return interactor_;
}

void ViewportWidget::releaseGraphics()
{
  if (window_ && window_->GetReadyForRendering())
  {
    window_->Finalize();
    window_->SetReadyForRendering(false);
  }
}

void ViewportWidget::initializeGL()
{
  // The context is destroyed before the widget when the widget moves to another top level
  // window (a floating dock) or when the program quits: VTK's resources go with it.
  disconnect(contextWatch_);
  contextWatch_ = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    makeCurrent();
    releaseGraphics();
  });
  window_->SetOwnContext(false);
  window_->SetFrameBlitModeToNoBlit();
  window_->SetUseOffScreenBuffers(false);
  window_->SetReadyForRendering(true);
  // Size only once VTK knows the context: framebuffers sized before that are never usable
  // (every blit failed with GL_INVALID_FRAMEBUFFER_OPERATION until the next resize).
  window_->InitializeFromCurrentContext();
  const QSize device = size() * devicePixelRatioF();
  window_->SetSize(device.width(), device.height());
  interactor_->SetSize(device.width(), device.height());
}

void ViewportWidget::resizeGL(int, int)
{
  const QSize device = size() * devicePixelRatioF();
  window_->SetSize(device.width(), device.height());
  interactor_->SetSize(device.width(), device.height());
  interactor_->ConfigureEvent();
}

void ViewportWidget::paintGL()
{
  if (!window_->GetReadyForRendering())
  {
    return;
  }
  QElapsedTimer timer;
  timer.start();
  vtkOpenGLState* state = window_->GetState();
  state->Reset();
  state->Push();
  window_->Render();
  state->Pop();

  // Blit VTK's framebuffer into the widget's.
  const QSize device = size() * devicePixelRatioF();
  QOpenGLFunctions* gl = context()->functions();
  state->PushDrawFramebufferBinding();
  gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  state->vtkglDisable(GL_SCISSOR_TEST);
  gl->glDisable(GL_SCISSOR_TEST);
  window_->BlitDisplayFramebuffer(0, 0, 0, device.width(), device.height(), 0, 0, device.width(),
                                  device.height(), GL_COLOR_BUFFER_BIT, GL_LINEAR);
  // VTK leaves the background's alpha as it was; without an opaque alpha, grabs of the widget
  // show the background as transparent.
  GLboolean mask[4];
  gl->glGetBooleanv(GL_COLOR_WRITEMASK, mask);
  float clear[4];
  gl->glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl->glClearColor(0, 0, 0, 1);
  gl->glClear(GL_COLOR_BUFFER_BIT);
  gl->glColorMask(mask[0], mask[1], mask[2], mask[3]);
  gl->glClearColor(clear[0], clear[1], clear[2], clear[3]);
  state->PopDrawFramebufferBinding();

  lastFrameMs_ = static_cast<double>(timer.nsecsElapsed()) / 1e6;
  ++framesDrawn_;
  emit frameDrawn();
}

QPointF ViewportWidget::toDisplay(const QPointF& p) const
{
  const double ratio = devicePixelRatioF();
  return {p.x() * ratio, (height() - p.y()) * ratio - 1.0};
}

void ViewportWidget::forwardMouse(QMouseEvent* event)
{
  const double ratio = devicePixelRatioF();
  interactor_->SetEventInformationFlipY(static_cast<int>(event->position().x() * ratio),
                                        static_cast<int>(event->position().y() * ratio),
                                        (event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                        (event->modifiers() & Qt::ShiftModifier) ? 1 : 0, 0,
                                        event->type() == QEvent::MouseButtonDblClick ? 1 : 0);
  unsigned long id = vtkCommand::NoEvent;
  switch (event->type())
  {
    case QEvent::MouseMove:
      id = vtkCommand::MouseMoveEvent;
      break;
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonDblClick:
      id = event->button() == Qt::LeftButton    ? vtkCommand::LeftButtonPressEvent
           : event->button() == Qt::RightButton ? vtkCommand::RightButtonPressEvent
           : event->button() == Qt::MiddleButton ? vtkCommand::MiddleButtonPressEvent
                                                 : vtkCommand::NoEvent;
      break;
    case QEvent::MouseButtonRelease:
      id = event->button() == Qt::LeftButton    ? vtkCommand::LeftButtonReleaseEvent
           : event->button() == Qt::RightButton ? vtkCommand::RightButtonReleaseEvent
           : event->button() == Qt::MiddleButton ? vtkCommand::MiddleButtonReleaseEvent
                                                 : vtkCommand::NoEvent;
      break;
    default:
      break;
  }
  if (id != vtkCommand::NoEvent)
  {
    interactor_->InvokeEvent(id, event);
  }
}

void ViewportWidget::mousePressEvent(QMouseEvent* event)
{
  forwardMouse(event);
}

void ViewportWidget::mouseMoveEvent(QMouseEvent* event)
{
  forwardMouse(event);
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent* event)
{
  forwardMouse(event);
}

void ViewportWidget::wheelEvent(QWheelEvent* event)
{
  const double ratio = devicePixelRatioF();
  interactor_->SetEventInformationFlipY(static_cast<int>(event->position().x() * ratio),
                                        static_cast<int>(event->position().y() * ratio),
                                        (event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                        (event->modifiers() & Qt::ShiftModifier) ? 1 : 0);
  const int delta = event->angleDelta().y();
  if (delta > 0)
  {
    interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent, event);
  }
  else if (delta < 0)
  {
    interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, event);
  }
  event->accept();
}

} // namespace mien::gui
