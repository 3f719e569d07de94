// FaceScene's skin and eyes, and the display modes: colours, texture, parts shown, comic bands
// and outline, subdivision, what is visible (see FaceSceneImpl.h).
#include "render/FaceSceneImpl.h"

#include "render/SkinSurface.h"

#include <vtkCellData.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkShaderProperty.h>
#include <vtkUniforms.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace mien::render
{

using detail::Ptr;
using detail::skinColour;

namespace
{

// The see-through wireframe's edges: pale, faint, blended.
constexpr std::array<double, 3> xrayColour{0.70, 0.85, 1.0};
constexpr double xrayOpacity = 0.12;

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

void FaceScene::Impl::buildSkin()
{
  skinMapper->SetInputData(skin.polyData);
  skinMapper->ScalarVisibilityOff();
  skinMapper->fitShiftScaleTo(skin.polyData->GetBounds());
  skinActor->SetMapper(skinMapper);
  subdivision->SetInputData(skin.polyData);
  vtkProperty* p = skinActor->GetProperty();
  p->SetColor(skinColour[0], skinColour[1], skinColour[2]);
  // The skin material (PoseMapper::setSkinShading): a dim, broad sheen, not a plastic highlight.
  skinMapper->setSkinShading(true);
  // Its grain over the rest surface: patches of sheen about 1/130 of the face's size (3 mm on
  // the default head), fixed to the skin as it moves.
  auto rest = Ptr<vtkFloatArray>::Take(detail::floatArray("SkinRest", 3, face.mesh.vertexCount()));
  std::copy(face.mesh.restPositions().data(), face.mesh.restPositions().data() + face.mesh.restPositions().size(),
            rest->GetPointer(0));
  skin.polyData->GetPointData()->AddArray(rest);
  skinMapper->setSkinGrain("SkinRest", static_cast<float>(130.0 / size));
  p->SetSpecular(0.3);
  p->SetSpecularPower(12);
  p->SetSpecularColor(1.0, 0.97, 0.94);
  p->SetDiffuse(0.88);
  p->SetAmbient(0.09);
  // The inside of the head, seen through an open mouth, reads as the mouth's dark interior: the
  // skin's back faces are drawn in a dark red, after lighting and texture, in the skin's own
  // pass (a second actor culling front faces uploaded and processed every vertex again).
  // Back faces are culled while the mouth is shut (applyInsideVisibility): drawn, they cost
  // half a frame again at 800x800, in llvmpipe's triangle set-up.
  // The see-through wireframe turns that off (the uniform insideDark), so its edges are one colour.
  skinActor->GetShaderProperty()->AddFragmentShaderReplacement(
    "//VTK::DepthPeeling::Impl", true,
    "if (!gl_FrontFacing && insideDark > 0.5) { gl_FragData[0] = vec4(0.16, 0.04, 0.047, gl_FragData[0].a); }\n"
    "//VTK::DepthPeeling::Impl",
    false);
  skinActor->GetShaderProperty()->GetFragmentCustomUniforms()->SetUniformf("insideDark", 1.0f);
  buildSkinColours();
  buildComic();
}

// The skin's own colours: per vertex, the base-colour texture, the parts' colours.
void FaceScene::Impl::buildSkinColours()
{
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
}

// Cel shading: the light's intensity per vertex, interpolated per pixel and only then mapped
// through three flat colours (a texture lookup), so band edges are crisp curves. Then the comic
// mode's outline.
void FaceScene::Impl::buildComic()
{
  comicLight->SetName("ComicLight");
  comicLight->SetNumberOfComponents(1);
  comicLight->SetNumberOfTuples(face.mesh.vertexCount());
  comicBands->SetNumberOfTableValues(3);
  const std::array<double, 3> shade{0.55, 0.8, 1.0};
  for (int i = 0; i < 3; ++i)
  {
    comicBands->SetTableValue(i, skinColour[0] * shade[static_cast<size_t>(i)],
                              skinColour[1] * shade[static_cast<size_t>(i)],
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

void FaceScene::Impl::buildEye(MeshData& data, vtkActor* actor, const model::TriangleMesh& mesh,
                               const Eigen::Vector3f& centre)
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

// The key light's intensity at each vertex, for the comic bands.
void FaceScene::Impl::updateComicBands(const Eigen::Matrix3Xf& normals)
{
  const Eigen::Vector3f light = Eigen::Vector3f(-0.35f, 0.55f, 0.75f).normalized();
  for (int v = 0; v < normals.cols(); ++v)
  {
    comicLight->SetValue(v, std::clamp(normals.col(v).dot(light), 0.0f, 1.0f));
  }
  comicLight->Modified();
}

// Draws the cells of the shown parts only; their colours follow.
void FaceScene::Impl::applyHiddenParts()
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
void FaceScene::Impl::applyInsideVisibility()
{
  const DisplayMode mode = display.mode;
  const bool surface =
    mode != DisplayMode::Wireframe && mode != DisplayMode::WireframeXray && mode != DisplayMode::Points;
  skinActor->GetProperty()->SetBackfaceCulling(surface && !mouthOpen);
}

// The steps in this order: which parts are drawn, how, in what colours, how smooth, and what is
// visible.
void FaceScene::Impl::applyDisplay()
{
  applyHiddenParts();
  applyRepresentation();
  applyColouring();
  applySubdivision();
  applyNormalSample();
  applyVisibility();
}

// Surface, wireframe or points; flat or smooth; lit unless comic or see-through. The see-through
// wireframe is the plain wireframe unlit, faint and blended (no depth written), so edges behind
// show through those in front and the mesh's density reads as brightness.
void FaceScene::Impl::applyRepresentation()
{
  vtkProperty* p = skinActor->GetProperty();
  const DisplayMode mode = display.mode;
  const bool xray = mode == DisplayMode::WireframeXray;
  p->SetRepresentation(mode == DisplayMode::Wireframe || xray ? VTK_WIREFRAME
                       : mode == DisplayMode::Points          ? VTK_POINTS
                                                              : VTK_SURFACE);
  p->SetInterpolation(mode == DisplayMode::Flat ? VTK_FLAT : VTK_GOURAUD);
  p->SetPointSize(3);
  p->SetLineWidth(1);
  p->SetLighting(mode != DisplayMode::Comic && !xray);
  p->SetOpacity(xray ? xrayOpacity : 1.0);
  skinActor->GetShaderProperty()->GetFragmentCustomUniforms()->SetUniformf("insideDark", xray ? 0.0f : 1.0f);
}

// The comic bands, a texture, the vertex colours, the parts' colours or the plain material.
void FaceScene::Impl::applyColouring()
{
  vtkProperty* p = skinActor->GetProperty();
  if (skinValues)
  {
    // Values over everything else: the texture and the skin's colours would hide them.
    skinActor->SetTexture(nullptr);
    p->SetColor(1.0, 1.0, 1.0);
    skin.polyData->GetCellData()->SetScalars(nullptr);
    skin.polyData->GetPointData()->SetScalars(skinValues);
    skinMapper->SetLookupTable(skinValueColours);
    skinMapper->SetColorModeToMapScalars();
    skinMapper->UseLookupTableScalarRangeOn();
    skinMapper->SetScalarModeToUsePointData();
    skinMapper->InterpolateScalarsBeforeMappingOn();
    skinMapper->ScalarVisibilityOn();
    return;
  }
  const bool comic = display.mode == DisplayMode::Comic;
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
  if (display.mode == DisplayMode::WireframeXray)
  {
    // One pale colour: the skin's colours and texture would read as a shaded face again.
    skinActor->SetTexture(nullptr);
    p->SetColor(xrayColour[0], xrayColour[1], xrayColour[2]);
    skin.polyData->GetCellData()->SetScalars(nullptr);
    skin.polyData->GetPointData()->SetScalars(nullptr);
    skinMapper->ScalarVisibilityOff();
    return;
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
}

void FaceScene::Impl::applySubdivision()
{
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
}

void FaceScene::Impl::applyVisibility()
{
  const bool comic = display.mode == DisplayMode::Comic;
  skinActor->SetVisibility(display.showFace);
  applyInsideVisibility();
  silhouetteActor->SetVisibility(display.showFace && comic);
  leftEyeActor->SetVisibility(display.showLeftEye && !face.leftEye.empty());
  rightEyeActor->SetVisibility(display.showRightEye && !face.rightEye.empty());
  muscleActor->SetVisibility(display.showMuscles && !face.rig.muscles.empty());
  muscleShapeActor->SetVisibility(display.showMuscles && !shapeCellMuscle.empty());
  normalActor->SetVisibility(display.showNormals);
  tagActor->SetVisibility(display.showTags && tags->GetNumberOfPoints() > 0);
}

} // namespace mien::render
