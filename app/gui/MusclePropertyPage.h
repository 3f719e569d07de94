#pragma once
// The selected muscle's fields, for each of the three kinds: name, side, scale and (read-only) the
// FACS action units that use its contraction for all; the
// linear muscle's head, tail, zone and fall-off; the sphincter's centre, axis, normal, semi-axes,
// depth and profile; the sheet's origin, fibre direction, normal, width, length, depth and
// fall-offs. A change of a field reports the shown muscle with that one field changed (the others
// keep their exact values, not the spin boxes' rounding of them); the list panel checks it and
// makes it an undo step.

#include "model/rig/Muscle.h"
#include "model/vocabulary/Vocabulary.h"

#include <QWidget>

#include <array>
#include <functional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QStackedWidget;

namespace mien::gui
{

class MusclePropertyPage : public QWidget
{
  Q_OBJECT

public:
  explicit MusclePropertyPage(QWidget* parent = nullptr);

  // Shows `muscle`'s fields (none and disabled for null).
  void showMuscle(const model::Muscle* muscle);
  // The read-only line of the action units whose weights move `primitive` (the shown muscle's
  // contraction) in `facs`, e.g. "AU12 (lip corner puller)"; a side's unit only when the unit it
  // is one side of does not use the muscle too.
  void showActionUnits(const model::Vocabulary* facs, int primitive);
  QString actionUnits() const;

signals:
  void edited(const model::Muscle& muscle);
  void renameRequested(const QString& name);

private:
  using Field = std::function<void(model::Muscle&, double)>;
  using VectorField = std::function<Eigen::Vector3f&(model::Muscle&)>;
  QDoubleSpinBox* number(Field apply, double step = 0.005, double minimum = -1e4);
  QWidget* vector(const char* name, VectorField field);
  QWidget* linearPage();
  QWidget* sphincterPage();
  QWidget* sheetPage();
  void editShown(const std::function<void(model::Muscle&)>& change);

  model::Muscle shown_;
  bool updating_ = false;
  QLineEdit* name_ = nullptr;
  QComboBox* side_ = nullptr;
  QLabel* kind_ = nullptr;
  QLabel* actionUnits_ = nullptr;
  QDoubleSpinBox* scale_ = nullptr;
  QStackedWidget* pages_ = nullptr;
  QComboBox* profile_ = nullptr;
  // What each field shows, refreshed by showMuscle.
  std::vector<std::function<void(const model::Muscle&)>> showers_;
};

} // namespace mien::gui
