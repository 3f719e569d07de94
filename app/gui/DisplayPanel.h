#pragma once
// The Display dock: every switch of the renderer's DisplaySettings, in one place. It mirrors the
// View menu's actions (both edit the same settings through the main window).

#include "DisplaySettings.h"
#include "Face.h"

#include <QWidget>

class QButtonGroup;
class QCheckBox;
class QGroupBox;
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
  void setParts(const std::vector<MeshPart>& parts);
  // The face has a base-colour texture: its switch is enabled.
  void setHasTexture(bool hasTexture);

signals:
  void displayEdited(const mien::render::DisplaySettings& display);

private:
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
  QGroupBox* partsBox_ = nullptr;
  QListWidget* parts_ = nullptr;
  bool updating_ = false;
};

} // namespace mien::gui
