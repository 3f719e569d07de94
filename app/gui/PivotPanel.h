#pragma once
// The muscle editor's pivot page: the jaw hinge and axis, the eyelids, the eye centres and the
// neck as fields, the neck's fade (where the head's turn fades out down the neck: on or off, its
// top and bottom heights), and the viewport's drags of a pivot. Symmetric editing keeps a left
// pivot and its right partner mirrored across x = 0.

#include "model/rig/Rig.h"

#include <Eigen/Core>
#include <QWidget>

#include <array>
#include <functional>

class QCheckBox;
class QDoubleSpinBox;

namespace mien::gui
{

class Session;

class PivotPanel : public QWidget
{
  Q_OBJECT

public:
  // `symmetric` says whether edits move the partner too (the editor's switch).
  PivotPanel(Session& session, std::function<bool()> symmetric, QWidget* parent = nullptr);

  // The rig's pivots into the fields.
  void showPivots();
  void pivotDragged(model::Pivot pivot, const Eigen::Vector3f& position, int mergeId);

private:
  void pivotEdited(); // the fields into the rig
  void fadeEdited();  // the neck fade's fields into the rig (top kept above bottom)

  Session& session_;
  std::function<bool()> symmetric_;
  // The pivots' fields, in model::allPivots' order.
  std::array<std::array<QDoubleSpinBox*, 3>, model::allPivots.size()> pivots_{};
  QCheckBox* fade_ = nullptr;
  QDoubleSpinBox* fadeTop_ = nullptr;
  QDoubleSpinBox* fadeBottom_ = nullptr;
  bool updating_ = false;
};

} // namespace mien::gui
