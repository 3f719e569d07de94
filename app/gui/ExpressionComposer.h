#pragma once
// The expression composer's sliders: one row per primitive, grouped (brow, eyes, cheeks, mouth,
// jaw, eyelids, gaze, head), left/right pairs side by side with a link toggle, each with a
// numeric field (values beyond the usual range are kept, never clamped) and a reset button.
// It shows values it is given and reports edits; the main window decides what an edit means in
// the current mode (the pose in adjust mode, a key at the playhead in animation mode).

#include "model/rig/Primitive.h"
#include "model/vocabulary/Vocabulary.h"

#include <QWidget>

#include <map>
#include <string>
#include <utility>
#include <vector>

class QDoubleSpinBox;
class QLabel;
class QSlider;
class QToolButton;
class QVBoxLayout;

namespace mien::gui
{

using PrimitiveEdit = std::vector<std::pair<std::string, float>>;

class ExpressionComposer : public QWidget
{
  Q_OBJECT

public:
  explicit ExpressionComposer(QWidget* parent = nullptr);

  // Rebuilds the rows for a rig's primitives.
  void setPrimitives(const model::PrimitiveSet& primitives);
  // Shows values (indexed as the PrimitiveSet) without emitting edits.
  void setValues(const model::PrimitiveValues& values);
  void setEditable(bool editable);

  QSlider* slider(const std::string& primitive) const;
  // The live readout of the values shown: which FACS action units and ARKit shapes they hold
  // ("FACS AU6+12 · ARKit mouthSmileLeft+mouthSmileRight"), through the vocabulary layers.
  QString readout() const;
  QDoubleSpinBox* field(const std::string& primitive) const;
  // Slider positions per unit of a primitive's usual range.
  static constexpr int sliderSteps = 1000;

signals:
  // New values for one or more primitives (two when a linked pair moves). One slider sweep
  // shares one merge id; 0 for single edits.
  void valuesEdited(const mien::gui::PrimitiveEdit& values, int mergeId);

private:
  struct Row
  {
    int index = -1;
    QSlider* slider = nullptr;
    QDoubleSpinBox* field = nullptr;
    int partner = -1;            // the row of the mirror primitive, or -1
    QToolButton* link = nullptr; // shared by a pair
  };
  QWidget* makeControl(int index, QToolButton* link);
  void edited(int index, float value, int mergeId);
  float valueOf(const Row& row, int sliderPosition) const;
  int positionOf(const Row& row, float value) const;

  void showReadout(const model::PrimitiveValues& values);

  model::PrimitiveSet primitives_;
  model::Vocabularies layers_; // for the face's primitives (none a layer needs that it lacks)
  QLabel* readout_ = nullptr;
  std::vector<Row> rows_; // by primitive index
  QVBoxLayout* groups_ = nullptr;
  QWidget* content_ = nullptr;
  bool updating_ = false;
  bool editable_ = true;
  int sweepId_ = 0;
};

} // namespace mien::gui
