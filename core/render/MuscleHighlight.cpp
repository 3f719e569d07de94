#include "render/MuscleHighlight.h"

#include "model/rig/MuscleShapes.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkConeSource.h>
#include <vtkGlyph3DMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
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

Ptr<vtkActor> actorForData(vtkPolyData* data)
{
  auto mapper = Ptr<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  auto actor = Ptr<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->SetVisibility(false);
  actor->PickableOff();
  return actor;
}

void insertPolyline(vtkPoints* points, vtkCellArray* cells, const std::vector<Eigen::Vector3f>& line)
{
  cells->InsertNextCell(static_cast<vtkIdType>(line.size()));
  for (const Eigen::Vector3f& p : line)
  {
    cells->InsertCellPoint(points->InsertNextPoint(p.x(), p.y(), p.z()));
  }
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
  // A sphincter's or sheet's: the filled region, its lines, and its handles (a sphere at each).
  Ptr<vtkPolyData> region = Ptr<vtkPolyData>::New();
  Ptr<vtkPolyData> lines = Ptr<vtkPolyData>::New();
  Ptr<vtkPolyData> handles = Ptr<vtkPolyData>::New();
  Ptr<vtkSphereSource> handleSphere = Ptr<vtkSphereSource>::New();
  Ptr<vtkActor> regionActor = actorForData(region);
  Ptr<vtkActor> linesActor = actorForData(lines);
  Ptr<vtkActor> handlesActor = Ptr<vtkActor>::New();
  Ptr<vtkGlyph3DMapper> handleMapper = Ptr<vtkGlyph3DMapper>::New();

  static constexpr int actorCount = 8;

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

    regionActor->GetProperty()->SetColor(1.0, 0.75, 0.2); // as the linear muscle's cone
    regionActor->GetProperty()->SetOpacity(0.18);
    regionActor->GetProperty()->LightingOff();
    linesActor->GetProperty()->SetColor(1.0, 0.6, 0.2);
    linesActor->GetProperty()->SetLineWidth(2.0);
    linesActor->GetProperty()->LightingOff();
    handleSphere->SetThetaResolution(16);
    handleSphere->SetPhiResolution(12);
    handleMapper->SetInputData(handles);
    handleMapper->SetSourceConnection(handleSphere->GetOutputPort());
    handleMapper->ScalingOff();
    handleMapper->ScalarVisibilityOff();
    handlesActor->SetMapper(handleMapper);
    handlesActor->GetProperty()->SetColor(1.0, 0.55, 0.1); // as a linear muscle's head
    handlesActor->GetProperty()->SetAmbient(0.4);
    handlesActor->SetVisibility(false);
    handlesActor->PickableOff();
  }

  vtkActor* all(int i) const
  {
    vtkActor* actors[] = {coneActor, startActor, endActor, headActor, tailActor, regionActor, linesActor, handlesActor};
    return actors[i];
  }

  void showLinear(const model::Muscle& muscle, double handleRadius);
  void showShape(const model::Muscle& muscle, double handleRadius);
};

MuscleHighlight::MuscleHighlight()
  : impl_(std::make_unique<Impl>())
{
}

MuscleHighlight::~MuscleHighlight() = default;

void MuscleHighlight::addTo(vtkRenderer* renderer)
{
  for (int i = 0; i < Impl::actorCount; ++i)
  {
    renderer->AddActor(impl_->all(i));
  }
}

void MuscleHighlight::Impl::showLinear(const model::Muscle& muscle, double handleRadius)
{
  const Eigen::Vector3d tailAt = muscle.tail.cast<double>();
  const Eigen::Vector3d headAt = muscle.head.cast<double>();
  Eigen::Vector3d axis = headAt - tailAt;
  const bool hasAxis = axis.norm() > 0;
  axis = hasAxis ? axis.normalized() : Eigen::Vector3d::UnitZ();
  // Drawn up to 85 degrees: a wider cone would fill the view without saying more.
  const double zone = std::clamp<double>(muscle.zoneDegrees, 0.5, 85.0) * std::numbers::pi / 180.0;
  const double end = std::max<double>(muscle.falloffEnd, 1e-6);
  const double start = std::clamp<double>(muscle.falloffStart, 0.0, end);

  // vtkConeSource points its apex along `direction`, centred halfway up: the apex sits on the tail.
  const double height = end * std::cos(zone);
  cone->SetHeight(height);
  cone->SetRadius(end * std::sin(zone));
  const Eigen::Vector3d centre = tailAt + axis * (height / 2);
  cone->SetCenter(centre.x(), centre.y(), centre.z());
  cone->SetDirection(-axis.x(), -axis.y(), -axis.z());

  const auto ring = [&](vtkRegularPolygonSource* source, double distance) {
    const Eigen::Vector3d c = tailAt + axis * (distance * std::cos(zone));
    source->SetCenter(c.x(), c.y(), c.z());
    source->SetNormal(axis.x(), axis.y(), axis.z());
    source->SetRadius(std::max(1e-6, distance * std::sin(zone)));
  };
  ring(startRing, start);
  ring(endRing, end);
  head->SetCenter(headAt.x(), headAt.y(), headAt.z());
  tail->SetCenter(tailAt.x(), tailAt.y(), tailAt.z());
  head->SetRadius(handleRadius);
  tail->SetRadius(handleRadius);
  for (int i = 0; i < 5; ++i)
  {
    all(i)->SetVisibility(true);
  }
  startActor->SetVisibility(start > 0);
}

void MuscleHighlight::Impl::showShape(const model::Muscle& muscle, double handleRadius)
{
  const model::MuscleOutline outline = model::muscleOutline(muscle);
  // The region: the rim filled (a fan from its centroid; the rim is convex).
  auto regionPoints = vtkSmartPointer<vtkPoints>::New();
  auto regionCells = vtkSmartPointer<vtkCellArray>::New();
  for (const std::vector<Eigen::Vector3f>& rim : outline.rims)
  {
    Eigen::Vector3f middle = Eigen::Vector3f::Zero();
    const size_t corners = rim.size() - 1; // closed: the first point again
    for (size_t i = 0; i < corners; ++i)
    {
      middle += rim[i];
    }
    middle /= static_cast<float>(corners);
    const vtkIdType centre = regionPoints->InsertNextPoint(middle.x(), middle.y(), middle.z());
    const vtkIdType first = regionPoints->GetNumberOfPoints();
    for (size_t i = 0; i < corners; ++i)
    {
      regionPoints->InsertNextPoint(rim[i].x(), rim[i].y(), rim[i].z());
    }
    for (size_t i = 0; i < corners; ++i)
    {
      const vtkIdType triangle[3] = {centre, first + static_cast<vtkIdType>(i),
                                     first + static_cast<vtkIdType>((i + 1) % corners)};
      regionCells->InsertNextCell(3, triangle);
    }
  }
  region->SetPoints(regionPoints);
  region->SetPolys(regionCells);
  region->Modified();

  auto linePoints = vtkSmartPointer<vtkPoints>::New();
  auto lineCells = vtkSmartPointer<vtkCellArray>::New();
  for (const auto* group : {&outline.rims, &outline.fibres, &outline.falloffs})
  {
    for (const std::vector<Eigen::Vector3f>& line : *group)
    {
      insertPolyline(linePoints, lineCells, line);
    }
  }
  lines->SetPoints(linePoints);
  lines->SetLines(lineCells);
  lines->Modified();

  auto handlePoints = vtkSmartPointer<vtkPoints>::New();
  for (const model::MuscleHandlePoint& handle : model::muscleHandles(muscle))
  {
    handlePoints->InsertNextPoint(handle.position.x(), handle.position.y(), handle.position.z());
  }
  handles->SetPoints(handlePoints);
  handles->Modified();
  handleSphere->SetRadius(handleRadius);
  regionActor->SetVisibility(regionCells->GetNumberOfCells() > 0);
  linesActor->SetVisibility(lineCells->GetNumberOfCells() > 0);
  handlesActor->SetVisibility(true);
}

void MuscleHighlight::show(const model::Muscle& muscle, double handleRadius)
{
  hide();
  if (muscle.kind == model::MuscleKind::Linear)
  {
    impl_->showLinear(muscle, handleRadius);
  }
  else
  {
    impl_->showShape(muscle, handleRadius);
  }
}

void MuscleHighlight::hide()
{
  for (int i = 0; i < Impl::actorCount; ++i)
  {
    impl_->all(i)->SetVisibility(false);
  }
}

} // namespace mien::render
