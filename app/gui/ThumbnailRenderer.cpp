#include "gui/ThumbnailRenderer.h"

#include "model/pose/PoseEvaluator.h"
#include "render/Camera.h"
#include "render/FaceScene.h"
#include "render/OffscreenRenderer.h"

#include <QOpenGLContext>

#include <cstring>

#include <vtkCamera.h>
#include <vtkRenderer.h>

namespace mien::gui
{

struct ThumbnailRenderer::Impl
{
  int size;
  std::unique_ptr<render::OffscreenRenderer> window;
  std::unique_ptr<render::FaceScene> scene;
  std::unique_ptr<model::PoseEvaluator> evaluator;
  model::PosedFace posed;
};

ThumbnailRenderer::ThumbnailRenderer(int size)
  : impl_(std::make_unique<Impl>())
{
  impl_->size = size;
}

ThumbnailRenderer::~ThumbnailRenderer() = default;

void ThumbnailRenderer::setFace(const model::Face* face)
{
  impl_->scene.reset();
  impl_->evaluator.reset();
  impl_->window.reset();
  if (face == nullptr)
  {
    return;
  }
  impl_->window = std::make_unique<render::OffscreenRenderer>(impl_->size, impl_->size);
  impl_->evaluator = std::make_unique<model::PoseEvaluator>(*face);
  impl_->scene = std::make_unique<render::FaceScene>(*face);
  impl_->scene->addTo(impl_->window->renderer());
  impl_->evaluator->evaluate(model::PrimitiveSet(face->rig).defaults(), impl_->posed);
  impl_->scene->setPose(impl_->posed, model::PrimitiveSet(face->rig).defaults());
  render::applyCameraPreset(impl_->window->renderer(), render::CameraPreset::Front);
  impl_->window->renderer()->GetActiveCamera()->Zoom(1.25); // the face, not the neck
}

QImage ThumbnailRenderer::render(const model::PrimitiveValues& values)
{
  if (!impl_->scene)
  {
    return {};
  }
  impl_->evaluator->evaluate(values, impl_->posed);
  impl_->scene->setPose(impl_->posed, values);
  const render::RgbImage image = impl_->window->grab();
  // VTK made its own context current; tell Qt none of its contexts is, so the next widget paint
  // makes its context current again for real.
  if (QOpenGLContext* current = QOpenGLContext::currentContext())
  {
    current->doneCurrent();
  }
  QImage result(image.width, image.height, QImage::Format_RGB888);
  for (int y = 0; y < image.height; ++y)
  {
    std::memcpy(result.scanLine(y), image.pixels.data() + static_cast<size_t>(y) * static_cast<size_t>(image.width) * 3,
                static_cast<size_t>(image.width) * 3);
  }
  return result;
}

} // namespace mien::gui
