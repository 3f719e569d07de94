// FaceScene::pick: pivot handles first, then muscle handles, then the skin vertex under the point
// (see FaceSceneImpl.h).
#include "render/FaceSceneImpl.h"

#include <vtkCellPicker.h>
#include <vtkIdList.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <limits>
#include <utility>

namespace mien::render
{
namespace
{

// The squared distance in pixels from (x, y) to where a world point shows in `renderer`.
double squaredDisplayDistance(vtkRenderer* renderer, const Eigen::Vector3f& point, double x, double y)
{
  renderer->SetWorldPoint(point.x(), point.y(), point.z(), 1.0);
  renderer->WorldToDisplay();
  const double* d = renderer->GetDisplayPoint();
  return (d[0] - x) * (d[0] - x) + (d[1] - y) * (d[1] - y);
}

} // namespace

Pick FaceScene::Impl::pickPivot(vtkRenderer* renderer, double x, double y, double handlePixels) const
{
  Pick result;
  if (pivotsShown)
  {
    double best = handlePixels * handlePixels;
    for (const model::Pivot pivot : pivotHandles)
    {
      const double distance = squaredDisplayDistance(renderer, face.rig.pivot(pivot), x, y);
      if (distance < best)
      {
        best = distance;
        result = {Pick::Kind::Pivot, -1, -1};
        result.pivot = pivot;
      }
    }
  }
  return result;
}

Pick FaceScene::Impl::pickMuscleHandle(vtkRenderer* renderer, double x, double y, double handlePixels) const
{
  Pick result;
  // A linear muscle's head and tail when the muscles are shown (the arrows end there) or it is
  // selected; a sphincter's or sheet's handles when it is selected (only then are they drawn).
  const int selected = selectedMuscle;
  double best = handlePixels * handlePixels;
  for (size_t m = 0; m < face.rig.muscles.size(); ++m)
  {
    const model::Muscle& muscle = face.rig.muscles[m];
    const bool isSelected = static_cast<int>(m) == selected;
    const bool linear = muscle.kind == model::MuscleKind::Linear;
    if (!(isSelected || (linear && display.showMuscles)))
    {
      continue;
    }
    for (const model::MuscleHandlePoint& handle : model::muscleHandles(muscle))
    {
      const double distance = squaredDisplayDistance(renderer, handle.position, x, y);
      if (distance < best)
      {
        best = distance;
        const Pick::Kind kind = !linear                                    ? Pick::Kind::MuscleShape
                                : handle.role == model::MuscleHandle::Head ? Pick::Kind::MuscleHead
                                                                           : Pick::Kind::MuscleTail;
        result = {kind, static_cast<int>(m), -1};
        result.handle = handle.role;
        result.handlePosition = handle.position;
      }
    }
  }
  return result;
}

Pick FaceScene::Impl::pickSkin(vtkRenderer* renderer, double x, double y) const
{
  Pick result;
  auto picker = vtkSmartPointer<vtkCellPicker>::New();
  picker->SetTolerance(0.0005);
  picker->PickFromListOn();
  picker->AddPickList(skinActor);
  if (!display.showFace || picker->Pick(x, y, 0.0, renderer) == 0 || picker->GetCellId() < 0)
  {
    return result;
  }
  // The picked triangle's corner nearest the hit point (on the unsubdivided skin).
  double hit[3];
  picker->GetPickPosition(hit);
  const Eigen::Vector3f at(static_cast<float>(hit[0]), static_cast<float>(hit[1]), static_cast<float>(hit[2]));
  result.position = at;
  const vtkIdType cell = picker->GetCellId();
  const bool subdivided = display.subdivision > 0;
  vtkPolyData* polyData = skin.polyData;
  float best = std::numeric_limits<float>::max();
  const auto consider = [&](vtkIdType v) {
    double p[3];
    polyData->GetPoint(v, p);
    const float d =
      (Eigen::Vector3f(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])) - at).norm();
    if (d < best)
    {
      best = d;
      result.index = static_cast<int>(v);
    }
  };
  if (!subdivided && cell < polyData->GetNumberOfCells())
  {
    auto ids = vtkSmartPointer<vtkIdList>::New();
    polyData->GetCellPoints(cell, ids);
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      consider(ids->GetId(i));
    }
  }
  else
  {
    for (vtkIdType v = 0; v < polyData->GetNumberOfPoints(); ++v)
    {
      consider(v);
    }
  }
  result.kind = Pick::Kind::Vertex;
  // Where on the rest shape the hit lies (muscle heads live there): the same barycentric point of
  // the rest triangle, or the nearest vertex's rest position on a subdivided skin.
  result.restPosition = face.mesh.restPositions().col(result.index);
  const vtkIdType triangle = cellTriangle.empty() || cell >= static_cast<vtkIdType>(cellTriangle.size())
                               ? cell
                               : cellTriangle[static_cast<size_t>(cell)];
  if (!subdivided && triangle < face.mesh.triangleCount())
  {
    const double* pc = picker->GetPCoords();
    const auto tri = face.mesh.triangles().col(triangle);
    const auto& rest = face.mesh.restPositions();
    result.restPosition = (1.0f - static_cast<float>(pc[0] + pc[1])) * rest.col(tri(0)) +
                          static_cast<float>(pc[0]) * rest.col(tri(1)) + static_cast<float>(pc[1]) * rest.col(tri(2));
  }
  const auto& tagList = face.tags.tags();
  for (size_t t = 0; t < tagList.size() && result.tag < 0; ++t)
  {
    if (std::find(tagList[t].vertices.begin(), tagList[t].vertices.end(), result.index) != tagList[t].vertices.end())
    {
      result.tag = static_cast<int>(t);
    }
  }
  return result;
}

Pick FaceScene::pick(vtkRenderer* renderer, double x, double y, double handlePixels) const
{
  const Pick pivot = impl_->pickPivot(renderer, x, y, handlePixels);
  if (pivot.kind != Pick::Kind::None)
  {
    return pivot;
  }
  const Pick handle = impl_->pickMuscleHandle(renderer, x, y, handlePixels);
  if (handle.kind != Pick::Kind::None)
  {
    return handle;
  }
  return impl_->pickSkin(renderer, x, y);
}

} // namespace mien::render
