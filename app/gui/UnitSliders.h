#pragma once
// The composer's view of one vocabulary layer (FACS action units or ARKit's shapes): a slider per
// unit, 0 to 1, showing how much of it the pose holds (Vocabulary::decompose, the readout's own
// amounts), and what the rig cannot make listed greyed out with its reason as the tooltip.
//
// Moving a slider from value v0 to v sets the primitives the unit moves to the pose at the press
// plus (v - v0) × weight, clamped, through Vocabulary::evaluate (the model's evaluation, so a unit
// moves the face here exactly as a take or an export moves it): on a pose at rest that is rest +
// v × weight. One drag is one undo step (one merge id).

#include "gui/ExpressionComposer.h"

#include <QWidget>

#include <string>
#include <vector>

class QGridLayout;
class QLabel;
class QSlider;

namespace mien::gui
{

class UnitSliders : public QWidget
{
  Q_OBJECT

public:
  explicit UnitSliders(QWidget* parent = nullptr);

  // Rebuilds the rows for `layer` (null: none) read against `primitives`.
  void setLayer(const model::Vocabulary* layer, const model::PrimitiveSet& primitives);
  // Shows how much of each unit `values` holds, without emitting edits.
  void setValues(const model::PrimitiveValues& values);
  void setEditable(bool editable);

  QSlider* slider(const std::string& unit) const;
  static constexpr int sliderSteps = 1000;

signals:
  // New values for the primitives the unit moves; `action` names it for the undo history.
  void valuesEdited(const mien::gui::PrimitiveEdit& values, const QString& action, int mergeId);
  // A unit's slider was pressed: the weights editor shows that unit.
  void unitPicked(const QString& unit);

private:
  struct Row
  {
    int unit = -1;
    QSlider* slider = nullptr;
    QLabel* value = nullptr;
  };
  void moved(int unit, int position);
  void showAmount(Row& row, float amount);

  const model::Vocabulary* layer_ = nullptr;
  model::PrimitiveSet primitives_;
  model::PrimitiveValues shown_;     // the pose on screen
  std::vector<float> amounts_;       // per unit, of shown_
  model::PrimitiveValues sweepBase_; // the pose when the slider was pressed
  float sweepFrom_ = 0;              // the unit's amount then
  int sweepId_ = 0;
  std::vector<Row> rows_; // by unit
  QGridLayout* grid_ = nullptr;
  bool updating_ = false;
  bool editable_ = true;
};

} // namespace mien::gui
