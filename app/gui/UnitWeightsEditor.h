#pragma once
// Editing a vocabulary layer in the workstation: the weighted primitive set of one unit, as a
// table (primitive, weight at full intensity), with a primitive added or removed and a weight
// changed in place. The weights shown are the unit's resolved ones (an ARKit shape made of FACS
// units shows the primitives they move). An edit is reported, never applied here: the session
// keeps it in the project as an override of the built-in layer (model::VocabularyOverrides), one
// undo step each, and the layers are read again.

#include "model/vocabulary/Vocabulary.h"
#include "model/vocabulary/VocabularyOverrides.h"

#include <QWidget>

#include <string>

class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace mien::gui
{

class UnitWeightsEditor : public QWidget
{
  Q_OBJECT

public:
  explicit UnitWeightsEditor(QWidget* parent = nullptr);

  // The layer and the project's overrides of it (to say which units are the project's own).
  void setLayer(const model::Vocabulary* layer, const model::PrimitiveSet& primitives,
                const model::VocabularyOverrides& overrides);
  // Shows `unit`'s weights (a supported unit of the layer; anything else is ignored).
  void showUnit(const QString& unit);
  QString shownUnit() const;

  QTableWidget* table() const { return table_; }
  QComboBox* unitChooser() const { return units_; }
  QComboBox* primitiveChooser() const { return addChoice_; }
  QPushButton* addButton() const { return add_; }
  QPushButton* removeButton() const { return remove_; }
  QPushButton* resetButton() const { return reset_; }

signals:
  void weightsEdited(const std::string& layer, const std::string& unit, const mien::model::NamedWeights& weights,
                     const QString& action);
  void weightsReset(const std::string& layer, const std::string& unit);

private:
  void refreshTable();
  model::NamedWeights shownWeights() const;

  const model::Vocabulary* layer_ = nullptr;
  model::PrimitiveSet primitives_;
  model::VocabularyOverrides overrides_;
  QComboBox* units_ = nullptr;
  QLabel* state_ = nullptr;
  QTableWidget* table_ = nullptr;
  QComboBox* addChoice_ = nullptr;
  QPushButton* add_ = nullptr;
  QPushButton* remove_ = nullptr;
  QPushButton* reset_ = nullptr;
  bool updating_ = false;
  bool inItemEdit_ = false; // reporting an edit of a table item
};

} // namespace mien::gui
