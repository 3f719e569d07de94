#pragma once
// The muscle editor: the rig's muscles in order (name, side, kind, contraction) with a property
// panel for the selected one, the operations on the list (add, duplicate, delete, rename,
// reorder, mirror to the other side, symmetric editing), and the rig's other parts: tag painting
// in the viewport and the pivots of the jaw, eyelids, eyes and neck. Every change is one undo
// step through the session; a handle drag or a spin-box sweep is merged into one.

#include "gui/FaceViewport.h"

#include <Eigen/Core>
#include <QWidget>

#include <array>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QTableWidget;

namespace mien::gui
{

class Session;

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
  QTableWidget* table() const { return table_; }

  // The list operations (also on the editor's toolbar).
  void addMuscle();
  void duplicateMuscle();
  void deleteMuscle();
  void moveMuscle(int by); // -1 up, +1 down
  void renameMuscle(const QString& name);
  void mirrorMuscle();

public slots:
  // From the viewport's gestures.
  void handleDragged(int muscle, bool head, const Eigen::Vector3f& position, int mergeId);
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
  QWidget* makePropertyPanel();
  QWidget* makeTagPanel();
  QWidget* makePivotPanel();
  void refreshList();
  void showProperties();
  void propertyEdited(); // the panel's fields into the selected muscle
  void pivotEdited();
  void showPivots();
  void refreshTagList();

  Session& session_;
  QTableWidget* table_ = nullptr;
  QLineEdit* name_ = nullptr;
  QComboBox* side_ = nullptr;
  std::array<QDoubleSpinBox*, 3> head_{};
  std::array<QDoubleSpinBox*, 3> tail_{};
  QDoubleSpinBox* zone_ = nullptr;
  QDoubleSpinBox* falloffStart_ = nullptr;
  QDoubleSpinBox* falloffEnd_ = nullptr;
  QDoubleSpinBox* scale_ = nullptr;
  QCheckBox* symmetric_ = nullptr;
  QComboBox* tag_ = nullptr;
  QDoubleSpinBox* radius_ = nullptr;
  QDoubleSpinBox* strength_ = nullptr;
  // The pivots' fields, in model::allPivots' order.
  std::array<std::array<QDoubleSpinBox*, 3>, model::allPivots.size()> pivots_{};
  model::PrimitiveValues pose_;
  bool updating_ = false;
  int fieldMergeId_ = 0;
};

} // namespace mien::gui
