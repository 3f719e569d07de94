#include "render/FaceScene.h"

#include "render/MuscleHighlight.h"
#include "render/PoseMapper.h"
#include "render/SkinSurface.h"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkCubeSource.h>
#include <vtkIdList.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkLineSource.h>
#include <vtkLookupTable.h>
#include <vtkLoopSubdivisionFilter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataSilhouette.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkShaderProperty.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <cstring>
#include <limits>

namespace mien::render
{
namespace
{

template <typename T>
using Ptr = vtkSmartPointer<T>;

constexpr std::array<double, 3> skinColour{0.87, 0.69, 0.58};

vtkFloatArray* floatArray(const char* name, int components, vtkIdType tuples)
{
  vtkFloatArray* a = vtkFloatArray::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  return a;
}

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

// A polydata over the mesh's triangles with float points and normals the pose overwrites.
struct MeshData
{
  Ptr<vtkPolyData> polyData = Ptr<vtkPolyData>::New();
  Ptr<vtkFloatArray> points;
  Ptr<vtkFloatArray> normals;

  explicit MeshData(const model::TriangleMesh& mesh)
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

  void update(const Eigen::Matrix3Xf& positions, const Eigen::Matrix3Xf& normalValues)
  {
    // Only the arrays are marked modified (not the polydata): mappers then refresh the vertex
    // buffers and keep the index buffers, which a whole-dataset change would rebuild too.
    copyColumns(positions, points);
    copyColumns(normalValues, normals);
    polyData->GetPoints()->Modified();
  }
};

// Sclera, iris and pupil told apart by the angle from the eye's forward (+z) axis at rest.
Ptr<vtkUnsignedCharArray> eyeColours(const model::TriangleMesh& eye, const Eigen::Vector3f& centre)
{
  auto colours = Ptr<vtkUnsignedCharArray>::New();
  colours->SetName("Colors");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(eye.vertexCount());
  for (int v = 0; v < eye.vertexCount(); ++v)
  {
    const Eigen::Vector3f d = (eye.restPositions().col(v) - centre).normalized();
    const float c = d.z();
    const std::array<unsigned char, 3> rgb = c > 0.97f   ? std::array<unsigned char, 3>{15, 12, 10}
                                             : c > 0.86f ? std::array<unsigned char, 3>{74, 104, 138}
                                                         : std::array<unsigned char, 3>{236, 232, 226};
    colours->SetTypedTuple(v, rgb.data());
  }
  return colours;
}

} // namespace

struct FaceScene::Impl
{
  const model::Face& face;
  DisplaySettings display;
  MeshData skin;
  MeshData leftEye;
  MeshData rightEye;
  Ptr<vtkActor> skinActor = Ptr<vtkActor>::New();
  Ptr<vtkActor> leftEyeActor = Ptr<vtkActor>::New();
  Ptr<vtkActor> rightEyeActor = Ptr<vtkActor>::New();
  Ptr<PoseMapper> skinMapper = Ptr<PoseMapper>::New();
  // Smooth display: re-executes whenever the posed points change, like the rest of the pipeline.
  Ptr<vtkLoopSubdivisionFilter> subdivision = Ptr<vtkLoopSubdivisionFilter>::New();
  Ptr<vtkUnsignedCharArray> skinColours; // null when the face has none
  Ptr<vtkTexture> texture;                // the base-colour image; null without one
  Ptr<vtkUnsignedCharArray> partColours;  // per triangle; null when no part has a colour
  Ptr<vtkUnsignedCharArray> cellColours;  // partColours of the cells drawn
  std::vector<int> cellTriangle;          // cell -> skin triangle; empty: the same index
  std::vector<std::string> hiddenParts;   // as last applied
  std::vector<std::string> warnings;
  Ptr<vtkFloatArray> comicLight = Ptr<vtkFloatArray>::New();
  Ptr<vtkLookupTable> comicBands = Ptr<vtkLookupTable>::New();
  Ptr<vtkPolyDataSilhouette> silhouette = Ptr<vtkPolyDataSilhouette>::New();
  Ptr<vtkActor> silhouetteActor = Ptr<vtkActor>::New();

  Ptr<vtkPolyData> muscles = Ptr<vtkPolyData>::New();
  Ptr<vtkActor> muscleActor = Ptr<vtkActor>::New();
  Ptr<vtkActor> normalActor = Ptr<vtkActor>::New();
  Ptr<vtkPolyData> tags = Ptr<vtkPolyData>::New();
  Ptr<vtkActor> tagActor = Ptr<vtkActor>::New();
  Ptr<vtkGlyph3DMapper> tagMapper = Ptr<vtkGlyph3DMapper>::New();
  MuscleHighlight highlight;
  int selectedMuscle = -1;
  Ptr<vtkPolyData> pivots = Ptr<vtkPolyData>::New();
  Ptr<vtkActor> pivotActor = Ptr<vtkActor>::New();
  bool pivotsShown = false;
  double size = 1; // the face's bounding-box diagonal: glyphs scale with it
  bool mouthOpen = false; // the inside is only drawn when it can be seen
  bool tagsStale = false;

  explicit Impl(const model::Face& f)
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
  }

  void buildPivots()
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

  void updatePivotData()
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

  void buildSkin()
  {
    skinMapper->SetInputData(skin.polyData);
    skinMapper->ScalarVisibilityOff();
    skinMapper->fitShiftScaleTo(skin.polyData->GetBounds());
    skinActor->SetMapper(skinMapper);
    subdivision->SetInputData(skin.polyData);
    vtkProperty* p = skinActor->GetProperty();
    p->SetColor(skinColour[0], skinColour[1], skinColour[2]);
    p->SetSpecular(0.18);
    p->SetSpecularPower(18);
    p->SetDiffuse(0.85);
    p->SetAmbient(0.08);
    // The inside of the head, seen through an open mouth, reads as the mouth's dark interior: the
    // skin's back faces are drawn in a dark red, after lighting and texture, in the skin's own
    // pass (a second actor culling front faces uploaded and processed every vertex again).
    // Back faces are culled while the mouth is shut (applyInsideVisibility): drawn, they cost
    // half a frame again at 800x800, in llvmpipe's triangle set-up.
    skinActor->GetShaderProperty()->AddFragmentShaderReplacement(
      "//VTK::DepthPeeling::Impl", true,
      "if (!gl_FrontFacing) { gl_FragData[0] = vec4(0.16, 0.04, 0.047, gl_FragData[0].a); }\n"
      "//VTK::DepthPeeling::Impl",
      false);

    // Cel shading: the light's intensity per vertex, interpolated per pixel and only then mapped
    // through three flat colours (a texture lookup), so band edges are crisp curves.
    if (face.skinColours.cols() == face.mesh.vertexCount() && face.mesh.vertexCount() > 0)
    {
      skinColours = Ptr<vtkUnsignedCharArray>::New();
      skinColours->SetName("Colors");
      skinColours->SetNumberOfComponents(3);
      skinColours->SetNumberOfTuples(face.mesh.vertexCount());
      for (int v = 0; v < face.mesh.vertexCount(); ++v)
      {
        const auto c = face.skinColours.col(v);
        const unsigned char rgb[3] = {static_cast<unsigned char>(std::lround(255 * std::clamp(c.x(), 0.0f, 1.0f))),
                                      static_cast<unsigned char>(std::lround(255 * std::clamp(c.y(), 0.0f, 1.0f))),
                                      static_cast<unsigned char>(std::lround(255 * std::clamp(c.z(), 0.0f, 1.0f)))};
        skinColours->SetTypedTuple(v, rgb);
      }
    }
    if (auto uvs = textureCoordinates(face))
    {
      skin.polyData->GetPointData()->SetTCoords(uvs);
      std::string error;
      texture = loadTexture(face, error);
      if (!texture && !error.empty())
      {
        warnings.push_back(error);
      }
    }
    partColours = render::partColours(face, skinColour);
    cellColours = partColours;
    comicLight->SetName("ComicLight");
    comicLight->SetNumberOfComponents(1);
    comicLight->SetNumberOfTuples(face.mesh.vertexCount());
    comicBands->SetNumberOfTableValues(3);
    const std::array<double, 3> shade{0.55, 0.8, 1.0};
    for (int i = 0; i < 3; ++i)
    {
      comicBands->SetTableValue(i, skinColour[0] * shade[static_cast<size_t>(i)], skinColour[1] * shade[static_cast<size_t>(i)],
                                skinColour[2] * shade[static_cast<size_t>(i)], 1.0);
    }
    comicBands->SetTableRange(0.0, 1.0);
    silhouette->SetInputData(skin.polyData);
    silhouette->SetEnableFeatureAngle(1);
    silhouette->SetFeatureAngle(75);
    silhouette->BorderEdgesOn();
    auto silhouetteMapper = Ptr<vtkPolyDataMapper>::New();
    silhouetteMapper->SetInputConnection(silhouette->GetOutputPort());
    silhouetteMapper->ScalarVisibilityOff();
    silhouetteActor->SetMapper(silhouetteMapper);
    silhouetteActor->GetProperty()->SetColor(0.08, 0.05, 0.05);
    silhouetteActor->GetProperty()->SetLineWidth(2.5);
    silhouetteActor->GetProperty()->LightingOff();
  }

  void buildEye(MeshData& data, vtkActor* actor, const model::TriangleMesh& mesh, const Eigen::Vector3f& centre)
  {
    data.polyData->GetPointData()->SetScalars(eyeColours(mesh, centre));
    auto mapper = Ptr<PoseMapper>::New();
    mapper->SetInputData(data.polyData);
    mapper->fitShiftScaleTo(data.polyData->GetBounds());
    mapper->SetColorModeToDirectScalars();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetSpecular(0.6);
    actor->GetProperty()->SetSpecularPower(60);
  }

  // The muscle glyphs' points and arrays, from the rig as it is now (muscles may have been
  // added, removed or moved since the scene was built).
  void updateMuscleData()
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
      const model::LinearMuscle& muscle = face.rig.muscles[static_cast<size_t>(i)];
      points->SetPoint(i, muscle.tail.x(), muscle.tail.y(), muscle.tail.z());
      const Eigen::Vector3f d = muscle.head - muscle.tail;
      direction->SetTuple3(i, d.x(), d.y(), d.z());
      contraction->SetValue(i, 0.0f);
    }
    muscles->SetPoints(points);
    muscles->GetPointData()->AddArray(direction);
    muscles->GetPointData()->SetScalars(contraction);
    muscles->Modified();
  }

  void buildMuscles()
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
  }

  // Normals are drawn about two edges long, so they stay readable on any mesh density.
  double meanEdgeLength() const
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

  void buildNormals()
  {
    auto line = Ptr<vtkLineSource>::New();
    line->SetPoint1(0, 0, 0);
    line->SetPoint2(1, 0, 0);
    auto mapper = Ptr<vtkGlyph3DMapper>::New();
    mapper->SetInputData(skin.polyData);
    mapper->SetSourceConnection(line->GetOutputPort());
    mapper->SetOrientationArray("Normals");
    mapper->SetOrientationModeToDirection();
    mapper->ScalingOn();
    mapper->SetScaleModeToNoDataScaling();
    mapper->SetScaleFactor(2.0 * meanEdgeLength());
    mapper->ScalarVisibilityOff();
    normalActor->SetMapper(mapper);
    normalActor->GetProperty()->SetColor(0.25, 0.55, 0.95);
    normalActor->GetProperty()->LightingOff();
  }

  void buildTags()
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
  void updateTagData()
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
    const std::array<std::array<double, 3>, 6> palette{{{0.95, 0.6, 0.1}, {0.2, 0.75, 0.3}, {0.3, 0.5, 0.95},
                                                         {0.85, 0.25, 0.7}, {0.9, 0.85, 0.2}, {0.4, 0.85, 0.9}}};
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
  void updateTags()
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

  // The key light's intensity at each vertex, for the comic bands.
  void updateComicBands(const Eigen::Matrix3Xf& normals)
  {
    const Eigen::Vector3f light = Eigen::Vector3f(-0.35f, 0.55f, 0.75f).normalized();
    for (int v = 0; v < normals.cols(); ++v)
    {
      comicLight->SetValue(v, std::clamp(normals.col(v).dot(light), 0.0f, 1.0f));
    }
    comicLight->Modified();
  }

  // Draws the cells of the shown parts only; their colours follow.
  void applyHiddenParts()
  {
    if (display.hiddenParts == hiddenParts)
    {
      return;
    }
    hiddenParts = display.hiddenParts;
    skin.polyData->SetPolys(visibleCells(face, hiddenParts, cellTriangle));
    if (partColours)
    {
      cellColours = Ptr<vtkUnsignedCharArray>::New();
      cellColours->SetName("PartColours");
      cellColours->SetNumberOfComponents(3);
      cellColours->SetNumberOfTuples(static_cast<vtkIdType>(cellTriangle.size()));
      for (size_t c = 0; c < cellTriangle.size(); ++c)
      {
        cellColours->SetTypedTuple(static_cast<vtkIdType>(c), partColours->GetPointer(3 * cellTriangle[c]));
      }
    }
    if (hiddenParts.empty())
    {
      cellTriangle.clear();
    }
  }

  // In the surface modes back faces (the inside) are drawn only while the mouth is open; in
  // wireframe and points nothing is culled, and edges seen from behind (through the mouth) take
  // the inside's colour. Toggling the culling is a GL state change, not a new shader or buffer.
  void applyInsideVisibility()
  {
    const DisplayMode mode = display.mode;
    const bool surface = mode != DisplayMode::Wireframe && mode != DisplayMode::Points;
    skinActor->GetProperty()->SetBackfaceCulling(surface && !mouthOpen);
  }

  void applyDisplay()
  {
    applyHiddenParts();
    vtkProperty* p = skinActor->GetProperty();
    const DisplayMode mode = display.mode;
    p->SetRepresentation(mode == DisplayMode::Wireframe ? VTK_WIREFRAME
                         : mode == DisplayMode::Points  ? VTK_POINTS
                                                        : VTK_SURFACE);
    p->SetInterpolation(mode == DisplayMode::Flat ? VTK_FLAT : VTK_GOURAUD);
    p->SetPointSize(3);
    p->SetLineWidth(1);
    const bool comic = mode == DisplayMode::Comic;
    p->SetLighting(!comic);
    if (comic)
    {
      updateComicBands(Eigen::Map<const Eigen::Matrix3Xf>(skin.normals->GetPointer(0), 3, face.mesh.vertexCount()));
      skin.polyData->GetPointData()->SetScalars(comicLight);
      skinMapper->SetLookupTable(comicBands);
      skinMapper->SetColorModeToMapScalars();
      skinMapper->UseLookupTableScalarRangeOn();
      skinMapper->InterpolateScalarsBeforeMappingOn();
      skinMapper->ScalarVisibilityOn();
    }
    const bool textured = !comic && texture && display.showTexture;
    skinActor->SetTexture(textured ? texture.Get() : nullptr);
    // A texture shows its own colours: the material is white under it.
    p->SetColor(textured ? 1.0 : skinColour[0], textured ? 1.0 : skinColour[1], textured ? 1.0 : skinColour[2]);
    skin.polyData->GetCellData()->SetScalars(nullptr);
    if (comic)
    {
      skinMapper->SetScalarModeToUsePointData();
    }
    else if (textured && !cellColours)
    {
      skin.polyData->GetPointData()->SetScalars(nullptr);
      skinMapper->ScalarVisibilityOff();
    }
    else if (skinColours && !textured)
    {
      skin.polyData->GetPointData()->SetScalars(skinColours);
      skinMapper->SetScalarModeToUsePointData();
      skinMapper->SetColorModeToDirectScalars();
      skinMapper->InterpolateScalarsBeforeMappingOff();
      skinMapper->ScalarVisibilityOn();
    }
    else if (cellColours)
    {
      skin.polyData->GetPointData()->SetScalars(nullptr);
      skin.polyData->GetCellData()->SetScalars(cellColours);
      skinMapper->SetScalarModeToUseCellData();
      skinMapper->SetColorModeToDirectScalars();
      skinMapper->ScalarVisibilityOn();
    }
    else
    {
      skin.polyData->GetPointData()->SetScalars(nullptr);
      skinMapper->ScalarVisibilityOff();
    }
    const int levels = std::clamp(display.subdivision, 0, 2);
    if (levels > 0)
    {
      subdivision->SetNumberOfSubdivisions(levels);
      skinMapper->SetInputConnection(subdivision->GetOutputPort());
    }
    else
    {
      skinMapper->SetInputData(skin.polyData);
    }
    skinActor->SetVisibility(display.showFace);
    applyInsideVisibility();
    silhouetteActor->SetVisibility(display.showFace && comic);
    leftEyeActor->SetVisibility(display.showLeftEye && !face.leftEye.empty());
    rightEyeActor->SetVisibility(display.showRightEye && !face.rightEye.empty());
    muscleActor->SetVisibility(display.showMuscles && !face.rig.muscles.empty());
    normalActor->SetVisibility(display.showNormals);
    tagActor->SetVisibility(display.showTags && tags->GetNumberOfPoints() > 0);
  }
};

FaceScene::FaceScene(const model::Face& face)
  : impl_(std::make_unique<Impl>(face))
{
  impl_->applyDisplay();
}

FaceScene::~FaceScene() = default;

void FaceScene::addTo(vtkRenderer* renderer, vtkRenderer* overlay)
{
  for (vtkActor* actor : {impl_->skinActor.Get(), impl_->leftEyeActor.Get(), impl_->rightEyeActor.Get(),
                          impl_->silhouetteActor.Get(), impl_->muscleActor.Get(), impl_->normalActor.Get(),
                          impl_->tagActor.Get()})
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
  const model::PrimitiveLayout layout(impl_->face.rig);
  const bool complete = values.size() == static_cast<size_t>(layout.size());
  auto* contraction = vtkFloatArray::SafeDownCast(impl_->muscles->GetPointData()->GetScalars());
  for (vtkIdType i = 0; complete && i < contraction->GetNumberOfTuples() && i < layout.muscleCount(); ++i)
  {
    contraction->SetValue(i, values[static_cast<size_t>(layout.ofMuscle(static_cast<int>(i)))]);
  }
  contraction->Modified();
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

const std::vector<std::string>& FaceScene::warnings() const
{
  return impl_->warnings;
}

const DisplaySettings& FaceScene::display() const
{
  return impl_->display;
}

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

Pick FaceScene::pick(vtkRenderer* renderer, double x, double y, double handlePixels) const
{
  Pick result;
  const model::Face& face = impl_->face;
  if (impl_->pivotsShown)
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
    if (result.kind != Pick::Kind::None)
    {
      return result;
    }
  }
  // Handles of every muscle when they are shown, else of the selected one (its handles are drawn).
  const int selected = impl_->selectedMuscle;
  if (impl_->display.showMuscles || selected >= 0)
  {
    double best = handlePixels * handlePixels;
    for (size_t m = 0; m < face.rig.muscles.size(); ++m)
    {
      if (!impl_->display.showMuscles && static_cast<int>(m) != selected)
      {
        continue;
      }
      const model::LinearMuscle& muscle = face.rig.muscles[m];
      for (const auto& [point, kind] : {std::pair{muscle.head, Pick::Kind::MuscleHead}, std::pair{muscle.tail, Pick::Kind::MuscleTail}})
      {
        const double distance = squaredDisplayDistance(renderer, point, x, y);
        if (distance < best)
        {
          best = distance;
          result = {kind, static_cast<int>(m), -1};
        }
      }
    }
    if (result.kind != Pick::Kind::None)
    {
      return result;
    }
  }
  auto picker = vtkSmartPointer<vtkCellPicker>::New();
  picker->SetTolerance(0.0005);
  picker->PickFromListOn();
  picker->AddPickList(impl_->skinActor);
  if (!impl_->display.showFace || picker->Pick(x, y, 0.0, renderer) == 0 || picker->GetCellId() < 0)
  {
    return result;
  }
  // The picked triangle's corner nearest the hit point (on the unsubdivided skin).
  double hit[3];
  picker->GetPickPosition(hit);
  const Eigen::Vector3f at(static_cast<float>(hit[0]), static_cast<float>(hit[1]), static_cast<float>(hit[2]));
  result.position = at;
  const vtkIdType cell = picker->GetCellId();
  const bool subdivided = impl_->display.subdivision > 0;
  vtkPolyData* skin = impl_->skin.polyData;
  float best = std::numeric_limits<float>::max();
  const auto consider = [&](vtkIdType v) {
    double p[3];
    skin->GetPoint(v, p);
    const float d = (Eigen::Vector3f(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])) - at).norm();
    if (d < best)
    {
      best = d;
      result.index = static_cast<int>(v);
    }
  };
  if (!subdivided && cell < skin->GetNumberOfCells())
  {
    auto ids = vtkSmartPointer<vtkIdList>::New();
    skin->GetCellPoints(cell, ids);
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      consider(ids->GetId(i));
    }
  }
  else
  {
    for (vtkIdType v = 0; v < skin->GetNumberOfPoints(); ++v)
    {
      consider(v);
    }
  }
  result.kind = Pick::Kind::Vertex;
  // Where on the rest shape the hit lies (muscle heads live there): the same barycentric point of
  // the rest triangle, or the nearest vertex's rest position on a subdivided skin.
  result.restPosition = face.mesh.restPositions().col(result.index);
  const vtkIdType triangle =
    impl_->cellTriangle.empty() || cell >= static_cast<vtkIdType>(impl_->cellTriangle.size())
      ? cell
      : impl_->cellTriangle[static_cast<size_t>(cell)];
  if (!subdivided && triangle < face.mesh.triangleCount())
  {
    const double* pc = picker->GetPCoords();
    const auto tri = face.mesh.triangles().col(triangle);
    const auto& rest = face.mesh.restPositions();
    result.restPosition = (1.0f - static_cast<float>(pc[0] + pc[1])) * rest.col(tri(0)) +
                          static_cast<float>(pc[0]) * rest.col(tri(1)) + static_cast<float>(pc[1]) * rest.col(tri(2));
  }
  const auto& tags = face.tags.tags();
  for (size_t t = 0; t < tags.size() && result.tag < 0; ++t)
  {
    if (std::find(tags[t].vertices.begin(), tags[t].vertices.end(), result.index) != tags[t].vertices.end())
    {
      result.tag = static_cast<int>(t);
    }
  }
  return result;
}

} // namespace mien::render
