#include "render/MuscleHighlight.h"

#include <vtkActor.h>
#include <vtkConeSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mien::render
{

namespace
{

template <class T>
using Ptr = vtkSmartPointer<T>;

template <class Source>
Ptr<vtkActor> actorFor(Source* source)
{
  auto mapper = Ptr<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = Ptr<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->SetVisibility(false);
  actor->PickableOff();
  return actor;
}

} // namespace

struct MuscleHighlight::Impl
{
  Ptr<vtkConeSource> cone = Ptr<vtkConeSource>::New();
  Ptr<vtkRegularPolygonSource> startRing = Ptr<vtkRegularPolygonSource>::New();
  Ptr<vtkRegularPolygonSource> endRing = Ptr<vtkRegularPolygonSource>::New();
  Ptr<vtkSphereSource> head = Ptr<vtkSphereSource>::New();
  Ptr<vtkSphereSource> tail = Ptr<vtkSphereSource>::New();
  Ptr<vtkActor> coneActor = actorFor(cone.Get());
  Ptr<vtkActor> startActor = actorFor(startRing.Get());
  Ptr<vtkActor> endActor = actorFor(endRing.Get());
  Ptr<vtkActor> headActor = actorFor(head.Get());
  Ptr<vtkActor> tailActor = actorFor(tail.Get());

  Impl()
  {
    cone->SetResolution(48);
    cone->CappingOff();
    vtkProperty* c = coneActor->GetProperty();
    c->SetColor(1.0, 0.75, 0.2);
    c->SetOpacity(0.18);
    c->LightingOff();
    for (auto* ring : {startRing.Get(), endRing.Get()})
    {
      ring->SetNumberOfSides(64);
      ring->GeneratePolygonOff();
      ring->GeneratePolylineOn();
    }
    startActor->GetProperty()->SetColor(1.0, 0.9, 0.3);
    endActor->GetProperty()->SetColor(1.0, 0.45, 0.15);
    for (vtkActor* ring : {startActor.Get(), endActor.Get()})
    {
      ring->GetProperty()->SetLineWidth(2.0);
      ring->GetProperty()->LightingOff();
    }
    for (auto* sphere : {head.Get(), tail.Get()})
    {
      sphere->SetThetaResolution(16);
      sphere->SetPhiResolution(12);
    }
    headActor->GetProperty()->SetColor(1.0, 0.55, 0.1);
    tailActor->GetProperty()->SetColor(0.75, 0.78, 0.85);
    headActor->GetProperty()->SetAmbient(0.4);
    tailActor->GetProperty()->SetAmbient(0.4);
  }

  vtkActor* all(int i) const
  {
    vtkActor* actors[] = {coneActor, startActor, endActor, headActor, tailActor};
    return actors[i];
  }
};

MuscleHighlight::MuscleHighlight()
  : impl_(std::make_unique<Impl>())
{
}

MuscleHighlight::~MuscleHighlight() = default;

void MuscleHighlight::addTo(vtkRenderer* renderer)
{
  for (int i = 0; i < 5; ++i)
  {
    renderer->AddActor(impl_->all(i));
  }
}

void MuscleHighlight::show(const model::Muscle& muscle, double handleRadius)
{
  const Eigen::Vector3d tail = muscle.tail.cast<double>();
  const Eigen::Vector3d head = muscle.head.cast<double>();
  Eigen::Vector3d axis = head - tail;
  const bool hasAxis = axis.norm() > 0;
  axis = hasAxis ? axis.normalized() : Eigen::Vector3d::UnitZ();
  // Drawn up to 85 degrees: a wider cone would fill the view without saying more.
  const double zone = std::clamp<double>(muscle.zoneDegrees, 0.5, 85.0) * std::numbers::pi / 180.0;
  const double end = std::max<double>(muscle.falloffEnd, 1e-6);
  const double start = std::clamp<double>(muscle.falloffStart, 0.0, end);

  // vtkConeSource points its apex along `direction`, centred halfway up: the apex sits on the tail.
  const double height = end * std::cos(zone);
  impl_->cone->SetHeight(height);
  impl_->cone->SetRadius(end * std::sin(zone));
  const Eigen::Vector3d centre = tail + axis * (height / 2);
  impl_->cone->SetCenter(centre.x(), centre.y(), centre.z());
  impl_->cone->SetDirection(-axis.x(), -axis.y(), -axis.z());

  const auto ring = [&](vtkRegularPolygonSource* source, double distance) {
    const Eigen::Vector3d c = tail + axis * (distance * std::cos(zone));
    source->SetCenter(c.x(), c.y(), c.z());
    source->SetNormal(axis.x(), axis.y(), axis.z());
    source->SetRadius(std::max(1e-6, distance * std::sin(zone)));
  };
  ring(impl_->startRing, start);
  ring(impl_->endRing, end);
  impl_->head->SetCenter(head.x(), head.y(), head.z());
  impl_->tail->SetCenter(tail.x(), tail.y(), tail.z());
  impl_->head->SetRadius(handleRadius);
  impl_->tail->SetRadius(handleRadius);
  for (int i = 0; i < 5; ++i)
  {
    impl_->all(i)->SetVisibility(true);
  }
  impl_->startActor->SetVisibility(start > 0);
}

void MuscleHighlight::hide()
{
  for (int i = 0; i < 5; ++i)
  {
    impl_->all(i)->SetVisibility(false);
  }
}

} // namespace mien::render
