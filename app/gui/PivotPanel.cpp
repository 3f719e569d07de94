// The muscle editor's pivot page (see PivotPanel.h).

#include "gui/PivotPanel.h"

#include "gui/CoordinateFields.h"
#include "gui/Session.h"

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
}

void PivotPanel::showPivots()
{
  updating_ = true;
  const model::Rig& rig = session_.face().rig;
  for (const model::Pivot pivot : model::allPivots)
  {
    showVector(pivots_[static_cast<size_t>(pivot)], rig.pivot(pivot));
  }
  updating_ = false;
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
