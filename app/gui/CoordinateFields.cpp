// Coordinate spin boxes for the muscle editor's panels (see CoordinateFields.h).

#include "gui/CoordinateFields.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QWidget>

namespace mien::gui
{

QDoubleSpinBox* coordinateField(double step)
{
  auto* box = new QDoubleSpinBox;
  box->setDecimals(4);
  box->setRange(-1e4, 1e4);
  box->setSingleStep(step);
  box->setKeyboardTracking(false);
  box->setMinimumWidth(64);
  return box;
}

QWidget* vectorRow(std::array<QDoubleSpinBox*, 3>& boxes)
{
  auto* row = new QWidget;
  auto* h = new QHBoxLayout(row);
  h->setContentsMargins(0, 0, 0, 0);
  h->setSpacing(2);
  for (auto*& box : boxes)
  {
    box = coordinateField();
    h->addWidget(box);
  }
  return row;
}

Eigen::Vector3f vectorOf(const std::array<QDoubleSpinBox*, 3>& boxes)
{
  return {static_cast<float>(boxes[0]->value()), static_cast<float>(boxes[1]->value()),
          static_cast<float>(boxes[2]->value())};
}

void showVector(std::array<QDoubleSpinBox*, 3>& boxes, const Eigen::Vector3f& v)
{
  for (int i = 0; i < 3; ++i)
  {
    boxes[static_cast<size_t>(i)]->setValue(v[i]);
  }
}

} // namespace mien::gui
