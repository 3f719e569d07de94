#include "gui/FaceViewport.h"

#include "gui/MergeId.h"
#include "gui/Session.h"

#include <QMouseEvent>
#include <QRubberBand>

#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include <cmath>

namespace mien::gui
{

FaceViewport::FaceViewport(QWidget* parent)
  : ViewportWidget(parent)
{
  connect(this, &ViewportWidget::frameDrawn, this, [this] {
    if (poseWaiting_)
    {
      responseMs_ = static_cast<double>(sincePose_.nsecsElapsed()) / 1e6;
      poseWaiting_ = false;
    }
  });
}

FaceViewport::~FaceViewport()
{
  // The scene's actors hold GL resources: release them with the context current.
  makeCurrent();
  renderer()->RemoveAllViewProps();
  overlay()->RemoveAllViewProps();
  scene_.reset();
  doneCurrent();
}

void FaceViewport::setFace(const model::Face* face)
{
  renderer()->RemoveAllViewProps();
  overlay()->RemoveAllViewProps();
  scene_.reset();
  evaluator_.reset();
  morphs_.clear();
  face_ = face;
  if (face_ == nullptr)
  {
    requestFrame();
    return;
  }
  evaluator_ = std::make_unique<model::PoseEvaluator>(*face_);
  scene_ = std::make_unique<render::FaceScene>(*face_);
  scene_->addTo(renderer(), overlay());
  scene_->setDisplay(display_);
  scene_->setPivotHandlesVisible(tool_ == Tool::Muscles);
  scene_->setLandmarkPoints(landmarkPoints_, landmarkHighlighted_);
  scene_->setGuideMesh(guidePositions_, guideTriangles_);
  showPose(model::PrimitiveSet(face_->rig).defaults());
  render::applyCameraPreset(renderer(), render::CameraPreset::Front);
}

void FaceViewport::showPose(const model::PrimitiveValues& values)
{
  if (!scene_)
  {
    return;
  }
  sincePose_.start();
  ++posesShown_;
  evaluator_->evaluate(values, posed_);
  try
  {
    model::addMorphTargets(*face_, morphs_, posed_);
  }
  catch (const std::invalid_argument&)
  {
    morphs_.clear(); // a target the face no longer has: show the pose alone
  }
  scene_->setPose(posed_, values);
  evaluationMs_ = static_cast<double>(sincePose_.nsecsElapsed()) / 1e6;
  poseWaiting_ = true;
  requestFrame();
}

void FaceViewport::rigChanged()
{
  if (scene_)
  {
    scene_->rigChanged();
    requestFrame();
  }
}

void FaceViewport::tagsChanged()
{
  if (scene_)
  {
    scene_->tagsChanged();
    requestFrame();
  }
}

void FaceViewport::setDisplay(const render::DisplaySettings& display)
{
  display_ = display;
  if (scene_)
  {
    scene_->setDisplay(display);
  }
  requestFrame();
}

render::DisplaySettings FaceViewport::display() const
{
  return display_;
}

void FaceViewport::setCameraPreset(render::CameraPreset preset)
{
  render::applyCameraPreset(renderer(), preset);
  requestFrame();
}

void FaceViewport::setSelectedMuscle(int muscle)
{
  if (scene_)
  {
    scene_->setSelectedMuscle(muscle);
    requestFrame();
  }
}

void FaceViewport::setSkinValues(const std::vector<float>& values, float maximum)
{
  if (scene_)
  {
    scene_->setSkinValues(values, maximum);
    requestFrame();
  }
}

void FaceViewport::setLandmarkPoints(std::vector<Eigen::Vector3f> points, int highlighted)
{
  landmarkPoints_ = std::move(points);
  landmarkHighlighted_ = highlighted;
  if (scene_)
  {
    scene_->setLandmarkPoints(landmarkPoints_, landmarkHighlighted_);
    requestFrame();
  }
}

void FaceViewport::setGuideMesh(Eigen::Matrix3Xf positions, Eigen::Matrix3Xi triangles)
{
  guidePositions_ = std::move(positions);
  guideTriangles_ = std::move(triangles);
  if (scene_)
  {
    scene_->setGuideMesh(guidePositions_, guideTriangles_);
    requestFrame();
  }
}

void FaceViewport::setTool(Tool tool)
{
  tool_ = tool;
  if (scene_)
  {
    scene_->setPivotHandlesVisible(tool == Tool::Muscles); // pivots are placed like handles
    requestFrame();
  }
}

void FaceViewport::setBrush(double radius, double strength)
{
  brushRadius_ = radius;
  brushStrength_ = strength;
}

render::Pick FaceViewport::pickAt(const QPointF& at) const
{
  if (!scene_)
  {
    return {};
  }
  const QPointF d = toDisplay(at);
  return scene_->pick(renderer(), d.x(), d.y(), 10.0 * devicePixelRatioF());
}

QPointF FaceViewport::project(const Eigen::Vector3f& p) const
{
  renderer()->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
  renderer()->WorldToDisplay();
  const double* d = renderer()->GetDisplayPoint();
  const double ratio = devicePixelRatioF();
  return {d[0] / ratio, height() - (d[1] + 1.0) / ratio};
}

Eigen::Vector3f FaceViewport::onViewPlane(const QPointF& at, const Eigen::Vector3f& through) const
{
  // The display depth of `through`, kept while x and y follow the mouse.
  renderer()->SetWorldPoint(through.x(), through.y(), through.z(), 1.0);
  renderer()->WorldToDisplay();
  const double depth = renderer()->GetDisplayPoint()[2];
  const QPointF d = toDisplay(at);
  renderer()->SetDisplayPoint(d.x(), d.y(), depth);
  renderer()->DisplayToWorld();
  const double* w = renderer()->GetWorldPoint();
  const double h = w[3] == 0.0 ? 1.0 : w[3];
  return {static_cast<float>(w[0] / h), static_cast<float>(w[1] / h), static_cast<float>(w[2] / h)};
}

void FaceViewport::dab(const QPointF& at, bool erase)
{
  const render::Pick hit = pickAt(at);
  if (hit.kind != render::Pick::Kind::Vertex || face_ == nullptr)
  {
    return;
  }
  // A smooth (cosine) fall-off over the brush radius, measured on the rest shape.
  const float radius = static_cast<float>(brushRadius_ * scene_->size());
  const Eigen::Vector3f centre = hit.restPosition;
  std::vector<int> vertices;
  std::vector<float> strength;
  const auto& rest = face_->mesh.restPositions();
  for (int v = 0; v < rest.cols(); ++v)
  {
    const float d = (rest.col(v) - centre).norm();
    if (d < radius)
    {
      vertices.push_back(v);
      strength.push_back(static_cast<float>(brushStrength_) * 0.5f * (1.0f + std::cos(3.14159265f * d / radius)));
    }
  }
  if (!vertices.empty())
  {
    emit brushStroke(vertices, strength, erase, mergeId_);
  }
}

void FaceViewport::boxSelect(const QRectF& box, bool erase)
{
  if (face_ == nullptr)
  {
    return;
  }
  // Vertices inside the box whose normal faces the camera (the visible side only).
  double cam[3];
  renderer()->GetActiveCamera()->GetPosition(cam);
  const Eigen::Vector3f eye(static_cast<float>(cam[0]), static_cast<float>(cam[1]), static_cast<float>(cam[2]));
  std::vector<int> vertices;
  for (int v = 0; v < posed_.positions.cols(); ++v)
  {
    const Eigen::Vector3f p = posed_.positions.col(v);
    if (posed_.normals.col(v).dot(eye - p) <= 0)
    {
      continue;
    }
    if (box.contains(project(p)))
    {
      vertices.push_back(v);
    }
  }
  if (!vertices.empty())
  {
    emit brushStroke(vertices, std::vector<float>(vertices.size(), 1.0f), erase, newMergeId());
  }
}

void FaceViewport::mousePressEvent(QMouseEvent* event)
{
  const bool left = event->button() == Qt::LeftButton && !(event->modifiers() & Qt::AltModifier);
  if (left && tool_ == Tool::Muscles)
  {
    const render::Pick hit = pickAt(event->position());
    if (hit.kind == render::Pick::Kind::Pivot)
    {
      drag_ = Drag::Pivot;
      dragPivot_ = hit.pivot;
      mergeId_ = newMergeId();
      return;
    }
    if (hit.kind == render::Pick::Kind::MuscleHead || hit.kind == render::Pick::Kind::MuscleTail)
    {
      drag_ = hit.kind == render::Pick::Kind::MuscleHead ? Drag::Head : Drag::Tail;
      dragMuscle_ = hit.index;
      mergeId_ = newMergeId();
      emit muscleClicked(hit.index);
      return;
    }
    if (hit.kind == render::Pick::Kind::MuscleShape)
    {
      drag_ = Drag::Shape;
      dragMuscle_ = hit.index;
      dragHandle_ = hit.handle;
      mergeId_ = newMergeId();
      return;
    }
  }
  if (left && tool_ == Tool::Landmark)
  {
    const render::Pick hit = pickAt(event->position());
    if (hit.kind == render::Pick::Kind::Vertex)
    {
      drag_ = Drag::None;
      emit landmarkPicked(hit.index);
      return;
    }
  }
  if (left && tool_ == Tool::TagBrush)
  {
    if (event->modifiers() & Qt::ShiftModifier)
    {
      drag_ = Drag::Box;
      boxStart_ = event->position();
      // A window of its own: a child widget would be hidden under the view's native window.
      if (!band_)
      {
        band_ = std::make_unique<QRubberBand>(QRubberBand::Rectangle);
      }
      showBand(QRectF(boxStart_, boxStart_));
      return;
    }
    drag_ = Drag::Brush;
    mergeId_ = newMergeId();
    dab(event->position(), event->modifiers() & Qt::ControlModifier);
    return;
  }
  drag_ = Drag::Camera;
  ViewportWidget::mousePressEvent(event);
}

void FaceViewport::showBand(const QRectF& rect)
{
  band_->setGeometry(QRect(mapToGlobal(rect.topLeft().toPoint()), rect.size().toSize()));
  band_->show();
}

void FaceViewport::mouseMoveEvent(QMouseEvent* event)
{
  switch (drag_)
  {
    case Drag::Head: {
      const render::Pick hit = pickAt(event->position());
      if (hit.kind == render::Pick::Kind::Vertex)
      {
        emit muscleHandleDragged(dragMuscle_, true, hit.restPosition, mergeId_);
      }
      return;
    }
    case Drag::Tail: {
      const Eigen::Vector3f tail = face_->rig.muscles[static_cast<size_t>(dragMuscle_)].tail;
      emit muscleHandleDragged(dragMuscle_, false, onViewPlane(event->position(), tail), mergeId_);
      return;
    }
    case Drag::Shape: {
      if (dragMuscle_ >= static_cast<int>(face_->rig.muscles.size()))
      {
        return; // gone since the drag began (undone)
      }
      // Through the handle where it is now: the view plane it is dragged in follows it.
      for (const model::MuscleHandlePoint& handle :
           model::muscleHandles(face_->rig.muscles[static_cast<size_t>(dragMuscle_)]))
      {
        if (handle.role == dragHandle_)
        {
          emit muscleShapeHandleDragged(dragMuscle_, dragHandle_, onViewPlane(event->position(), handle.position),
                                        mergeId_);
        }
      }
      return;
    }
    case Drag::Pivot: {
      const Eigen::Vector3f at = face_->rig.pivot(dragPivot_);
      emit pivotDragged(dragPivot_, onViewPlane(event->position(), at), mergeId_);
      return;
    }
    case Drag::Brush: dab(event->position(), event->modifiers() & Qt::ControlModifier); return;
    case Drag::Box: showBand(QRectF(boxStart_, event->position()).normalized()); return;
    default: ViewportWidget::mouseMoveEvent(event);
  }
}

void FaceViewport::mouseReleaseEvent(QMouseEvent* event)
{
  const Drag finished = drag_;
  drag_ = Drag::None;
  if (finished == Drag::Box)
  {
    if (band_)
    {
      band_->hide();
    }
    boxSelect(QRectF(boxStart_, event->position()).normalized(), event->modifiers() & Qt::ControlModifier);
    return;
  }
  if (finished == Drag::Camera || finished == Drag::None)
  {
    ViewportWidget::mouseReleaseEvent(event);
  }
}

} // namespace mien::gui
