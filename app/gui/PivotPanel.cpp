// The muscle editor's pivot page (see PivotPanel.h).

#include "gui/PivotPanel.h"

#include "gui/CoordinateFields.h"
#include "gui/Session.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>

namespace mien::gui
{

PivotPanel::PivotPanel(Session& session, std::function<bool()> symmetric, QWidget* parent)
  : QWidget(parent)
  , session_(session)
  , symmetric_(std::move(symmetric))
{
  auto* form = new QFormLayout(this);
  form->setContentsMargins(4, 4, 4, 4);
  for (const model::Pivot pivot : model::allPivots)
  {
    QString label = QString::fromUtf8(model::pivotName(pivot));
    label[0] = label[0].toUpper();
    const size_t i = static_cast<size_t>(pivot);
    form->addRow(label, vectorRow(pivots_[i]));
    for (auto* box : pivots_[i])
    {
      connect(box, &QDoubleSpinBox::valueChanged, this, [this] { pivotEdited(); });
    }
  }
  fade_ = new QCheckBox(tr("Fade the head's turn down the neck"));
  fade_->setObjectName("neckFade");
  fade_->setToolTip(tr("Above the top height the skin turns with the head in full, below the bottom not at all, "
                       "so the neck twists and the shoulders stay still. Off: the whole mesh turns."));
  fadeTop_ = coordinateField(0.5);
  fadeTop_->setObjectName("neckFadeTop");
  fadeBottom_ = coordinateField(0.5);
  fadeBottom_->setObjectName("neckFadeBottom");
  form->addRow(fade_);
  form->addRow(tr("Fade top (y)"), fadeTop_);
  form->addRow(tr("Fade bottom (y)"), fadeBottom_);
  connect(fade_, &QCheckBox::toggled, this, [this] { fadeEdited(); });
  connect(fadeTop_, &QDoubleSpinBox::valueChanged, this, [this] { fadeEdited(); });
  connect(fadeBottom_, &QDoubleSpinBox::valueChanged, this, [this] { fadeEdited(); });
}

void PivotPanel::showPivots()
{
  updating_ = true;
  const model::Rig& rig = session_.face().rig;
  for (const model::Pivot pivot : model::allPivots)
  {
    showVector(pivots_[static_cast<size_t>(pivot)], rig.pivot(pivot));
  }
  fade_->setChecked(rig.neckFade.has_value());
  fadeTop_->setEnabled(rig.neckFade.has_value());
  fadeBottom_->setEnabled(rig.neckFade.has_value());
  if (rig.neckFade)
  {
    fadeTop_->setValue(rig.neckFade->top);
    fadeBottom_->setValue(rig.neckFade->bottom);
  }
  updating_ = false;
}

void PivotPanel::fadeEdited()
{
  if (updating_)
  {
    return;
  }
  model::Rig rig = session_.face().rig;
  if (!fade_->isChecked())
  {
    rig.neckFade.reset();
  }
  else
  {
    model::NeckFade fade{static_cast<float>(fadeTop_->value()), static_cast<float>(fadeBottom_->value())};
    if (!rig.neckFade && !(fade.top > fade.bottom))
    {
      // Turned on with no heights yet: from a little above the neck's pivot to a little below,
      // an eighth of the mesh's height each way.
      const Eigen::Matrix3Xf& rest = session_.face().mesh.restPositions();
      const float height = rest.cols() > 0 ? rest.row(1).maxCoeff() - rest.row(1).minCoeff() : 1.0f;
      fade = {rig.neckPivot.y() + height / 8, rig.neckPivot.y() - height / 8};
    }
    if (!(fade.top > fade.bottom))
    {
      showPivots(); // the top must stay above the bottom: the fields go back to the rig's
      return;
    }
    rig.neckFade = fade;
  }
  if (rig != session_.face().rig)
  {
    session_.setRig(std::move(rig), tr("Change neck fade")); // rigChanged shows the fields again
    return;
  }
  showPivots(); // nothing changed: the fields' enabled state follows the check box all the same
}

void PivotPanel::pivotEdited()
{
  if (updating_)
  {
    return;
  }
  model::Rig rig = session_.face().rig;
  for (const model::Pivot pivot : model::allPivots)
  {
    rig.pivot(pivot) = vectorOf(pivots_[static_cast<size_t>(pivot)]);
  }
  if (rig != session_.face().rig)
  {
    session_.setRig(std::move(rig), tr("Move pivots"));
  }
}

void PivotPanel::pivotDragged(model::Pivot pivot, const Eigen::Vector3f& position, int mergeId)
{
  model::Rig rig = session_.face().rig;
  rig.pivot(pivot) = position;
  // Symmetric editing keeps the left and right pivots mirrored across x = 0.
  if (const model::Pivot partner = model::mirroredPivot(pivot); symmetric_() && partner != pivot)
  {
    rig.pivot(partner) = {-position.x(), position.y(), position.z()};
  }
  session_.setRig(std::move(rig), tr("Move %1").arg(QString::fromUtf8(model::pivotName(pivot))), mergeId);
}

} // namespace mien::gui
