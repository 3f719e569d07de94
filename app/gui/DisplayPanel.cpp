#include "gui/DisplayPanel.h"

#include "render/NormalSample.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QListWidget>
#include <QRadioButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace mien::gui
{

DisplayPanel::DisplayPanel(QWidget* parent)
  : QWidget(parent)
{
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(buildModeBox());
  layout->addWidget(buildShowBox());
  layout->addWidget(buildPartsBox());
  layout->addWidget(buildMorphBox());
  layout->addLayout(buildSubdivisionRow());
  layout->addStretch();
  connectEdits();
  setDisplay({});
}

QGroupBox* DisplayPanel::buildModeBox()
{
  auto* modeBox = new QGroupBox(tr("Surface"));
  auto* modeLayout = new QVBoxLayout(modeBox);
  modes_ = new QButtonGroup(this);
  const std::pair<render::DisplayMode, QString> modes[] = {
    {render::DisplayMode::Smooth, tr("Smooth shading")},
    {render::DisplayMode::Flat, tr("Flat triangles")},
    {render::DisplayMode::Wireframe, tr("Wireframe (edges)")},
    {render::DisplayMode::WireframeXray, tr("Wireframe, see-through")},
    {render::DisplayMode::Points, tr("Vertices (points)")},
    {render::DisplayMode::Comic, tr("Comic (cel shading)")}};
  for (const auto& [mode, label] : modes)
  {
    auto* b = new QRadioButton(label);
    b->setObjectName(QString("displayMode:%1").arg(render::displayModeName(mode)));
    if (mode == render::DisplayMode::WireframeXray)
    {
      b->setToolTip(tr("Every edge, front and back, faint and unlit: the mesh's density reads as brightness"));
    }
    modes_->addButton(b, static_cast<int>(mode));
    modeLayout->addWidget(b);
  }
  return modeBox;
}

QGroupBox* DisplayPanel::buildShowBox()
{
  auto* showBox = new QGroupBox(tr("Show"));
  auto* showLayout = new QVBoxLayout(showBox);
  muscles_ = new QCheckBox(tr("Muscle vectors"));
  normals_ = new QCheckBox(tr("Normals"));
  tags_ = new QCheckBox(tr("Tag points"));
  face_ = new QCheckBox(tr("Face"));
  leftEye_ = new QCheckBox(tr("Left eye"));
  rightEye_ = new QCheckBox(tr("Right eye"));
  texture_ = new QCheckBox(tr("Texture"));
  texture_->setToolTip(tr("The face's base-colour image on its UVs (off: its colours)"));
  texture_->setEnabled(false);
  for (QCheckBox* c : {muscles_, normals_, tags_, face_, leftEye_, rightEye_, texture_})
  {
    showLayout->addWidget(c);
    connect(c, &QCheckBox::toggled, this, [this] { emitEdited(); });
  }
  return showBox;
}

QGroupBox* DisplayPanel::buildPartsBox()
{
  partsBox_ = new QGroupBox(tr("Parts"));
  partsBox_->setToolTip(tr("The mesh's material groups: untick to hide one"));
  auto* partsLayout = new QVBoxLayout(partsBox_);
  parts_ = new QListWidget;
  parts_->setObjectName("displayParts");
  partsLayout->addWidget(parts_);
  partsBox_->setVisible(false);
  return partsBox_;
}

QGroupBox* DisplayPanel::buildMorphBox()
{
  morphBox_ = new QGroupBox(tr("Morph target"));
  morphBox_->setToolTip(tr("An imported shape key shown over the pose, to compare it with the muscles' expressions"));
  auto* morphLayout = new QFormLayout(morphBox_);
  morph_ = new QComboBox;
  morph_->setObjectName("morphTarget");
  morphWeight_ = new QDoubleSpinBox;
  morphWeight_->setObjectName("morphWeight");
  morphWeight_->setRange(-2.0, 2.0);
  morphWeight_->setSingleStep(0.1);
  morphWeight_->setValue(1.0);
  morphLayout->addRow(tr("Target"), morph_);
  morphLayout->addRow(tr("Weight"), morphWeight_);
  morphBox_->setVisible(false);
  return morphBox_;
}

QLayout* DisplayPanel::buildSubdivisionRow()
{
  auto* form = new QFormLayout;
  subdivision_ = new QSpinBox;
  subdivision_->setRange(0, 2);
  subdivision_->setToolTip(tr("Smooth display: Loop subdivision levels of the posed mesh"));
  form->addRow(tr("Subdivision"), subdivision_);
  normalsEvery_ = new QSpinBox;
  normalsEvery_->setObjectName("normalsEvery");
  normalsEvery_->setRange(0, 1000);
  normalsEvery_->setSpecialValueText(tr("auto"));
  normalsEvery_->setPrefix(tr("1 in "));
  normalsEvery_->setToolTip(tr("Normals: draw one vertex normal in N, spread evenly over the skin (auto: about %1)")
                              .arg(render::autoNormalCount));
  form->addRow(tr("Normals"), normalsEvery_);
  return form;
}

void DisplayPanel::connectEdits()
{
  connect(morph_, &QComboBox::currentIndexChanged, this, [this] { emitMorph(); });
  connect(morphWeight_, &QDoubleSpinBox::valueChanged, this, [this] { emitMorph(); });
  connect(parts_, &QListWidget::itemChanged, this, [this] { emitEdited(); });
  connect(modes_, &QButtonGroup::idToggled, this, [this](int, bool on) {
    if (on)
    {
      emitEdited();
    }
  });
  connect(subdivision_, &QSpinBox::valueChanged, this, [this] { emitEdited(); });
  connect(normalsEvery_, &QSpinBox::valueChanged, this, [this] { emitEdited(); });
}

void DisplayPanel::emitEdited()
{
  if (!updating_)
  {
    emit displayEdited(read());
  }
}

void DisplayPanel::setDisplay(const render::DisplaySettings& d)
{
  updating_ = true;
  if (QAbstractButton* b = modes_->button(static_cast<int>(d.mode)))
  {
    b->setChecked(true);
  }
  muscles_->setChecked(d.showMuscles);
  normals_->setChecked(d.showNormals);
  tags_->setChecked(d.showTags);
  face_->setChecked(d.showFace);
  leftEye_->setChecked(d.showLeftEye);
  rightEye_->setChecked(d.showRightEye);
  subdivision_->setValue(d.subdivision);
  normalsEvery_->setValue(d.normalsEvery);
  texture_->setChecked(d.showTexture);
  for (int i = 0; i < parts_->count(); ++i)
  {
    QListWidgetItem* item = parts_->item(i);
    const bool hidden =
      std::find(d.hiddenParts.begin(), d.hiddenParts.end(), item->text().toStdString()) != d.hiddenParts.end();
    item->setCheckState(hidden ? Qt::Unchecked : Qt::Checked);
  }
  updating_ = false;
}

void DisplayPanel::setParts(const std::vector<model::MeshPart>& parts)
{
  updating_ = true;
  parts_->clear();
  for (const model::MeshPart& part : parts)
  {
    auto* item = new QListWidgetItem(QString::fromStdString(part.name), parts_);
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
    item->setCheckState(Qt::Checked);
    item->setToolTip(tr("%n triangles", nullptr, static_cast<int>(part.triangles.size())));
    if (part.colour)
    {
      item->setData(Qt::DecorationRole, QColor::fromRgbF((*part.colour)[0], (*part.colour)[1], (*part.colour)[2]));
    }
  }
  partsBox_->setVisible(!parts.empty());
  updating_ = false;
}

void DisplayPanel::setMorphTargets(const std::vector<model::MorphTarget>& targets)
{
  updating_ = true;
  morph_->clear();
  morph_->addItem(tr("(none)"));
  for (const model::MorphTarget& target : targets)
  {
    morph_->addItem(QString::fromStdString(target.name));
  }
  morphBox_->setVisible(!targets.empty());
  updating_ = false;
}

void DisplayPanel::emitMorph()
{
  if (updating_)
  {
    return;
  }
  model::MorphWeights weights;
  if (morph_->currentIndex() > 0)
  {
    weights.emplace_back(morph_->currentText().toStdString(), static_cast<float>(morphWeight_->value()));
  }
  emit morphEdited(weights);
}

void DisplayPanel::setHasTexture(bool hasTexture)
{
  texture_->setEnabled(hasTexture);
}

render::DisplaySettings DisplayPanel::read() const
{
  render::DisplaySettings d;
  d.mode = static_cast<render::DisplayMode>(std::max(0, modes_->checkedId()));
  d.showMuscles = muscles_->isChecked();
  d.showNormals = normals_->isChecked();
  d.showTags = tags_->isChecked();
  d.showFace = face_->isChecked();
  d.showLeftEye = leftEye_->isChecked();
  d.showRightEye = rightEye_->isChecked();
  d.subdivision = subdivision_->value();
  d.normalsEvery = normalsEvery_->value();
  d.showTexture = texture_->isChecked();
  for (int i = 0; i < parts_->count(); ++i)
  {
    if (parts_->item(i)->checkState() != Qt::Checked)
    {
      d.hiddenParts.push_back(parts_->item(i)->text().toStdString());
    }
  }
  return d;
}

} // namespace mien::gui
