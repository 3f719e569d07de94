// The muscle editor's tag page (see TagPanel.h).

#include "gui/TagPanel.h"

#include "gui/Session.h"
#include "model/document/RigEdits.h"
#include "model/mesh/MeshGraph.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

#include <algorithm>

namespace mien::gui
{

TagPanel::TagPanel(Session& session, QWidget* parent)
  : QWidget(parent)
  , session_(session)
{
  auto* form = new QFormLayout(this);
  form->setContentsMargins(4, 4, 4, 4);
  tag_ = new QComboBox;
  tag_->setEditable(true); // a new name makes a new tag when painted
  tag_->setObjectName("activeTag");
  radius_ = new QDoubleSpinBox;
  radius_->setRange(0.005, 0.5);
  radius_->setSingleStep(0.01);
  radius_->setValue(0.06);
  radius_->setToolTip(tr("Brush radius, as a fraction of the face's size"));
  strength_ = new QDoubleSpinBox;
  strength_->setRange(0.01, 1.0);
  strength_->setSingleStep(0.05);
  strength_->setValue(0.5);
  form->addRow(tr("Tag"), tag_);
  form->addRow(tr("Brush radius"), radius_);
  form->addRow(tr("Strength"), strength_);
  auto* buttons = new QHBoxLayout;
  auto* smooth = new QPushButton(tr("Smooth weights"));
  auto* clear = new QPushButton(tr("Clear tag"));
  buttons->addWidget(smooth);
  buttons->addWidget(clear);
  form->addRow(buttons);
  form->addRow(new QLabel(tr("Choose “Paint tag” above, then drag on the face.\nCtrl erases; Shift-drag adds a box.")));
  const auto brush = [this] { emit brushChanged(radius_->value(), strength_->value()); };
  connect(radius_, &QDoubleSpinBox::valueChanged, this, brush);
  connect(strength_, &QDoubleSpinBox::valueChanged, this, brush);
  connect(smooth, &QPushButton::clicked, this, &TagPanel::smoothActiveTag);
  connect(clear, &QPushButton::clicked, this, &TagPanel::clearActiveTag);
}

QString TagPanel::activeTag() const
{
  return tag_->currentText().trimmed();
}

void TagPanel::smoothActiveTag()
{
  const model::Face& face = session_.face();
  const std::vector<std::vector<int>> neighbours = model::vertexNeighbours(face.mesh);
  model::TagSet tags = face.tags;
  model::smoothTag(tags, activeTag().toStdString(), neighbours, 2);
  session_.setTags(std::move(tags), tr("Smooth tag %1").arg(activeTag()));
}

void TagPanel::clearActiveTag()
{
  model::TagSet tags = session_.face().tags;
  if (model::Tag* tag = tags.find(activeTag().toStdString()))
  {
    tag->vertices.clear();
    tag->weights.clear();
    session_.setTags(std::move(tags), tr("Clear tag %1").arg(activeTag()));
  }
}

void TagPanel::brushStroke(const std::vector<int>& vertices, const std::vector<float>& strength, bool erase,
                           int mergeId)
{
  const QString tag = activeTag();
  if (tag.isEmpty())
  {
    emit message(tr("Paint: name a tag first"), true);
    return;
  }
  model::TagSet tags = session_.face().tags;
  model::paintTag(tags, tag.toStdString(), vertices, strength, erase);
  session_.setTags(std::move(tags), erase ? tr("Erase tag %1").arg(tag) : tr("Paint tag %1").arg(tag), mergeId);
  refreshTagList();
}

void TagPanel::refreshTagList()
{
  const QString current = activeTag();
  QStringList names;
  for (const model::Tag& t : session_.face().tags.tags())
  {
    names << QString::fromStdString(t.name);
  }
  for (const char* known :
       {model::tagnames::jaw, model::tagnames::leftEyelid, model::tagnames::rightEyelid, model::tagnames::muscleHold})
  {
    if (!names.contains(known))
    {
      names << known;
    }
  }
  QStringList shown;
  for (int i = 0; i < tag_->count(); ++i)
  {
    shown << tag_->itemText(i);
  }
  if (shown != names)
  {
    tag_->clear();
    tag_->addItems(names);
  }
  tag_->setCurrentText(current.isEmpty() ? names.front() : current);
}

} // namespace mien::gui
