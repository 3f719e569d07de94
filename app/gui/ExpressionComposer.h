#pragma once
// The expression composer, in three views (tabs) under one live readout of the units the pose
// holds ("FACS AU6+12 · ARKit ..."):
// - Primitives: one row per primitive, grouped (brow, eyes, cheeks, mouth, jaw, eyelids, gaze,
//   head), left/right pairs side by side with a link toggle, each with a numeric field (values
//   beyond the usual range are kept, never clamped) and a reset button;
// - FACS and ARKit: a slider per unit of the layer (UnitSliders) above the editor of a unit's
//   weighted primitives (UnitWeightsEditor), the project's own layer.
// It shows values it is given and reports edits; the main window decides what an edit means in
// the current mode (the pose in adjust mode, a key at the playhead in animation mode) and makes a
// layer edit an undo step of the session.

#include "model/rig/Primitive.h"
#include "model/vocabulary/Vocabulary.h"
#include "model/vocabulary/VocabularyOverrides.h"

#include <QWidget>

#include <map>
#include <string>
#include <utility>
#include <vector>

class QDoubleSpinBox;
class QLabel;
class QSlider;
class QTabWidget;
class QToolButton;
class QVBoxLayout;

namespace mien::gui
{

using PrimitiveEdit = std::vector<std::pair<std::string, float>>;

class UnitSliders;
class UnitWeightsEditor;

class ExpressionComposer : public QWidget
{
  Q_OBJECT

public:
  explicit ExpressionComposer(QWidget* parent = nullptr);

  // Rebuilds the rows for a rig's primitives.
  void setPrimitives(const model::PrimitiveSet& primitives);
  // The layers the readout and the unit views read through (the session's: the built-in layers
  // with the project's own weights, `overrides`), for the primitives last set.
  void setVocabularies(const model::Vocabularies& layers, const model::VocabularyOverrides& overrides);
  // Shows values (indexed as the PrimitiveSet) without emitting edits.
  void setValues(const model::PrimitiveValues& values);
  void setEditable(bool editable);

  QSlider* slider(const std::string& primitive) const;
  // The live readout of the values shown: which FACS action units and ARKit shapes they hold
  // ("FACS AU6+12 · ARKit mouthSmileLeft+mouthSmileRight"), through the vocabulary layers.
  QString readout() const;
  QDoubleSpinBox* field(const std::string& primitive) const;
  // The views: 0 primitives, 1 FACS, 2 ARKit.
  QTabWidget* views() const { return views_; }
  // A layer's ("facs", "arkit") unit sliders and weights editor; null for another name.
  UnitSliders* unitSliders(const std::string& layer) const;
  UnitWeightsEditor* weightsEditor(const std::string& layer) const;
  // Slider positions per unit of a primitive's usual range.
  static constexpr int sliderSteps = 1000;

signals:
  // New values for one or more primitives (two when a linked pair moves). One slider sweep
  // shares one merge id; 0 for single edits.
  void valuesEdited(const mien::gui::PrimitiveEdit& values, int mergeId);
  // A unit slider's edit: the primitives the unit moves; `action` names the unit for the history.
  void unitValuesEdited(const mien::gui::PrimitiveEdit& values, const QString& action, int mergeId);
  // A layer edit: the unit's new weighted primitives, or back to the built-in ones.
  void unitWeightsEdited(const std::string& layer, const std::string& unit, const mien::model::NamedWeights& weights,
                         const QString& action);
  void unitWeightsReset(const std::string& layer, const std::string& unit);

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
  QWidget* makePrimitivesView();
  QWidget* makeLayerView(UnitSliders*& sliders, UnitWeightsEditor*& weights);

  model::PrimitiveSet primitives_;
  model::Vocabularies layers_; // for the face's primitives (none a layer needs that it lacks)
  QLabel* readout_ = nullptr;
  QTabWidget* views_ = nullptr;
  UnitSliders* facs_ = nullptr;
  UnitSliders* arkit_ = nullptr;
  UnitWeightsEditor* facsWeights_ = nullptr;
  UnitWeightsEditor* arkitWeights_ = nullptr;
  model::PrimitiveValues shown_; // the values last shown
  std::vector<Row> rows_;        // by primitive index
  QVBoxLayout* groups_ = nullptr;
  QWidget* content_ = nullptr;
  bool updating_ = false;
  bool editable_ = true;
  int sweepId_ = 0;
};

} // namespace mien::gui
