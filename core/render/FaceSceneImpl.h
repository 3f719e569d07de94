#pragma once
// Private to FaceScene (not render API): FaceScene::Impl, the scene's VTK objects and state,
// shared by the files that build and update it: FaceScene.cpp (construction, the pose, the
// public calls), SceneDisplay.cpp (skin, eyes and display modes), SceneGlyphs.cpp (muscle,
// normal and tag glyphs, pivot handles) and ScenePicking.cpp (what lies under a point).

#include "render/FaceScene.h"
#include "render/MuscleHighlight.h"
#include "render/PoseMapper.h"

#include <vtkActor.h>
#include <vtkBitArray.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkLookupTable.h>
#include <vtkLoopSubdivisionFilter.h>
#include <vtkPolyData.h>
#include <vtkPolyDataSilhouette.h>
#include <vtkSmartPointer.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>

#include <array>
#include <string>
#include <vector>

namespace mien::render
{
namespace detail
{

template <typename T>
using Ptr = vtkSmartPointer<T>;

inline constexpr std::array<double, 3> skinColour{0.87, 0.69, 0.58};

// A new float array (the caller takes the reference).
vtkFloatArray* floatArray(const char* name, int components, vtkIdType tuples);

// A polydata over the mesh's triangles with float points and normals the pose overwrites.
struct MeshData
{
  Ptr<vtkPolyData> polyData = Ptr<vtkPolyData>::New();
  Ptr<vtkFloatArray> points;
  Ptr<vtkFloatArray> normals;

  explicit MeshData(const model::TriangleMesh& mesh);
  void update(const Eigen::Matrix3Xf& positions, const Eigen::Matrix3Xf& normalValues);
};

} // namespace detail

struct FaceScene::Impl
{
  template <typename T>
  using Ptr = detail::Ptr<T>;
  using MeshData = detail::MeshData;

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
  Ptr<vtkTexture> texture;               // the base-colour image; null without one
  Ptr<vtkUnsignedCharArray> partColours; // per triangle; null when no part has a colour
  Ptr<vtkUnsignedCharArray> cellColours; // partColours of the cells drawn
  std::vector<int> cellTriangle;         // cell -> skin triangle; empty: the same index
  std::vector<std::string> hiddenParts;  // as last applied
  std::vector<std::string> warnings;
  Ptr<vtkFloatArray> skinValues; // FaceScene::setSkinValues; null when none are shown
  Ptr<vtkLookupTable> skinValueColours = Ptr<vtkLookupTable>::New();
  Ptr<vtkFloatArray> comicLight = Ptr<vtkFloatArray>::New();
  Ptr<vtkLookupTable> comicBands = Ptr<vtkLookupTable>::New();
  Ptr<vtkPolyDataSilhouette> silhouette = Ptr<vtkPolyDataSilhouette>::New();
  Ptr<vtkActor> silhouetteActor = Ptr<vtkActor>::New();

  Ptr<vtkPolyData> muscles = Ptr<vtkPolyData>::New(); // linear muscles' arrows (a point each)
  Ptr<vtkActor> muscleActor = Ptr<vtkActor>::New();
  // Sphincters' rims and spokes and sheets' rectangles and fibres, as lines: one cell per line,
  // coloured by its muscle's contraction (shapeCellMuscle: cell -> muscle index).
  Ptr<vtkPolyData> muscleShapes = Ptr<vtkPolyData>::New();
  Ptr<vtkActor> muscleShapeActor = Ptr<vtkActor>::New();
  std::vector<int> shapeCellMuscle;
  Ptr<vtkActor> normalActor = Ptr<vtkActor>::New();
  Ptr<vtkGlyph3DMapper> normalMapper = Ptr<vtkGlyph3DMapper>::New();
  Ptr<vtkBitArray> normalMask; // per vertex: 1 where a normal is drawn (the glyph mapper's mask)
  int normalStride = 0;        // of the mask; 0: not made yet
  int normalsShown = 0;        // how many of the mask's flags are set
  Ptr<vtkPolyData> tags = Ptr<vtkPolyData>::New();
  Ptr<vtkActor> tagActor = Ptr<vtkActor>::New();
  Ptr<vtkGlyph3DMapper> tagMapper = Ptr<vtkGlyph3DMapper>::New();
  MuscleHighlight highlight;
  int selectedMuscle = -1;
  Ptr<vtkPolyData> pivots = Ptr<vtkPolyData>::New();
  Ptr<vtkActor> pivotActor = Ptr<vtkActor>::New();
  bool pivotsShown = false;
  Ptr<vtkPolyData> landmarks = Ptr<vtkPolyData>::New(); // FaceScene::setLandmarkPoints
  Ptr<vtkActor> landmarkActor = Ptr<vtkActor>::New();
  Ptr<vtkPolyData> currentLandmark = Ptr<vtkPolyData>::New();
  Ptr<vtkActor> currentLandmarkActor = Ptr<vtkActor>::New();
  Ptr<vtkPolyData> guide = Ptr<vtkPolyData>::New(); // FaceScene::setGuideMesh
  Ptr<vtkActor> guideActor = Ptr<vtkActor>::New();
  double size = 1;        // the face's bounding-box diagonal: glyphs scale with it
  bool mouthOpen = false; // the inside is only drawn when it can be seen
  bool tagsStale = false;

  explicit Impl(const model::Face& f);

  // Skin, eyes and display modes (SceneDisplay.cpp).
  void buildSkin();
  void buildSkinColours();
  void buildComic();
  void buildEye(MeshData& data, vtkActor* actor, const model::TriangleMesh& mesh, const Eigen::Vector3f& centre);
  void updateComicBands(const Eigen::Matrix3Xf& normals);
  void applyHiddenParts();
  void applyInsideVisibility();
  void applyDisplay();
  void applyRepresentation();
  void applyColouring();
  void applySubdivision();
  void applyVisibility();

  // Glyphs and handles (SceneGlyphs.cpp).
  void buildPivots();
  void buildLandmarks();
  void updatePivotData();
  void updateMuscleData();
  void updateMuscleShapeData();
  void buildMuscles();
  void setMuscleContractions(const model::PrimitiveValues& values);
  double meanEdgeLength() const;
  void buildNormals();
  void applyNormalSample();
  void buildTags();
  void updateTagData();
  void updateTags();

  // Picking (ScenePicking.cpp): each returns a Pick of kind None when nothing is hit.
  Pick pickPivot(vtkRenderer* renderer, double x, double y, double handlePixels) const;
  Pick pickMuscleHandle(vtkRenderer* renderer, double x, double y, double handlePixels) const;
  Pick pickSkin(vtkRenderer* renderer, double x, double y) const;
};

} // namespace mien::render
