#pragma once
// The muscle editor's list: the rig's muscles in order (name, side, kind, contraction), the
// operations on it (add a muscle of any kind, duplicate, delete, rename, reorder, mirror to the
// other side), the property page of the selected muscle (MusclePropertyPage) and the viewport's
// drags of a muscle's handles (a linear muscle's head or tail, a sphincter's or sheet's shape).
// Every change is one undo step through the session; a handle drag or a spin-box sweep is
// merged into one.

#include "model/rig/MuscleShapes.h"
#include "model/rig/Primitive.h"

#include <Eigen/Core>
#include <QWidget>

#include <array>
#include <functional>

class QTableWidget;
class QToolBar;

namespace mien::gui
{

class MusclePropertyPage;
class Session;

class MuscleListPanel : public QWidget
{
  Q_OBJECT

public:
  // `symmetric` says whether edits move the partner muscle too (the editor's switch).
  MuscleListPanel(Session& session, std::function<bool()> symmetric, QWidget* parent = nullptr);

  QTableWidget* table() const { return table_; }
  // The selected muscle's fields. Made with the panel; the editor shows it on a page of its own.
  QWidget* propertyPage() const;

  int selectedMuscle() const;
  void selectMuscle(int index);

  // A new muscle of `kind` at the front of the face, selected: a starting point to drag from.
  void addMuscle(model::MuscleKind kind = model::MuscleKind::Linear);
  void duplicateMuscle();
  void deleteMuscle();
  void moveMuscle(int by); // -1 up, +1 down
  void renameMuscle(const QString& name);
  void mirrorMuscle();

  void handleDragged(int muscle, bool head, const Eigen::Vector3f& position, int mergeId);
  // A sphincter's or sheet's handle dragged (model::withHandleMoved).
  void shapeHandleDragged(int muscle, model::MuscleHandle handle, const Eigen::Vector3f& position, int mergeId);
  // The rig's muscles into the rows (reusing the rows' items) and the property page.
  void refreshList();
  // The contraction column, for the pose on screen.
  void setPose(const model::PrimitiveValues& values);
  // A new document: its working pose and its muscles into the rows.
  void documentReplaced();
  // The selected muscle's fields again (its action units after a layer edit).
  void refreshProperties() { showProperties(); }

signals:
  void selectedMuscleChanged(int muscle);
  void message(const QString& text, bool warning);

private:
  QToolBar* makeToolBar();
  QTableWidget* makeTable();
  void renameFromDialog();
  void showProperties();
  void propertyEdited(const model::Muscle& muscle); // the page's change, into the selected muscle
  void setMuscle(int index, const model::Muscle& muscle, const QString& what, int mergeId);

  Session& session_;
  std::function<bool()> symmetric_;
  QTableWidget* table_ = nullptr;
  MusclePropertyPage* properties_ = nullptr;
  model::PrimitiveValues pose_;
  bool updating_ = false;
  int fieldMergeId_ = 0;
};

} // namespace mien::gui
