#pragma once
// The Display dock: every switch of the renderer's DisplaySettings, in one place. It mirrors the
// View menu's actions (both edit the same settings through the main window).

#include "model/pose/MorphTargets.h"
#include "model/rig/Face.h"
#include "render/DisplaySettings.h"

#include <QWidget>

class QButtonGroup;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLayout;
class QListWidget;
class QSpinBox;

namespace mien::gui
{

class DisplayPanel : public QWidget
{
  Q_OBJECT

public:
  explicit DisplayPanel(QWidget* parent = nullptr);
  void setDisplay(const render::DisplaySettings& display); // shows without emitting
  // The face's parts (material groups), each a check box; none: the list is hidden.
  void setParts(const std::vector<model::MeshPart>& parts);
  // The face has a base-colour texture: its switch is enabled.
  void setHasTexture(bool hasTexture);
  // The face's imported morph targets: one can be shown over the pose at a weight.
  void setMorphTargets(const std::vector<model::MorphTarget>& targets);

signals:
  void displayEdited(const mien::render::DisplaySettings& display);
  void morphEdited(const mien::model::MorphWeights& weights); // empty: none shown

private:
  // The constructor's steps: each section, then the connections that emit edits.
  QGroupBox* buildModeBox();
  QGroupBox* buildShowBox();
  QGroupBox* buildPartsBox();
  QGroupBox* buildMorphBox();
  QLayout* buildSubdivisionRow();
  void connectEdits();
  void emitEdited(); // displayEdited(read()), unless updating_

  render::DisplaySettings read() const;

  QButtonGroup* modes_ = nullptr;
  QCheckBox* muscles_ = nullptr;
  QCheckBox* normals_ = nullptr;
  QCheckBox* tags_ = nullptr;
  QCheckBox* face_ = nullptr;
  QCheckBox* leftEye_ = nullptr;
  QCheckBox* rightEye_ = nullptr;
  QCheckBox* texture_ = nullptr;
  QSpinBox* subdivision_ = nullptr;
  QSpinBox* normalsEvery_ = nullptr; // 0: automatic
  QGroupBox* partsBox_ = nullptr;
  QListWidget* parts_ = nullptr;
  QGroupBox* morphBox_ = nullptr;
  QComboBox* morph_ = nullptr;
  QDoubleSpinBox* morphWeight_ = nullptr;
  void emitMorph();
  bool updating_ = false;
};

} // namespace mien::gui
