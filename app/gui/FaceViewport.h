#pragma once
// The workstation's 3D view: the face scene in a ViewportWidget, the pose evaluator that feeds
// it, and the viewport's edit tools. It shows whatever pose it is given and reports gestures
// (a handle dragged, a brush stroke) as signals; the main window turns those into edits.

#include "gui/ViewportWidget.h"

#include "model/pose/MorphTargets.h"
#include "model/pose/PoseEvaluator.h"
#include "model/rig/Face.h"
#include "render/Camera.h"
#include "render/DisplaySettings.h"
#include "render/FaceScene.h"

#include <QElapsedTimer>

#include <memory>
#include <vector>

class QRubberBand;

namespace mien::gui
{

class FaceViewport : public ViewportWidget
{
  Q_OBJECT

public:
  enum class Tool
  {
    Camera,   // every drag moves the camera
    Muscles,  // drag a muscle's head (snapped to the skin), tail or shape handles (in the view plane)
    TagBrush, // paint the active tag's weights (Ctrl erases); Shift-drag selects a box
    Landmark, // a click on the skin places the Landmarks tool's current landmark (landmarkPicked)
  };

  explicit FaceViewport(QWidget* parent = nullptr);
  ~FaceViewport() override;

  // A new face (the document was replaced): scene and evaluator are rebuilt. `face` must stay
  // alive and its mesh unchanged until the next setFace.
  void setFace(const model::Face* face);
  // Evaluates the pose and shows it (drawn at the next paint).
  void showPose(const model::PrimitiveValues& values);
  // Imported morph targets shown over every pose (for comparing them with muscle expressions);
  // takes effect at the next showPose. A new face clears them.
  void setMorphWeights(model::MorphWeights weights) { morphs_ = std::move(weights); }
  // The rig or the tags changed: the glyphs follow. The pose comes by showPose, once per edit.
  void rigChanged();
  void tagsChanged();

  void setDisplay(const render::DisplaySettings& display);
  render::DisplaySettings display() const;
  void setCameraPreset(render::CameraPreset preset);
  void setSelectedMuscle(int muscle);
  // A value per skin vertex as colour over the skin (render::FaceScene::setSkinValues); empty clears.
  void setSkinValues(const std::vector<float>& values, float maximum);

  // Landmark spheres (render::FaceScene::setLandmarkPoints), kept over a new face.
  void setLandmarkPoints(std::vector<Eigen::Vector3f> points, int highlighted);
  // A surface drawn over the face as a ghost (render::FaceScene::setGuideMesh), kept over a new
  // face; empty triangles hide it.
  void setGuideMesh(Eigen::Matrix3Xf positions, Eigen::Matrix3Xi triangles);

  void setTool(Tool tool);
  Tool tool() const { return tool_; }
  // Brush radius as a fraction of the face's size, strength 0..1.
  void setBrush(double radius, double strength);

  render::Pick pickAt(const QPointF& widgetPosition) const;
  // Where a rest-space point appears in the widget (for tests and overlays).
  QPointF project(const Eigen::Vector3f& world) const;

  const model::PosedFace& posed() const { return posed_; }
  const render::FaceScene* scene() const { return scene_.get(); }
  // Time from the last showPose() to the end of the frame that showed it, in ms.
  double lastResponseMilliseconds() const { return responseMs_; }
  double lastEvaluationMilliseconds() const { return evaluationMs_; }
  // How many poses have been evaluated and shown (one edit should make one).
  int posesShown() const { return posesShown_; }

signals:
  // A click on the skin with the Landmark tool: the skin vertex nearest the hit point.
  void landmarkPicked(int vertex);
  // The user dragged a handle: the muscle's head (snapped to the rest skin) or tail, to `position`.
  // One drag shares one merge id.
  void muscleHandleDragged(int muscle, bool head, const Eigen::Vector3f& position, int mergeId);
  // A handle of a sphincter or sheet (its centre and axes, its origin, fibre end and corners),
  // dragged in the view plane through where it was.
  void muscleShapeHandleDragged(int muscle, model::MuscleHandle handle, const Eigen::Vector3f& position, int mergeId);
  void muscleClicked(int muscle);
  // A rig pivot handle (see render::FaceScene::pivotHandles) dragged in the view plane.
  void pivotDragged(model::Pivot pivot, const Eigen::Vector3f& position, int mergeId);
  // A brush dab: per vertex, how strongly it is painted (0..1, falling off from the centre);
  // `erase` when Ctrl is held. One stroke shares one merge id.
  void brushStroke(const std::vector<int>& vertices, const std::vector<float>& strength, bool erase, int mergeId);

protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void showBand(const QRectF& rect); // the tag brush's box selection, in widget coordinates

private:
  void dab(const QPointF& at, bool erase);
  void boxSelect(const QRectF& box, bool erase);
  Eigen::Vector3f onViewPlane(const QPointF& at, const Eigen::Vector3f& through) const;

  const model::Face* face_ = nullptr;
  std::unique_ptr<render::FaceScene> scene_;
  std::unique_ptr<model::PoseEvaluator> evaluator_;
  model::PosedFace posed_;
  model::MorphWeights morphs_;
  render::DisplaySettings display_;
  Tool tool_ = Tool::Camera;
  double brushRadius_ = 0.06;
  double brushStrength_ = 0.5;
  std::vector<Eigen::Vector3f> landmarkPoints_;
  int landmarkHighlighted_ = -1;
  Eigen::Matrix3Xf guidePositions_;
  Eigen::Matrix3Xi guideTriangles_;

  // The gesture in progress.
  enum class Drag
  {
    None,
    Camera,
    Head,
    Tail,
    Shape, // a sphincter's or sheet's handle
    Pivot,
    Brush,
    Box,
  };
  Drag drag_ = Drag::None;
  int dragMuscle_ = -1;
  model::MuscleHandle dragHandle_ = model::MuscleHandle::Head;
  model::Pivot dragPivot_ = model::Pivot::JawHinge;
  int mergeId_ = 0;
  QPointF boxStart_;
  std::unique_ptr<QRubberBand> band_;

  QElapsedTimer sincePose_;
  bool poseWaiting_ = false;
  double responseMs_ = 0;
  double evaluationMs_ = 0;
  int posesShown_ = 0;
};

} // namespace mien::gui
