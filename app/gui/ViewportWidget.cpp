#include "gui/ViewportWidget.h"

#include "render/OffscreenRenderer.h" // setUpLook: the same look as the headless renders
#include "render/VtkMessages.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QOpenGLWindow>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

namespace mien::gui
{

// The native child window VTK draws into. It draws straight into its back buffer (no partial
// updates: every frame is whole) and hands its input to the ViewportWidget that owns it.
class ViewportWindow : public QOpenGLWindow
{
public:
  explicit ViewportWindow(ViewportWidget& owner)
    : QOpenGLWindow(QOpenGLWindow::NoPartialUpdate)
    , owner_(owner)
  {
    setFormat(ViewportWidget::vtkSurfaceFormat());
    connect(this, &QOpenGLWindow::frameSwapped, this, [this] { owner_.frameShown(); });
  }

protected:
  void initializeGL() override { owner_.initializeGraphics(); }
  void resizeGL(int, int) override { owner_.resizeGraphics(); }
  void paintGL() override { owner_.paintGraphics(defaultFramebufferObject()); }

  bool event(QEvent* event) override
  {
    switch (event->type())
    {
      case QEvent::MouseButtonPress:
      case QEvent::MouseButtonRelease:
      case QEvent::MouseButtonDblClick:
      case QEvent::MouseMove: {
        // The container fills the widget: window and widget positions are the same.
        const auto* mouse = static_cast<QMouseEvent*>(event);
        if (event->type() == QEvent::MouseButtonPress)
        {
          owner_.setFocus(Qt::MouseFocusReason);
        }
        QMouseEvent copy(mouse->type(), mouse->position(), mouse->scenePosition(), mouse->globalPosition(),
                         mouse->button(), mouse->buttons(), mouse->modifiers(), mouse->pointingDevice());
        QApplication::sendEvent(&owner_, &copy);
        return true;
      }
      case QEvent::Wheel:
      case QEvent::KeyPress:
      case QEvent::KeyRelease: QApplication::sendEvent(&owner_, event); return true;
      default: return QOpenGLWindow::event(event);
    }
  }

private:
  ViewportWidget& owner_;
};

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
  : QWidget(parent)
  , window_((render::routeVtkMessages(), new ViewportWindow(*this))) // before the first VTK object
  , vtkWindow_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New())
  , interactor_(vtkSmartPointer<vtkGenericRenderWindowInteractor>::New())
  , renderer_(vtkSmartPointer<vtkRenderer>::New())
  , overlay_(vtkSmartPointer<vtkRenderer>::New())
{
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(200, 200);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  QWidget* container = QWidget::createWindowContainer(window_, this);
  container->setFocusPolicy(Qt::NoFocus); // keys reach this widget (the window forwards them)
  layout->addWidget(container);

  render::setUpLook(renderer_);
  vtkWindow_->AddRenderer(renderer_);
  // Layer 1 keeps the colour of layer 0 and clears only depth: its props draw over the scene.
  vtkWindow_->SetNumberOfLayers(2);
  overlay_->SetLayer(1);
  overlay_->SetActiveCamera(renderer_->GetActiveCamera());
  overlay_->InteractiveOff();
  vtkWindow_->AddRenderer(overlay_);
  vtkWindow_->SetReadyForRendering(false); // until initializeGraphics
  vtkWindow_->SetMultiSamples(0);
  // Frame() copies the render framebuffer into the display framebuffer (which paintGraphics
  // blits) only when swapping buffers is on.
  vtkWindow_->SwapBuffersOn();

  // VTK asks to make its context current and whether it is: both mean the window's context.
  auto makeCurrent = vtkSmartPointer<vtkCallbackCommand>::New();
  makeCurrent->SetClientData(this);
  makeCurrent->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    auto* widget = static_cast<ViewportWidget*>(self);
    if (QOpenGLContext::currentContext() != widget->window_->context())
    {
      widget->window_->makeCurrent();
    }
  });
  vtkWindow_->AddObserver(vtkCommand::WindowMakeCurrentEvent, makeCurrent);
  auto isCurrent = vtkSmartPointer<vtkCallbackCommand>::New();
  isCurrent->SetClientData(this);
  isCurrent->SetCallback([](vtkObject*, unsigned long, void* self, void* answer) {
    auto* widget = static_cast<ViewportWidget*>(self);
    *static_cast<bool*>(answer) =
      widget->window_->context() != nullptr && QOpenGLContext::currentContext() == widget->window_->context();
  });
  vtkWindow_->AddObserver(vtkCommand::WindowIsCurrentEvent, isCurrent);

  // The interactor never renders itself; its requests become frames asked of Qt.
  interactor_->SetRenderWindow(vtkWindow_);
  interactor_->EnableRenderOff();
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  interactor_->SetInteractorStyle(style);
  auto renderRequest = vtkSmartPointer<vtkCallbackCommand>::New();
  renderRequest->SetClientData(this);
  renderRequest->SetCallback(
    [](vtkObject*, unsigned long, void* self, void*) { static_cast<ViewportWidget*>(self)->requestFrame(); });
  interactor_->AddObserver(vtkCommand::RenderEvent, renderRequest);
  interactor_->Initialize();
}

ViewportWidget::~ViewportWidget()
{
  // The window (and its context) goes with the container after this object: release VTK's
  // resources while the context still exists.
  if (window_->context() != nullptr)
  {
    window_->makeCurrent();
    releaseGraphics();
    window_->doneCurrent();
  }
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
  return vtkWindow_;
}

vtkGenericRenderWindowInteractor* ViewportWidget::interactor() const
{
  return interactor_;
}

void ViewportWidget::makeCurrent()
{
  if (window_->context() != nullptr)
  {
    window_->makeCurrent();
  }
}

void ViewportWidget::doneCurrent()
{
  if (window_->context() != nullptr)
  {
    window_->doneCurrent();
  }
}

void ViewportWidget::requestFrame()
{
  // Not QWindow::requestUpdate (what update() uses): without a compositor's frame callbacks Qt
  // delivers it from a 5 ms timer, a fifth of a frame here. A posted event of high priority
  // instead, so that the view is drawn before the docks' own layout and paint events of the same
  // edit (they follow at once; measured, they cost a slider step 4 ms before its frame).
  // Requests made while handling one event (the pose, the glyphs, the camera) make one frame.
  if (framePending_)
  {
    return;
  }
  framePending_ = true;
  QCoreApplication::postEvent(this, new QEvent(frameEventType()), Qt::HighEventPriority);
}

QEvent::Type ViewportWidget::frameEventType()
{
  static const auto type = static_cast<QEvent::Type>(QEvent::registerEventType());
  return type;
}

bool ViewportWidget::event(QEvent* event)
{
  if (event->type() == frameEventType())
  {
    drawFrame();
    return true;
  }
  return QWidget::event(event);
}

void ViewportWidget::drawFrame()
{
  framePending_ = false;
  if (!window_->isExposed() || window_->context() == nullptr || !vtkWindow_->GetReadyForRendering())
  {
    window_->update(); // drawn when it can be, through the window's own paint
    return;
  }
  // What QOpenGLWindow's own paint does for a window without partial updates.
  window_->makeCurrent();
  paintGraphics(window_->defaultFramebufferObject());
  window_->context()->swapBuffers(window_);
  frameShown();
}

double ViewportWidget::pixelRatio() const
{
  return window_->devicePixelRatio();
}

void ViewportWidget::releaseGraphics()
{
  if (vtkWindow_ && vtkWindow_->GetReadyForRendering())
  {
    vtkWindow_->Finalize();
    vtkWindow_->SetReadyForRendering(false);
  }
}

void ViewportWidget::initializeGraphics()
{
  vtkWindow_->SetOwnContext(false);
  vtkWindow_->SetFrameBlitModeToNoBlit();
  vtkWindow_->SetUseOffScreenBuffers(false);
  vtkWindow_->SetReadyForRendering(true);
  // Size only once VTK knows the context: framebuffers sized before that are never usable
  // (every blit failed with GL_INVALID_FRAMEBUFFER_OPERATION until the next resize).
  vtkWindow_->InitializeFromCurrentContext();
  resizeGraphics();
}

void ViewportWidget::resizeGraphics()
{
  const QSize device = window_->size() * pixelRatio();
  vtkWindow_->SetSize(device.width(), device.height());
  interactor_->SetSize(device.width(), device.height());
  interactor_->ConfigureEvent();
}

void ViewportWidget::paintGraphics(unsigned framebuffer)
{
  if (!vtkWindow_->GetReadyForRendering())
  {
    return;
  }
  QElapsedTimer timer;
  timer.start();
  vtkOpenGLState* state = vtkWindow_->GetState();
  state->Reset();
  state->Push();
  vtkWindow_->Render();
  state->Pop();

  // Blit VTK's framebuffer into the window's.
  const QSize device = window_->size() * pixelRatio();
  QOpenGLFunctions* gl = window_->context()->functions();
  state->PushDrawFramebufferBinding();
  gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  state->vtkglDisable(GL_SCISSOR_TEST);
  gl->glDisable(GL_SCISSOR_TEST);
  vtkWindow_->BlitDisplayFramebuffer(0, 0, 0, device.width(), device.height(), 0, 0, device.width(), device.height(),
                                     GL_COLOR_BUFFER_BIT, GL_LINEAR);
  // VTK leaves the background's alpha as it was; without an opaque alpha, grabs of the view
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
}

void ViewportWidget::frameShown()
{
  lastFrameShownAt_ = std::chrono::steady_clock::now();
  ++framesDrawn_;
  emit frameDrawn();
}

QImage ViewportWidget::grabFramebuffer()
{
  if (window_->context() == nullptr || !vtkWindow_->GetReadyForRendering())
  {
    return {};
  }
  // Draw the frame into the back buffer and read it there, before any swap: what a swap leaves
  // in the back buffer is undefined.
  window_->makeCurrent();
  paintGraphics(window_->defaultFramebufferObject());
  const QSize device = window_->size() * pixelRatio();
  QImage image(device, QImage::Format_RGBA8888);
  QOpenGLFunctions* gl = window_->context()->functions();
  gl->glBindFramebuffer(GL_READ_FRAMEBUFFER, window_->defaultFramebufferObject());
  gl->glPixelStorei(GL_PACK_ALIGNMENT, 4);
  gl->glReadPixels(0, 0, device.width(), device.height(), GL_RGBA, GL_UNSIGNED_BYTE, image.bits());
  window_->doneCurrent();
  image = std::move(image).mirrored(false, true); // GL's rows go bottom up
  image.setDevicePixelRatio(pixelRatio());
  return image;
}

QPointF ViewportWidget::toDisplay(const QPointF& p) const
{
  const double ratio = pixelRatio();
  return {p.x() * ratio, (height() - p.y()) * ratio - 1.0};
}

void ViewportWidget::forwardMouse(QMouseEvent* event)
{
  const double ratio = pixelRatio();
  interactor_->SetEventInformationFlipY(
    static_cast<int>(event->position().x() * ratio), static_cast<int>(event->position().y() * ratio),
    (event->modifiers() & Qt::ControlModifier) ? 1 : 0, (event->modifiers() & Qt::ShiftModifier) ? 1 : 0, 0,
    event->type() == QEvent::MouseButtonDblClick ? 1 : 0);
  unsigned long id = vtkCommand::NoEvent;
  switch (event->type())
  {
    case QEvent::MouseMove: id = vtkCommand::MouseMoveEvent; break;
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonDblClick:
      id = event->button() == Qt::LeftButton     ? vtkCommand::LeftButtonPressEvent
           : event->button() == Qt::RightButton  ? vtkCommand::RightButtonPressEvent
           : event->button() == Qt::MiddleButton ? vtkCommand::MiddleButtonPressEvent
                                                 : vtkCommand::NoEvent;
      break;
    case QEvent::MouseButtonRelease:
      id = event->button() == Qt::LeftButton     ? vtkCommand::LeftButtonReleaseEvent
           : event->button() == Qt::RightButton  ? vtkCommand::RightButtonReleaseEvent
           : event->button() == Qt::MiddleButton ? vtkCommand::MiddleButtonReleaseEvent
                                                 : vtkCommand::NoEvent;
      break;
    default: break;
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
  const double ratio = pixelRatio();
  interactor_->SetEventInformationFlipY(
    static_cast<int>(event->position().x() * ratio), static_cast<int>(event->position().y() * ratio),
    (event->modifiers() & Qt::ControlModifier) ? 1 : 0, (event->modifiers() & Qt::ShiftModifier) ? 1 : 0);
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
