// FaceScene: construction, the pose and the public calls. The skin's display, the glyphs and
// picking are in SceneDisplay.cpp, SceneGlyphs.cpp and ScenePicking.cpp (FaceSceneImpl.h).
#include "render/FaceScene.h"
#include "render/VtkMessages.h"

#include "render/FaceSceneImpl.h"

#include <vtkCellArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace mien::render
{
namespace detail
{
namespace
{

void copyColumns(const Eigen::Matrix3Xf& source, vtkFloatArray* target)
{
  // Matrix3Xf is column-major: x y z of each vertex in a row, exactly vtkFloatArray's layout.
  if (source.cols() == 0)
  {
    return; // an absent eyeball: nothing to copy (and memcpy may not be given null pointers)
  }
  std::memcpy(target->GetPointer(0), source.data(), sizeof(float) * 3 * static_cast<size_t>(source.cols()));
  target->Modified();
}

} // namespace

vtkFloatArray* floatArray(const char* name, int components, vtkIdType tuples)
{
  vtkFloatArray* a = vtkFloatArray::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  return a;
}

MeshData::MeshData(const model::TriangleMesh& mesh)
{
  const vtkIdType n = mesh.vertexCount();
  points.TakeReference(floatArray("Points", 3, n));
  normals.TakeReference(floatArray("Normals", 3, n));
  copyColumns(mesh.restPositions(), points);
  copyColumns(mesh.restNormals(), normals);
  auto vtkPointsObject = Ptr<vtkPoints>::New();
  vtkPointsObject->SetData(points);
  polyData->SetPoints(vtkPointsObject);
  polyData->GetPointData()->SetNormals(normals);
  auto cells = Ptr<vtkCellArray>::New();
  cells->AllocateExact(mesh.triangleCount(), 3 * mesh.triangleCount());
  for (int t = 0; t < mesh.triangleCount(); ++t)
  {
    const vtkIdType ids[3] = {mesh.triangles()(0, t), mesh.triangles()(1, t), mesh.triangles()(2, t)};
    cells->InsertNextCell(3, ids);
  }
  polyData->SetPolys(cells);
}

void MeshData::update(const Eigen::Matrix3Xf& positions, const Eigen::Matrix3Xf& normalValues)
{
  // Only the arrays are marked modified (not the polydata): mappers then refresh the vertex
  // buffers and keep the index buffers, which a whole-dataset change would rebuild too.
  copyColumns(positions, points);
  copyColumns(normalValues, normals);
  polyData->GetPoints()->Modified();
}

} // namespace detail

FaceScene::Impl::Impl(const model::Face& f)
  : face(f)
  , skin(f.mesh)
  , leftEye(f.leftEye)
  , rightEye(f.rightEye)
{
  double bounds[6];
  skin.polyData->GetBounds(bounds);
  size = std::max(1e-6, std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
                                  (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
                                  (bounds[5] - bounds[4]) * (bounds[5] - bounds[4])));
  buildSkin();
  buildEye(leftEye, leftEyeActor, face.leftEye, face.rig.leftEyeCentre);
  buildEye(rightEye, rightEyeActor, face.rightEye, face.rig.rightEyeCentre);
  buildMuscles();
  buildNormals();
  buildTags();
  buildPivots();
  buildLandmarks();
}

FaceScene::FaceScene(const model::Face& face)
  : impl_((routeVtkMessages(), std::make_unique<Impl>(face))) // before the first VTK object

{
  impl_->applyDisplay();
}

FaceScene::~FaceScene() = default;

void FaceScene::addTo(vtkRenderer* renderer, vtkRenderer* overlay)
{
  for (vtkActor* actor :
       {impl_->skinActor.Get(), impl_->leftEyeActor.Get(), impl_->rightEyeActor.Get(), impl_->silhouetteActor.Get(),
        impl_->muscleActor.Get(), impl_->muscleShapeActor.Get(), impl_->normalActor.Get(), impl_->tagActor.Get(),
        impl_->landmarkActor.Get(), impl_->currentLandmarkActor.Get(), impl_->guideActor.Get()})
  {
    renderer->AddActor(actor);
  }
  impl_->silhouette->SetCamera(renderer->GetActiveCamera());
  vtkRenderer* handles = overlay != nullptr ? overlay : renderer;
  impl_->highlight.addTo(handles);
  handles->AddActor(impl_->pivotActor);
}

void FaceScene::setPivotHandlesVisible(bool visible)
{
  impl_->pivotsShown = visible;
  impl_->pivotActor->SetVisibility(visible);
}

void FaceScene::rigChanged()
{
  impl_->updatePivotData();
  impl_->updateMuscleData();
  impl_->applyDisplay();
  setSelectedMuscle(impl_->selectedMuscle);
}

void FaceScene::tagsChanged()
{
  impl_->updateTagData();
  impl_->updateTags();
  impl_->tagsStale = false;
  impl_->applyDisplay();
}

void FaceScene::setSelectedMuscle(int muscle)
{
  impl_->selectedMuscle = muscle;
  if (muscle >= 0 && muscle < static_cast<int>(impl_->face.rig.muscles.size()))
  {
    impl_->highlight.show(impl_->face.rig.muscles[static_cast<size_t>(muscle)], 0.012 * impl_->size);
  }
  else
  {
    impl_->highlight.hide();
  }
}

void FaceScene::setSkinValues(const std::vector<float>& values, float maximum)
{
  if (values.empty())
  {
    impl_->skinValues = nullptr;
    impl_->applyDisplay();
    return;
  }
  if (values.size() != static_cast<size_t>(impl_->face.mesh.vertexCount()))
  {
    throw std::invalid_argument("skin values: " + std::to_string(values.size()) + " for " +
                                std::to_string(impl_->face.mesh.vertexCount()) + " vertices");
  }
  auto array = detail::Ptr<vtkFloatArray>::New();
  array->SetName("skinValues");
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  impl_->skinValues = array;
  vtkLookupTable* lut = impl_->skinValueColours;
  lut->SetTableRange(0.0, std::max(maximum, 1e-12f));
  lut->SetHueRange(0.0, 0.0); // white through pink to deep red
  lut->SetSaturationRange(0.0, 0.95);
  lut->SetValueRange(1.0, 0.75);
  lut->SetNumberOfTableValues(256);
  lut->Build();
  impl_->applyDisplay();
}

bool FaceScene::showsSkinValues() const
{
  return impl_->skinValues != nullptr;
}

int FaceScene::selectedMuscle() const
{
  return impl_->selectedMuscle;
}

double FaceScene::size() const
{
  return impl_->size;
}

void FaceScene::setPose(const model::PosedFace& posed, const model::PrimitiveValues& values)
{
  impl_->skin.update(posed.positions, posed.normals);
  if (!impl_->face.leftEye.empty())
  {
    impl_->leftEye.update(posed.leftEyePositions, posed.leftEyeNormals);
  }
  if (!impl_->face.rightEye.empty())
  {
    impl_->rightEye.update(posed.rightEyePositions, posed.rightEyeNormals);
  }
  impl_->setMuscleContractions(values);
  const model::PrimitiveLayout layout(impl_->face.rig);
  const bool complete = values.size() == static_cast<size_t>(layout.size());
  if (impl_->display.showTags)
  {
    impl_->updateTags();
    impl_->tagsStale = false;
  }
  else
  {
    impl_->tagsStale = true; // brought up to date when they are shown
  }
  // The inside of the head shows only through the open mouth.
  const bool open = complete && std::fabs(values[static_cast<size_t>(layout.of(model::PrimitiveKind::Jaw))]) > 0.25f;
  if (open != impl_->mouthOpen)
  {
    // Only the inside's visibility: the whole display set-up would touch the skin's arrays and
    // make its mappers rebuild their buffers on a frame where only the pose changed.
    impl_->mouthOpen = open;
    impl_->applyInsideVisibility();
  }
  if (impl_->display.mode == DisplayMode::Comic)
  {
    impl_->updateComicBands(posed.normals);
  }
}

void FaceScene::setDisplay(const DisplaySettings& display)
{
  impl_->display = display;
  if (display.showTags && impl_->tagsStale)
  {
    impl_->updateTags();
    impl_->tagsStale = false;
  }
  impl_->applyDisplay();
}

int FaceScene::normalsShown() const
{
  return impl_->normalsShown;
}

bool FaceScene::skinMaterialInUse() const
{
  return impl_->skinMapper->skinShaderInUse();
}

bool FaceScene::skinGrainInUse() const
{
  return impl_->skinMapper->skinGrainInUse();
}

const std::vector<std::string>& FaceScene::warnings() const
{
  return impl_->warnings;
}

const DisplaySettings& FaceScene::display() const
{
  return impl_->display;
}

} // namespace mien::render
