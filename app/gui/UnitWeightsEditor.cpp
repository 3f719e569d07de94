#include "gui/UnitWeightsEditor.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace mien::gui
{

UnitWeightsEditor::UnitWeightsEditor(QWidget* parent)
  : QWidget(parent)
{
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->setSpacing(2);
  auto* top = new QHBoxLayout;
  units_ = new QComboBox;
  units_->setObjectName("weightsUnit");
  units_->setToolTip(tr("The unit whose weighted primitives the table shows"));
  units_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  units_->setMinimumContentsLength(10);
  state_ = new QLabel;
  state_->setObjectName("weightsState");
  state_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  reset_ = new QPushButton(tr("Built-in"));
  reset_->setObjectName("weightsReset");
  reset_->setToolTip(tr("Back to the built-in layer's weights for this unit"));
  top->addWidget(new QLabel(tr("Weights of")));
  top->addWidget(units_, 1);
  top->addWidget(state_, 1);
  top->addWidget(reset_);
  layout->addLayout(top);

  table_ = new QTableWidget(0, 2);
  table_->setObjectName("weightsTable");
  table_->setHorizontalHeaderLabels({tr("Primitive"), tr("Weight at 1")});
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  table_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  table_->verticalHeader()->hide();
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setToolTip(tr("Each primitive's change at the unit's full intensity, in its own unit (double-click a "
                        "weight to change it)"));
  layout->addWidget(table_, 1);

  auto* bottom = new QHBoxLayout;
  addChoice_ = new QComboBox;
  addChoice_->setObjectName("weightsAddChoice");
  addChoice_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  addChoice_->setMinimumContentsLength(10);
  add_ = new QPushButton(tr("Add"));
  add_->setObjectName("weightsAdd");
  add_->setToolTip(tr("Add the chosen primitive to the unit (weight 0.5 of its unit; change it in the table)"));
  remove_ = new QPushButton(tr("Remove"));
  remove_->setObjectName("weightsRemove");
  remove_->setToolTip(tr("Remove the selected primitive from the unit"));
  bottom->addWidget(addChoice_, 1);
  bottom->addWidget(add_);
  bottom->addWidget(remove_);
  layout->addLayout(bottom);

  connect(units_, &QComboBox::currentIndexChanged, this, [this] {
    if (!updating_)
    {
      refreshTable();
    }
  });
  connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (updating_ || item->column() != 1 || layer_ == nullptr)
    {
      return;
    }
    bool ok = false;
    const float weight = item->text().toFloat(&ok);
    const std::string primitive = table_->item(item->row(), 0)->text().toStdString();
    if (!ok)
    {
      refreshTable(); // not a number: the weight it had
      return;
    }
    model::NamedWeights weights = shownWeights();
    weights[primitive] = weight;
    inItemEdit_ = true;
    emit weightsEdited(layer_->name(), shownUnit().toStdString(), weights,
                       tr("Set %1's weight of %2").arg(shownUnit(), QString::fromStdString(primitive)));
    inItemEdit_ = false;
  });
  connect(add_, &QPushButton::clicked, this, [this] {
    if (layer_ == nullptr || shownUnit().isEmpty() || addChoice_->currentIndex() < 0)
    {
      return;
    }
    const std::string primitive = addChoice_->currentText().toStdString();
    model::NamedWeights weights = shownWeights();
    if (weights.count(primitive) != 0)
    {
      return;
    }
    const auto index = primitives_.find(primitive);
    // Half the primitive's usual range: visible, and a start the user then sets.
    weights[primitive] = index ? 0.5f * (primitives_[*index].usualMax - primitives_[*index].usualMin) : 0.5f;
    emit weightsEdited(layer_->name(), shownUnit().toStdString(), weights,
                       tr("Add %1 to %2").arg(QString::fromStdString(primitive), shownUnit()));
  });
  connect(remove_, &QPushButton::clicked, this, [this] {
    const int row = table_->currentRow();
    if (layer_ == nullptr || row < 0)
    {
      return;
    }
    const std::string primitive = table_->item(row, 0)->text().toStdString();
    model::NamedWeights weights = shownWeights();
    weights.erase(primitive);
    emit weightsEdited(layer_->name(), shownUnit().toStdString(), weights,
                       tr("Remove %1 from %2").arg(QString::fromStdString(primitive), shownUnit()));
  });
  connect(reset_, &QPushButton::clicked, this, [this] {
    if (layer_ != nullptr && !shownUnit().isEmpty())
    {
      emit weightsReset(layer_->name(), shownUnit().toStdString());
    }
  });
}

void UnitWeightsEditor::setLayer(const model::Vocabulary* layer, const model::PrimitiveSet& primitives,
                                 const model::VocabularyOverrides& overrides)
{
  const QString keep = shownUnit();
  layer_ = layer;
  primitives_ = primitives;
  overrides_ = overrides;
  updating_ = true;
  units_->clear();
  addChoice_->clear();
  for (int u = 0; layer != nullptr && u < layer->size(); ++u)
  {
    if ((*layer)[u].supported()) // what the rig cannot make has no weights to edit
    {
      units_->addItem(QString::fromStdString((*layer)[u].name));
    }
  }
  for (const model::PrimitiveInfo& info : primitives.all())
  {
    addChoice_->addItem(QString::fromStdString(info.name));
  }
  const int again = units_->findText(keep);
  units_->setCurrentIndex(again >= 0 ? again : 0);
  updating_ = false;
  if (inItemEdit_)
  {
    // The edit came from an item of the table, still being changed: rebuild it once that is over.
    QMetaObject::invokeMethod(
      this, [this] { refreshTable(); }, Qt::QueuedConnection);
  }
  else
  {
    refreshTable();
  }
}

void UnitWeightsEditor::showUnit(const QString& unit)
{
  const int index = units_->findText(unit);
  if (index >= 0)
  {
    units_->setCurrentIndex(index);
  }
}

QString UnitWeightsEditor::shownUnit() const
{
  return units_->currentText();
}

model::NamedWeights UnitWeightsEditor::shownWeights() const
{
  if (layer_ == nullptr)
  {
    return {};
  }
  const auto unit = layer_->find(shownUnit().toStdString());
  return unit ? model::namedWeights((*layer_)[*unit], primitives_) : model::NamedWeights{};
}

void UnitWeightsEditor::refreshTable()
{
  updating_ = true;
  const model::NamedWeights weights = shownWeights();
  const std::string selected = table_->currentRow() >= 0 && table_->item(table_->currentRow(), 0) != nullptr
                                 ? table_->item(table_->currentRow(), 0)->text().toStdString()
                                 : std::string();
  table_->setRowCount(static_cast<int>(weights.size()));
  int row = 0;
  for (const auto& [primitive, weight] : weights)
  {
    auto* name = new QTableWidgetItem(QString::fromStdString(primitive));
    name->setFlags(name->flags() & ~Qt::ItemIsEditable);
    const auto index = primitives_.find(primitive);
    if (index)
    {
      name->setToolTip(QString::fromStdString(primitive + " (" + primitives_[*index].unit + ")"));
    }
    table_->setItem(row, 0, name);
    table_->setItem(row, 1, new QTableWidgetItem(QString::number(weight, 'g', 6)));
    if (primitive == selected)
    {
      table_->setCurrentCell(row, 0);
    }
    ++row;
  }
  const bool own = layer_ != nullptr && overrides_.find(layer_->name(), shownUnit().toStdString()) != nullptr;
  state_->setText(own ? tr("<i>this project's</i>") : tr("built-in"));
  state_->setToolTip(own ? tr("Changed in this project (saved with it)") : tr("As the built-in layer has it"));
  reset_->setEnabled(own);
  const bool any = layer_ != nullptr && units_->count() > 0;
  table_->setEnabled(any);
  add_->setEnabled(any);
  remove_->setEnabled(any);
  updating_ = false;
}

} // namespace mien::gui
