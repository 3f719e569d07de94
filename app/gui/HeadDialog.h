#pragma once
// File ▸ New head…: the default head's named parameters (model::headParameterTable), one field
// each with its range and what it does, and Defaults. The new document is generated from them.

#include "model/generator/HeadGenerator.h"

#include <QDialog>

#include <vector>

class QDoubleSpinBox;

namespace mien::gui
{

class HeadDialog : public QDialog
{
  Q_OBJECT
public:
  explicit HeadDialog(const model::HeadParameters& start, QWidget* parent = nullptr);
  // The parameters as the fields hold them (the triangle count is the start's).
  model::HeadParameters parameters() const;
  // The field of a parameter by its table name (for tests); nullptr if there is none.
  QDoubleSpinBox* field(const QString& name) const;

private:
  model::HeadParameters start_;
  std::vector<QDoubleSpinBox*> fields_; // in the table's order
};

} // namespace mien::gui
