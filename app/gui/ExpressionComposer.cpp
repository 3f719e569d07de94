#include "gui/ExpressionComposer.h"

#include "gui/MergeId.h"
#include "gui/UnitSliders.h"
#include "gui/UnitWeightsEditor.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace mien::gui
{

namespace
{

// "Left_Zygomatic_Major" -> "Zygomatic Major"; "left_eye_x" -> "eye x".
QString rowLabel(const model::PrimitiveInfo& info, bool paired)
{
  std::string name = info.name;
  if (paired)
  {
    for (const char* prefix : {"Left_", "left_", "Left ", "left ", "L_", "l_"})
    {
      if (name.rfind(prefix, 0) == 0)
      {
        name = name.substr(std::string(prefix).size());
        break;
      }
    }
  }
  std::replace(name.begin(), name.end(), '_', ' ');
  return QString::fromStdString(name);
}

const std::vector<std::string> groupOrder{"brow", "eyes", "cheeks", "mouth", "jaw", "eyelids", "gaze", "head"};

} // namespace

ExpressionComposer::ExpressionComposer(QWidget* parent)
  : QWidget(parent)
{
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  auto* top = new QHBoxLayout;
  auto* resetAll = new QPushButton(tr("Reset all"));
  resetAll->setToolTip(tr("Every primitive back to its default"));
  connect(resetAll, &QPushButton::clicked, this, [this] {
    PrimitiveEdit edit;
    for (const model::PrimitiveInfo& info : primitives_.all())
    {
      edit.emplace_back(info.name, info.defaultValue);
    }
    if (!edit.empty() && editable_)
    {
      emit valuesEdited(edit, 0);
    }
  });
  top->addWidget(new QLabel(tr("Left | Right, linked pairs move together")));
  top->addStretch();
  top->addWidget(resetAll);
  layout->addLayout(top);
  readout_ = new QLabel;
  readout_->setObjectName("composerReadout");
  readout_->setToolTip(tr("The FACS action units and ARKit shapes the pose holds (docs/vocabularies.md)"));
  readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  readout_->setWordWrap(true);
  readout_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred); // never wider than the dock
  layout->addWidget(readout_);
  views_ = new QTabWidget;
  views_->setObjectName("composerViews");
  views_->setDocumentMode(true);
  views_->addTab(makePrimitivesView(), tr("Primitives"));
  views_->addTab(makeLayerView(facs_, facsWeights_), tr("FACS"));
  views_->setTabToolTip(1, tr("A slider per action unit, and the unit's weighted primitives (this project's FACS "
                              "layer)"));
  views_->addTab(makeLayerView(arkit_, arkitWeights_), tr("ARKit"));
  views_->setTabToolTip(2, tr("A slider per ARKit shape (those the rig cannot make greyed out), and the shape's "
                              "weighted primitives (this project's ARKit layer)"));
  layout->addWidget(views_, 1);
}

QWidget* ExpressionComposer::makePrimitivesView()
{
  auto* scroll = new QScrollArea;
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  content_ = new QWidget;
  groups_ = new QVBoxLayout(content_);
  groups_->setContentsMargins(0, 0, 0, 0);
  scroll->setWidget(content_);
  return scroll;
}

QWidget* ExpressionComposer::makeLayerView(UnitSliders*& sliders, UnitWeightsEditor*& weights)
{
  auto* splitter = new QSplitter(Qt::Vertical);
  auto* scroll = new QScrollArea;
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  sliders = new UnitSliders;
  scroll->setWidget(sliders);
  weights = new UnitWeightsEditor;
  splitter->addWidget(scroll);
  splitter->addWidget(weights);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 1);
  // The sliders first: the table of one unit's few weights needs little room until dragged larger.
  weights->table()->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Ignored);
  weights->table()->setMinimumHeight(56);
  splitter->setSizes({400, 150});
  UnitWeightsEditor* editor = weights;
  connect(sliders, &UnitSliders::valuesEdited, this,
          [this](const PrimitiveEdit& values, const QString& action, int id) {
            if (editable_)
            {
              emit unitValuesEdited(values, action, id);
            }
          });
  connect(sliders, &UnitSliders::unitPicked, editor, &UnitWeightsEditor::showUnit);
  connect(editor, &UnitWeightsEditor::weightsEdited, this, &ExpressionComposer::unitWeightsEdited);
  connect(editor, &UnitWeightsEditor::weightsReset, this, &ExpressionComposer::unitWeightsReset);
  return splitter;
}

void ExpressionComposer::setVocabularies(const model::Vocabularies& layers, const model::VocabularyOverrides& overrides)
{
  layers_ = layers;
  facs_->setLayer(layers_.find("facs"), primitives_);
  arkit_->setLayer(layers_.find("arkit"), primitives_);
  facsWeights_->setLayer(layers_.find("facs"), primitives_, overrides);
  arkitWeights_->setLayer(layers_.find("arkit"), primitives_, overrides);
  if (!shown_.empty())
  {
    setValues(shown_);
  }
}

UnitSliders* ExpressionComposer::unitSliders(const std::string& layer) const
{
  return layer == "facs" ? facs_ : layer == "arkit" ? arkit_ : nullptr;
}

UnitWeightsEditor* ExpressionComposer::weightsEditor(const std::string& layer) const
{
  return layer == "facs" ? facsWeights_ : layer == "arkit" ? arkitWeights_ : nullptr;
}

float ExpressionComposer::valueOf(const Row& row, int position) const
{
  const model::PrimitiveInfo& info = primitives_[row.index];
  return info.usualMin + (info.usualMax - info.usualMin) * static_cast<float>(position) / sliderSteps;
}

int ExpressionComposer::positionOf(const Row& row, float value) const
{
  const model::PrimitiveInfo& info = primitives_[row.index];
  const float span = info.usualMax - info.usualMin;
  if (span <= 0)
  {
    return 0;
  }
  return static_cast<int>(std::lround(std::clamp((value - info.usualMin) / span, 0.0f, 1.0f) * sliderSteps));
}

QWidget* ExpressionComposer::makeControl(int index, QToolButton* link)
{
  const model::PrimitiveInfo& info = primitives_[index];
  Row& row = rows_[static_cast<size_t>(index)];
  row.index = index;
  row.link = link;
  auto* box = new QWidget;
  auto* h = new QHBoxLayout(box);
  h->setContentsMargins(0, 0, 0, 0);
  h->setSpacing(2);
  row.slider = new QSlider(Qt::Horizontal);
  row.slider->setRange(0, sliderSteps);
  row.slider->setObjectName(QString::fromStdString("slider:" + info.name));
  row.slider->setToolTip(QString::fromStdString(info.name + " (" + info.unit + ")"));
  row.slider->setMinimumWidth(50);
  row.field = new QDoubleSpinBox;
  row.field->setObjectName(QString::fromStdString("field:" + info.name));
  row.field->setDecimals(info.unit == "degrees" ? 1 : 3);
  row.field->setSingleStep(info.unit == "degrees" ? 1.0 : 0.05);
  row.field->setRange(-1e4, 1e4); // never clamped to the usual range
  row.field->setKeyboardTracking(false);
  row.field->setMaximumWidth(64);
  auto* reset = new QToolButton;
  reset->setText(QStringLiteral("↺"));
  reset->setToolTip(tr("Reset %1").arg(QString::fromStdString(info.name)));
  reset->setAutoRaise(true);
  h->addWidget(row.slider, 1);
  h->addWidget(row.field);
  h->addWidget(reset);

  connect(row.slider, &QSlider::sliderPressed, this, [this] { sweepId_ = newMergeId(); });
  connect(row.slider, &QSlider::sliderReleased, this, [this] { sweepId_ = 0; });
  connect(row.slider, &QSlider::valueChanged, this, [this, index](int position) {
    if (!updating_)
    {
      edited(index, valueOf(rows_[static_cast<size_t>(index)], position),
             rows_[static_cast<size_t>(index)].slider->isSliderDown() ? sweepId_ : 0);
    }
  });
  connect(row.field, &QDoubleSpinBox::valueChanged, this, [this, index](double value) {
    if (!updating_)
    {
      edited(index, static_cast<float>(value), 0);
    }
  });
  connect(reset, &QToolButton::clicked, this, [this, index] { edited(index, primitives_[index].defaultValue, 0); });
  return box;
}

void ExpressionComposer::setPrimitives(const model::PrimitiveSet& primitives)
{
  primitives_ = primitives;
  // The layers were read against the old primitives: none until setVocabularies gives new ones.
  layers_ = {};
  shown_.clear();
  facs_->setLayer(nullptr, primitives_);
  arkit_->setLayer(nullptr, primitives_);
  facsWeights_->setLayer(nullptr, primitives_, {});
  arkitWeights_->setLayer(nullptr, primitives_, {});
  readout_->clear();
  rows_.assign(static_cast<size_t>(primitives.size()), Row{});
  while (QLayoutItem* item = groups_->takeAt(0))
  {
    delete item->widget();
    delete item;
  }
  // Groups in the usual order, then any other group names the rig uses.
  std::vector<std::string> order = groupOrder;
  for (const model::PrimitiveInfo& info : primitives.all())
  {
    if (std::find(order.begin(), order.end(), info.group) == order.end())
    {
      order.push_back(info.group);
    }
  }
  for (const std::string& group : order)
  {
    QGroupBox* box = nullptr;
    QGridLayout* grid = nullptr;
    int line = 0;
    for (int i = 0; i < primitives.size(); ++i)
    {
      const model::PrimitiveInfo& info = primitives[i];
      if (info.group != group || rows_[static_cast<size_t>(i)].index >= 0)
      {
        continue;
      }
      if (box == nullptr)
      {
        QString title = QString::fromStdString(group);
        title[0] = title[0].toUpper();
        box = new QGroupBox(title);
        grid = new QGridLayout(box);
        grid->setContentsMargins(6, 4, 6, 4);
        grid->setHorizontalSpacing(4);
        grid->setVerticalSpacing(2);
        grid->setColumnStretch(1, 1);
        grid->setColumnStretch(3, 1);
      }
      const auto mirror = primitives.find(info.mirror);
      const bool paired = mirror && *mirror != i && rows_[static_cast<size_t>(*mirror)].index < 0;
      auto* label = new QLabel(rowLabel(info, paired));
      label->setMinimumWidth(60);
      label->setToolTip(QString::fromStdString(info.name));
      grid->addWidget(label, line, 0);
      if (paired)
      {
        auto* link = new QToolButton;
        link->setCheckable(true);
        link->setChecked(true);
        link->setText(QStringLiteral("⇔"));
        link->setToolTip(tr("Link: move left and right together"));
        link->setAutoRaise(true);
        link->setObjectName(QString::fromStdString("link:" + info.name));
        grid->addWidget(makeControl(i, link), line, 1);
        grid->addWidget(link, line, 2);
        grid->addWidget(makeControl(*mirror, link), line, 3);
        rows_[static_cast<size_t>(i)].partner = *mirror;
        rows_[static_cast<size_t>(*mirror)].partner = i;
      }
      else
      {
        grid->addWidget(makeControl(i, nullptr), line, 1, 1, 3);
      }
      ++line;
    }
    if (box != nullptr)
    {
      groups_->addWidget(box);
    }
  }
  groups_->addStretch();
  setValues(primitives.defaults());
  setEditable(editable_);
}

QString ExpressionComposer::readout() const
{
  return readout_->text().remove(QChar(0x200b));
}

void ExpressionComposer::showReadout(const model::PrimitiveValues& values)
{
  QStringList parts;
  for (const char* name : {"facs", "arkit"})
  {
    if (const model::Vocabulary* layer = layers_.find(name))
    {
      parts << QStringLiteral("%1 %2").arg(name == std::string("facs") ? "FACS" : "ARKit",
                                           QString::fromStdString(layer->describe(layer->readout(values))));
    }
  }
  // A zero-width space after each "+": a long readout wraps instead of widening the dock.
  readout_->setText(parts.join(QStringLiteral(" · ")).replace(QStringLiteral("+"), QStringLiteral("+\u200b")));
}

void ExpressionComposer::setValues(const model::PrimitiveValues& values)
{
  if (values.size() == static_cast<size_t>(primitives_.size()))
  {
    shown_ = values;
    showReadout(values);
    facs_->setValues(values);
    arkit_->setValues(values);
  }
  updating_ = true;
  for (Row& row : rows_)
  {
    if (row.index < 0 || row.index >= static_cast<int>(values.size()))
    {
      continue;
    }
    const float value = values[static_cast<size_t>(row.index)];
    if (!row.slider->isSliderDown())
    {
      row.slider->setValue(positionOf(row, value));
    }
    if (!row.field->hasFocus() || std::fabs(row.field->value() - value) > 1e-6)
    {
      row.field->setValue(value);
    }
  }
  updating_ = false;
}

void ExpressionComposer::setEditable(bool editable)
{
  editable_ = editable;
  facs_->setEditable(editable);
  arkit_->setEditable(editable);
  for (Row& row : rows_)
  {
    if (row.slider != nullptr)
    {
      row.slider->setEnabled(editable);
      row.field->setEnabled(editable);
    }
  }
}

void ExpressionComposer::edited(int index, float value, int mergeId)
{
  if (!editable_)
  {
    return;
  }
  PrimitiveEdit edit{{primitives_[index].name, value}};
  const Row& row = rows_[static_cast<size_t>(index)];
  if (row.partner >= 0 && row.link != nullptr && row.link->isChecked())
  {
    const model::PrimitiveInfo& info = primitives_[index];
    edit.emplace_back(primitives_[row.partner].name, info.mirrorSign * value);
  }
  emit valuesEdited(edit, mergeId);
}

QSlider* ExpressionComposer::slider(const std::string& primitive) const
{
  const auto i = primitives_.find(primitive);
  return i ? rows_[static_cast<size_t>(*i)].slider : nullptr;
}

QDoubleSpinBox* ExpressionComposer::field(const std::string& primitive) const
{
  const auto i = primitives_.find(primitive);
  return i ? rows_[static_cast<size_t>(*i)].field : nullptr;
}

} // namespace mien::gui
