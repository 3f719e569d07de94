#include "render/PoseMapper.h"

#include <vtkActor.h>
#include <vtkBoundingBox.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkHardwareSelector.h>
#include <vtkMath.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLVertexBufferObject.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cstdint>

namespace mien::render
{

vtkStandardNewMacro(PoseMapper);

PoseMapper::Key PoseMapper::key(vtkRenderer* renderer, vtkActor* actor, vtkPolyData* poly) const
{
  const auto cellsTime = [](vtkCellArray* cells) -> vtkMTimeType {
    return cells && cells->GetNumberOfCells() ? cells->GetMTime() : 0;
  };
  const auto address = [](const void* p) { return static_cast<vtkMTimeType>(reinterpret_cast<std::uintptr_t>(p)); };
  vtkProperty* property = actor->GetProperty();
  vtkDataArray* edgeFlags = poly->GetPointData()->GetAttribute(vtkDataSetAttributes::EDGEFLAG);
  return {address(poly), address(poly->GetPolys()), cellsTime(poly->GetVerts()), cellsTime(poly->GetLines()),
          cellsTime(poly->GetPolys()), cellsTime(poly->GetStrips()),
          static_cast<vtkMTimeType>(property->GetRepresentation()), edgeFlags ? edgeFlags->GetMTime() : 0,
          static_cast<vtkMTimeType>(property->GetEdgeVisibility()),
          static_cast<vtkMTimeType>(property->GetVertexVisibility()),
          // A hardware selector picking points draws every primitive as points.
          address(renderer->GetSelector()),
          renderer->GetSelector() ? static_cast<vtkMTimeType>(renderer->GetSelector()->GetFieldAssociation()) : 0};
}

void PoseMapper::BuildIBO(vtkRenderer* renderer, vtkActor* actor, vtkPolyData* poly)
{
  const Key now = key(renderer, actor, poly);
  if (haveBuilt_ && now == built_)
  {
    return; // the index buffers on the card are still those of these cells
  }
  vtkOpenGLPolyDataMapper::BuildIBO(renderer, actor, poly);
  built_ = now;
  haveBuilt_ = true;
  ++indexBufferBuilds_;
}

void PoseMapper::ComputeBounds()
{
  vtkPolyData* input = GetInput();
  vtkPoints* points = input ? input->GetPoints() : nullptr;
  if (!points || input->GetNumberOfCells() == 0)
  {
    vtkMath::UninitializeBounds(Bounds);
    return;
  }
  const vtkIdType n = points->GetNumberOfPoints();
  vtkCellArray* arrays[4] = {input->GetVerts(), input->GetLines(), input->GetPolys(), input->GetStrips()};
  const std::array<vtkMTimeType, 6> key{reinterpret_cast<std::uintptr_t>(input),
                                        static_cast<vtkMTimeType>(n),
                                        arrays[0]->GetMTime(),
                                        arrays[1]->GetMTime(),
                                        arrays[2]->GetMTime(),
                                        arrays[3]->GetMTime()};
  if (key != usedKey_)
  {
    used_.assign(static_cast<size_t>(n), 0);
    for (vtkCellArray* cells : arrays)
    {
      vtkIdType size = 0;
      const vtkIdType* ids = nullptr;
      for (vtkIdType c = 0; c < cells->GetNumberOfCells(); ++c)
      {
        cells->GetCellAtId(c, size, ids);
        for (vtkIdType i = 0; i < size; ++i)
        {
          if (ids[i] >= 0 && ids[i] < n)
          {
            used_[static_cast<size_t>(ids[i])] = 1;
          }
        }
      }
    }
    allUsed_ = std::all_of(used_.begin(), used_.end(), [](unsigned char u) { return u != 0; });
    usedKey_ = key;
  }
  if (allUsed_)
  {
    points->GetBounds(Bounds); // one pass, cached by vtkPoints until the points change again
    return;
  }
  vtkBoundingBox box;
  for (vtkIdType v = 0; v < n; ++v)
  {
    if (used_[static_cast<size_t>(v)])
    {
      box.AddPoint(points->GetPoint(v));
    }
  }
  box.GetBounds(Bounds);
}

void PoseMapper::fitShiftScaleTo(const double bounds[6])
{
  double size2 = 0;
  double offset2 = 0;
  for (int axis = 0; axis < 3; ++axis)
  {
    const double extent = bounds[2 * axis + 1] - bounds[2 * axis];
    const double centre = 0.5 * (bounds[2 * axis + 1] + bounds[2 * axis]);
    size2 += extent * extent;
    offset2 += centre * centre;
  }
  // Far: the centre more than a thousand sizes away (floats keep about seven digits).
  const bool far = size2 > 0 ? offset2 / size2 > 1.0e6 : offset2 > 1.0e6;
  SetVBOShiftScaleMethod(far ? vtkOpenGLVertexBufferObject::AUTO_SHIFT_SCALE
                             : vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
}

void PoseMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  haveBuilt_ = false; // the buffers go with the context
  vtkOpenGLPolyDataMapper::ReleaseGraphicsResources(window);
}

} // namespace mien::render
