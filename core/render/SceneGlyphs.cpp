// FaceScene's glyphs and handles: muscle arrows, normal lines, tag dots and the pivot cubes,
// built once and refreshed from the rig and tag set as they change (see FaceSceneImpl.h).
#include "render/FaceSceneImpl.h"
#include "render/NormalSample.h"

#include "model/rig/MuscleShapes.h"

#include <vtkArrowSource.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCubeSource.h>
#include <vtkLineSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace mien::render
{

using detail::floatArray;

void FaceScene::Impl::buildPivots()
{
  updatePivotData();
  auto cube = Ptr<vtkCubeSource>::New(); // cubes, to tell pivots from the round muscle handles
  auto mapper = Ptr<vtkGlyph3DMapper>::New();
  mapper->SetInputData(pivots);
  mapper->SetSourceConnection(cube->GetOutputPort());
  mapper->SetScaleFactor(0.02 * size);
  mapper->ScalarVisibilityOff();
  pivotActor->SetMapper(mapper);
  pivotActor->GetProperty()->SetColor(0.3, 0.9, 0.6);
  pivotActor->GetProperty()->SetAmbient(0.4);
  pivotActor->PickableOff();
  pivotActor->SetVisibility(false);
}

void FaceScene::Impl::buildLandmarks()
{
  const auto spheres = [this](vtkPolyData* input, vtkActor* actor, double radius, std::array<double, 3> colour) {
    auto sphere = Ptr<vtkSphereSource>::New();
    sphere->SetThetaResolution(12);
    sphere->SetPhiResolution(8);
    auto mapper = Ptr<vtkGlyph3DMapper>::New();
    mapper->SetInputData(input);
    mapper->SetSourceConnection(sphere->GetOutputPort());
    mapper->SetScaleFactor(radius * size);
    mapper->ScalarVisibilityOff();
    input->SetPoints(Ptr<vtkPoints>::New());
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
    actor->GetProperty()->SetAmbient(0.35);
    actor->PickableOff();
    actor->SetVisibility(false);
  };
  spheres(landmarks, landmarkActor, 0.012, {0.15, 0.55, 0.95});
  spheres(currentLandmark, currentLandmarkActor, 0.02, {1.0, 0.85, 0.1});
  auto guideMapper = Ptr<vtkPolyDataMapper>::New();
  guideMapper->SetInputData(guide);
  guideMapper->ScalarVisibilityOff();
  // A translucent orange ghost, not lines: at a head's density lines become a solid mask. Where
  // it lies in front of the skin the skin is tinted, where behind it is not: the fit shows as
  // patches.
  guideActor->SetMapper(guideMapper);
  guideActor->GetProperty()->SetColor(1.0, 0.55, 0.1);
  guideActor->GetProperty()->SetOpacity(0.4);
  guideActor->GetProperty()->SetSpecular(0.0);
  guideActor->PickableOff();
  guideActor->SetVisibility(false);
}

void FaceScene::setGuideMesh(const Eigen::Matrix3Xf& positions, const Eigen::Matrix3Xi& triangles)
{
  auto points = detail::Ptr<vtkPoints>::New();
  points->SetNumberOfPoints(positions.cols());
  for (Eigen::Index v = 0; v < positions.cols(); ++v)
  {
    points->SetPoint(v, positions(0, v), positions(1, v), positions(2, v));
  }
  auto cells = detail::Ptr<vtkCellArray>::New();
  for (Eigen::Index t = 0; t < triangles.cols(); ++t)
  {
    const vtkIdType ids[3] = {triangles(0, t), triangles(1, t), triangles(2, t)};
    cells->InsertNextCell(3, ids);
  }
  impl_->guide->SetPoints(points);
  impl_->guide->SetPolys(cells);
  impl_->guide->Modified();
  impl_->guideActor->SetVisibility(triangles.cols() > 0);
}

int FaceScene::guideTrianglesShown() const
{
  return impl_->guideActor->GetVisibility() ? static_cast<int>(impl_->guide->GetNumberOfPolys()) : 0;
}

void FaceScene::setLandmarkPoints(const std::vector<Eigen::Vector3f>& points, int highlighted)
{
  auto all = detail::Ptr<vtkPoints>::New();
  auto current = detail::Ptr<vtkPoints>::New();
  for (size_t i = 0; i < points.size(); ++i)
  {
    const Eigen::Vector3f& p = points[i];
    (static_cast<int>(i) == highlighted ? current : all)->InsertNextPoint(p.x(), p.y(), p.z());
  }
  impl_->landmarks->SetPoints(all);
  impl_->landmarks->Modified();
  impl_->currentLandmark->SetPoints(current);
  impl_->currentLandmark->Modified();
  impl_->landmarkActor->SetVisibility(all->GetNumberOfPoints() > 0);
  impl_->currentLandmarkActor->SetVisibility(current->GetNumberOfPoints() > 0);
}

int FaceScene::landmarkPointsShown() const
{
  return static_cast<int>(impl_->landmarks->GetNumberOfPoints() + impl_->currentLandmark->GetNumberOfPoints());
}

void FaceScene::Impl::updatePivotData()
{
  auto points = Ptr<vtkPoints>::New();
  for (size_t i = 0; i < FaceScene::pivotHandles.size(); ++i)
  {
    const Eigen::Vector3f& p = face.rig.pivot(FaceScene::pivotHandles[i]);
    points->InsertNextPoint(p.x(), p.y(), p.z());
  }
  pivots->SetPoints(points);
  pivots->Modified();
}

// The muscle glyphs' points and arrays, from the rig as it is now (muscles may have been
// added, removed or moved since the scene was built).
void FaceScene::Impl::updateMuscleData()
{
  const vtkIdType m = static_cast<vtkIdType>(face.rig.muscles.size());
  auto points = Ptr<vtkPoints>::New();
  points->SetNumberOfPoints(m);
  Ptr<vtkFloatArray> direction;
  direction.TakeReference(floatArray("direction", 3, m));
  Ptr<vtkFloatArray> contraction;
  contraction.TakeReference(floatArray("contraction", 1, m));
  for (vtkIdType i = 0; i < m; ++i)
  {
    const model::Muscle& muscle = face.rig.muscles[static_cast<size_t>(i)];
    // An arrow for a linear muscle; a sphincter or sheet keeps its slot (the contraction
    // colours are by muscle index) as an arrow of no length, which draws nothing: its lines
    // are in muscleShapes.
    const bool linear = muscle.kind == model::MuscleKind::Linear;
    const Eigen::Vector3f at = linear ? muscle.tail : Eigen::Vector3f::Zero();
    points->SetPoint(i, at.x(), at.y(), at.z());
    const Eigen::Vector3f d = linear ? Eigen::Vector3f(muscle.head - muscle.tail) : Eigen::Vector3f::Zero();
    direction->SetTuple3(i, d.x(), d.y(), d.z());
    contraction->SetValue(i, 0.0f);
  }
  muscles->SetPoints(points);
  muscles->GetPointData()->AddArray(direction);
  muscles->GetPointData()->SetScalars(contraction);
  muscles->Modified();
  updateMuscleShapeData();
}

// The rim and the pull of each sphincter and sheet (model::muscleOutline), a line cell each.
void FaceScene::Impl::updateMuscleShapeData()
{
  auto points = Ptr<vtkPoints>::New();
  auto lines = Ptr<vtkCellArray>::New();
  shapeCellMuscle.clear();
  for (size_t i = 0; i < face.rig.muscles.size(); ++i)
  {
    const model::Muscle& muscle = face.rig.muscles[i];
    if (muscle.kind == model::MuscleKind::Linear)
    {
      continue;
    }
    const model::MuscleOutline outline = model::muscleOutline(muscle);
    for (const auto* group : {&outline.rims, &outline.fibres})
    {
      for (const std::vector<Eigen::Vector3f>& line : *group)
      {
        lines->InsertNextCell(static_cast<vtkIdType>(line.size()));
        for (const Eigen::Vector3f& p : line)
        {
          lines->InsertCellPoint(points->InsertNextPoint(p.x(), p.y(), p.z()));
        }
        shapeCellMuscle.push_back(static_cast<int>(i));
      }
    }
  }
  Ptr<vtkFloatArray> contraction;
  contraction.TakeReference(floatArray("contraction", 1, static_cast<vtkIdType>(shapeCellMuscle.size())));
  contraction->FillValue(0.0f);
  muscleShapes->SetPoints(points);
  muscleShapes->SetLines(lines);
  muscleShapes->GetCellData()->SetScalars(contraction);
  muscleShapes->Modified();
}

// The glyphs' colours: each muscle's contraction in `values` (a complete set for this rig).
void FaceScene::Impl::setMuscleContractions(const model::PrimitiveValues& values)
{
  const model::PrimitiveLayout layout(face.rig);
  if (values.size() != static_cast<size_t>(layout.size()))
  {
    return;
  }
  const auto valueOf = [&](int muscle) { return values[static_cast<size_t>(layout.ofMuscle(muscle))]; };
  auto* arrows = vtkFloatArray::SafeDownCast(muscles->GetPointData()->GetScalars());
  for (vtkIdType i = 0; i < arrows->GetNumberOfTuples() && i < layout.muscleCount(); ++i)
  {
    arrows->SetValue(i, valueOf(static_cast<int>(i)));
  }
  arrows->Modified();
  auto* shapes = vtkFloatArray::SafeDownCast(muscleShapes->GetCellData()->GetScalars());
  for (size_t cell = 0; cell < shapeCellMuscle.size(); ++cell)
  {
    if (shapeCellMuscle[cell] < layout.muscleCount())
    {
      shapes->SetValue(static_cast<vtkIdType>(cell), valueOf(shapeCellMuscle[cell]));
    }
  }
  shapes->Modified();
}

void FaceScene::Impl::buildMuscles()
{
  updateMuscleData();
  auto arrow = Ptr<vtkArrowSource>::New();
  arrow->SetTipLength(0.22);
  arrow->SetTipRadius(0.07);
  arrow->SetShaftRadius(0.025);
  arrow->SetTipResolution(16);
  arrow->SetShaftResolution(12);
  auto mapper = Ptr<vtkGlyph3DMapper>::New();
  mapper->SetInputData(muscles);
  mapper->SetSourceConnection(arrow->GetOutputPort());
  mapper->SetOrientationArray("direction");
  mapper->SetOrientationModeToDirection();
  mapper->SetScaleArray("direction");
  mapper->SetScaleModeToScaleByMagnitude();
  mapper->SetScalarModeToUsePointData();
  mapper->SetScalarRange(0.0, 2.0);
  auto lut = Ptr<vtkLookupTable>::New();
  lut->SetHueRange(0.6, 0.0); // blue at rest to red at full contraction
  lut->SetSaturationRange(0.8, 0.9);
  lut->SetValueRange(0.9, 0.95);
  lut->Build();
  mapper->SetLookupTable(lut);
  muscleActor->SetMapper(mapper);
  muscleActor->GetProperty()->SetAmbient(0.3);

  // The sphincters and sheets: their lines in the arrows' colours, drawn over the skin they lie
  // on (a little towards the camera, so the skin does not hide them where they touch it).
  auto shapeMapper = Ptr<vtkPolyDataMapper>::New();
  shapeMapper->SetInputData(muscleShapes);
  shapeMapper->SetScalarModeToUseCellData();
  shapeMapper->SetScalarRange(0.0, 2.0);
  shapeMapper->SetLookupTable(lut);
  shapeMapper->SetResolveCoincidentTopologyToPolygonOffset();
  shapeMapper->SetRelativeCoincidentTopologyLineOffsetParameters(0, -8);
  muscleShapeActor->SetMapper(shapeMapper);
  muscleShapeActor->GetProperty()->SetLineWidth(2.5f);
  muscleShapeActor->GetProperty()->LightingOff();
  muscleShapeActor->PickableOff();
}

// Normals are drawn about two edges long, so they stay readable on any mesh density.
double FaceScene::Impl::meanEdgeLength() const
{
  const model::TriangleMesh& mesh = face.mesh;
  double sum = 0;
  const int step = std::max(1, mesh.triangleCount() / 2000);
  int count = 0;
  for (int t = 0; t < mesh.triangleCount(); t += step, ++count)
  {
    sum += (mesh.restPositions().col(mesh.triangles()(0, t)) - mesh.restPositions().col(mesh.triangles()(1, t))).norm();
  }
  return count == 0 ? 0.01 * size : sum / count;
}

void FaceScene::Impl::buildNormals()
{
  auto line = Ptr<vtkLineSource>::New();
  line->SetPoint1(0, 0, 0);
  line->SetPoint2(1, 0, 0);
  normalMapper->SetInputData(skin.polyData);
  normalMapper->SetSourceConnection(line->GetOutputPort());
  normalMapper->SetOrientationArray("Normals");
  normalMapper->SetOrientationModeToDirection();
  normalMapper->ScalingOn();
  normalMapper->SetScaleModeToNoDataScaling();
  normalMapper->SetScaleFactor(2.0 * meanEdgeLength());
  normalMapper->ScalarVisibilityOff();
  normalMapper->SetMaskArray("NormalMask");
  normalMapper->MaskingOn();
  normalActor->SetMapper(normalMapper);
  normalActor->GetProperty()->SetColor(0.25, 0.55, 0.95);
  normalActor->GetProperty()->LightingOff();
}

// One normal in normalsEvery (render/NormalSample.h), made when the normals are first shown
// and when the stride changes; the lines grow with the gap between them (about two edges for
// every vertex, longer when sparser), so a sparse display still reads as directions.
void FaceScene::Impl::applyNormalSample()
{
  const int stride = render::normalStride(display.normalsEvery, face.mesh.vertexCount());
  if (!display.showNormals || stride == normalStride)
  {
    return;
  }
  normalStride = stride;
  const std::vector<unsigned char> shown = normalSample(face.mesh.restPositions(), stride);
  if (!normalMask)
  {
    normalMask = Ptr<vtkBitArray>::New();
    normalMask->SetName("NormalMask");
    normalMask->SetNumberOfComponents(1);
    normalMask->SetNumberOfTuples(static_cast<vtkIdType>(shown.size()));
    skin.polyData->GetPointData()->AddArray(normalMask);
  }
  for (size_t v = 0; v < shown.size(); ++v)
  {
    normalMask->SetValue(static_cast<vtkIdType>(v), shown[v]);
  }
  normalMask->Modified();
  normalMapper->Modified();
  normalsShown = static_cast<int>(std::count(shown.begin(), shown.end(), 1));
  normalMapper->SetScaleFactor(meanEdgeLength() * std::max(2.0, 0.9 * std::sqrt(static_cast<double>(stride))));
}

void FaceScene::Impl::buildTags()
{
  auto sphere = Ptr<vtkSphereSource>::New();
  sphere->SetThetaResolution(8);
  sphere->SetPhiResolution(6);
  tagMapper->SetInputData(tags);
  tagMapper->SetSourceConnection(sphere->GetOutputPort());
  tagMapper->SetScaleArray("weight");
  tagMapper->SetScaleModeToScaleByMagnitude();
  tagMapper->SetScaleFactor(0.012 * size);
  tagMapper->SetScalarModeToUsePointData();
  tagActor->SetMapper(tagMapper);
  updateTagData();
}

// Tag dots from the tag set as it is now (the workstation paints tags).
void FaceScene::Impl::updateTagData()
{
  auto points = Ptr<vtkPoints>::New();
  Ptr<vtkFloatArray> weight;
  weight.TakeReference(floatArray("weight", 1, 0));
  Ptr<vtkFloatArray> group;
  group.TakeReference(floatArray("group", 1, 0));
  const auto& all = face.tags.tags();
  for (size_t g = 0; g < all.size(); ++g)
  {
    for (size_t i = 0; i < all[g].vertices.size(); ++i)
    {
      const auto p = face.mesh.restPositions().col(all[g].vertices[i]);
      points->InsertNextPoint(p.x(), p.y(), p.z());
      weight->InsertNextValue(0.3f + 0.7f * all[g].weights[i]);
      group->InsertNextValue(static_cast<float>(g));
    }
  }
  tags->SetPoints(points);
  tags->GetPointData()->AddArray(weight);
  tags->GetPointData()->SetScalars(group);
  tags->Modified();
  auto lut = Ptr<vtkLookupTable>::New();
  const int groups = std::max<int>(1, static_cast<int>(all.size()));
  lut->SetNumberOfTableValues(groups);
  const std::array<std::array<double, 3>, 6> palette{
    {{0.95, 0.6, 0.1}, {0.2, 0.75, 0.3}, {0.3, 0.5, 0.95}, {0.85, 0.25, 0.7}, {0.9, 0.85, 0.2}, {0.4, 0.85, 0.9}}};
  for (int g = 0; g < groups; ++g)
  {
    const auto& c = palette[static_cast<size_t>(g) % palette.size()];
    lut->SetTableValue(g, c[0], c[1], c[2], 1.0);
  }
  lut->SetTableRange(0, groups - 1);
  tagMapper->SetLookupTable(lut);
  tagMapper->SetScalarRange(0, groups - 1);
}

// The tag dots follow the posed skin (read back from the skin's own point array).
void FaceScene::Impl::updateTags()
{
  vtkPoints* points = tags->GetPoints();
  const float* posed = skin.points->GetPointer(0);
  vtkIdType k = 0;
  for (const model::Tag& tag : face.tags.tags())
  {
    for (const int v : tag.vertices)
    {
      points->SetPoint(k++, posed[3 * v], posed[3 * v + 1], posed[3 * v + 2]);
    }
  }
  points->Modified();
  tags->Modified();
}

} // namespace mien::render
