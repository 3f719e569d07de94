#pragma once
// The muscle editor: the viewport's tool for it, the symmetric-editing switch, and three panels
// it composes: the rig's muscles in order with the selected one's properties (MuscleListPanel),
// tag painting in the viewport (TagPanel) and the pivots of the jaw, eyelids, eyes and neck
// (PivotPanel). Every change is one undo step through the session; a handle drag or a spin-box
// sweep is merged into one.

#include "gui/FaceViewport.h"

#include <Eigen/Core>
#include <QWidget>

class QCheckBox;
class QTableWidget;

namespace mien::gui
{

class MuscleListPanel;
class PivotPanel;
class Session;
class TagPanel;

class MuscleEditor : public QWidget
{
  Q_OBJECT

public:
  MuscleEditor(Session& session, QWidget* parent = nullptr);

  int selectedMuscle() const;
  void selectMuscle(int index);
  bool symmetric() const;
  void setSymmetric(bool on);
  QString activeTag() const;
  QTableWidget* table() const;

  // The list operations (also on the editor's toolbar).
  void addMuscle(model::MuscleKind kind = model::MuscleKind::Linear);
  void duplicateMuscle();
  void deleteMuscle();
  void moveMuscle(int by); // -1 up, +1 down
  void renameMuscle(const QString& name);
  void mirrorMuscle();

public slots:
  // From the viewport's gestures.
  void handleDragged(int muscle, bool head, const Eigen::Vector3f& position, int mergeId);
  void shapeHandleDragged(int muscle, model::MuscleHandle handle, const Eigen::Vector3f& position, int mergeId);
  void pivotDragged(model::Pivot pivot, const Eigen::Vector3f& position, int mergeId);
  void brushStroke(const std::vector<int>& vertices, const std::vector<float>& strength, bool erase, int mergeId);
  // Shows the contraction column for the pose on screen.
  void setPose(const model::PrimitiveValues& values);

signals:
  void selectedMuscleChanged(int muscle);
  void toolRequested(mien::gui::FaceViewport::Tool tool);
  void brushChanged(double radius, double strength);
  void message(const QString& text, bool warning);

private:
  QLayout* makeToolRow();
  QWidget* makePages();
  void connectSession();

  Session& session_;
  QCheckBox* symmetric_ = nullptr;
  MuscleListPanel* list_ = nullptr;
  TagPanel* tags_ = nullptr;
  PivotPanel* pivots_ = nullptr;
};

} // namespace mien::gui
