#include "gui/UnitSliders.h"

#include "gui/MergeId.h"

#include <QGridLayout>
#include <QLabel>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace mien::gui
{

namespace
{

// "AU12L: lip corner puller, left (zygomaticus major)".
QString unitToolTip(const model::VocabularyUnit& unit)
{
  if (!unit.supported())
  {
    return QObject::tr("%1 is unsupported: %2")
      .arg(QString::fromStdString(unit.name), QString::fromStdString(unit.unsupported));
  }
  QString tip = QString::fromStdString(unit.name);
  if (!unit.label.empty())
  {
    tip += QStringLiteral(": ") + QString::fromStdString(unit.label);
  }
  if (!unit.muscles.empty())
  {
    tip += QStringLiteral(" (") + QString::fromStdString(unit.muscles) + QStringLiteral(")");
  }
  return tip;
}

} // namespace

UnitSliders::UnitSliders(QWidget* parent)
  : QWidget(parent)
{
  grid_ = new QGridLayout(this);
  grid_->setContentsMargins(4, 2, 4, 2);
  grid_->setHorizontalSpacing(6);
  grid_->setVerticalSpacing(1);
  grid_->setColumnStretch(1, 1);
}

void UnitSliders::setLayer(const model::Vocabulary* layer, const model::PrimitiveSet& primitives)
{
  layer_ = layer;
  primitives_ = primitives;
  while (QLayoutItem* item = grid_->takeAt(0))
  {
    delete item->widget();
    delete item;
  }
  rows_.assign(layer != nullptr ? static_cast<size_t>(layer->size()) : 0u, Row{});
  amounts_.assign(rows_.size(), 0.0f); // until setValues measures the pose in this layer
  for (int u = 0; layer != nullptr && u < layer->size(); ++u)
  {
    const model::VocabularyUnit& unit = (*layer)[u];
    Row& row = rows_[static_cast<size_t>(u)];
    row.unit = u;
    // A side's unit is indented under the unit it is one side of; a unit's FACS name beside its code.
    const bool side = !unit.bilateral.empty();
    QString text = QString::fromStdString(unit.name);
    if (!side && !unit.label.empty() && unit.name.rfind("AU", 0) == 0)
    {
      text +=
        QStringLiteral(" <span style='color:gray'>%1</span>").arg(QString::fromStdString(unit.label).toHtmlEscaped());
    }
    auto* name = new QLabel(side ? QStringLiteral("&nbsp;&nbsp;&nbsp;") + text : text);
    name->setTextFormat(Qt::RichText);
    name->setToolTip(unitToolTip(unit));
    name->setMinimumWidth(90);
    name->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred); // long labels are cut, not widening the dock
    row.slider = new QSlider(Qt::Horizontal);
    row.slider->setRange(0, sliderSteps);
    row.slider->setObjectName(QString::fromStdString("unit:" + unit.name));
    row.slider->setToolTip(unitToolTip(unit));
    row.slider->setMinimumWidth(60);
    row.value = new QLabel;
    row.value->setMinimumWidth(34);
    row.value->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    if (!unit.supported())
    {
      // Listed, not faked: the row says why the rig cannot make it.
      name->setEnabled(false);
      row.slider->setEnabled(false);
      row.value->setEnabled(false);
      row.value->setText(tr("n/a"));
      row.value->setToolTip(unitToolTip(unit));
    }
    grid_->addWidget(name, u, 0);
    grid_->addWidget(row.slider, u, 1);
    grid_->addWidget(row.value, u, 2);
    grid_->setColumnMinimumWidth(0, 150);
    connect(row.slider, &QSlider::sliderPressed, this, [this, u] {
      sweepId_ = newMergeId();
      sweepBase_ = shown_;
      sweepFrom_ = amounts_.empty() ? 0.0f : amounts_[static_cast<size_t>(u)];
      emit unitPicked(QString::fromStdString((*layer_)[u].name));
    });
    connect(row.slider, &QSlider::sliderReleased, this, [this] { sweepId_ = 0; });
    connect(row.slider, &QSlider::valueChanged, this, [this, u](int position) { moved(u, position); });
  }
  grid_->setRowStretch(layer != nullptr ? layer->size() : 0, 1);
  setEditable(editable_);
}

void UnitSliders::moved(int unit, int position)
{
  if (updating_ || !editable_ || layer_ == nullptr || shown_.empty())
  {
    return;
  }
  const Row& row = rows_[static_cast<size_t>(unit)];
  const bool dragging = row.slider->isSliderDown();
  // A drag measures from the pose at its press; a single step (a key, a click on the groove) from
  // the pose on screen.
  const model::PrimitiveValues& base = dragging ? sweepBase_ : shown_;
  const float from = dragging ? sweepFrom_ : amounts_[static_cast<size_t>(unit)];
  const float value = static_cast<float>(position) / sliderSteps;
  std::vector<float> change(static_cast<size_t>(layer_->size()), 0.0f);
  change[static_cast<size_t>(unit)] = value - from;
  const model::PrimitiveValues after = layer_->evaluate(change, base);
  PrimitiveEdit edit;
  for (const model::UnitWeight& w : (*layer_)[unit].weights)
  {
    edit.emplace_back(primitives_[w.primitive].name, after[static_cast<size_t>(w.primitive)]);
  }
  if (!edit.empty())
  {
    emit valuesEdited(edit, tr("Set %1").arg(QString::fromStdString((*layer_)[unit].name)), dragging ? sweepId_ : 0);
  }
}

void UnitSliders::showAmount(Row& row, float amount)
{
  const float shownAmount = std::clamp(amount, 0.0f, 1.0f);
  if (!row.slider->isSliderDown())
  {
    row.slider->setValue(static_cast<int>(std::lround(shownAmount * sliderSteps)));
  }
  row.value->setText(QString::number(shownAmount, 'f', 2));
}

void UnitSliders::setValues(const model::PrimitiveValues& values)
{
  if (layer_ == nullptr || values.size() != static_cast<size_t>(primitives_.size()))
  {
    return;
  }
  shown_ = values;
  amounts_ = layer_->decompose(values);
  updating_ = true;
  for (Row& row : rows_)
  {
    if ((*layer_)[row.unit].supported())
    {
      showAmount(row, amounts_[static_cast<size_t>(row.unit)]);
    }
  }
  updating_ = false;
}

void UnitSliders::setEditable(bool editable)
{
  editable_ = editable;
  for (Row& row : rows_)
  {
    row.slider->setEnabled(editable && (*layer_)[row.unit].supported());
  }
}

QSlider* UnitSliders::slider(const std::string& unit) const
{
  if (layer_ == nullptr)
  {
    return nullptr;
  }
  const auto u = layer_->find(unit);
  return u ? rows_[static_cast<size_t>(*u)].slider : nullptr;
}

} // namespace mien::gui
