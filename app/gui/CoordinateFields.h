#pragma once
// Spin boxes for coordinates, as the muscle editor's panels use them: one for a number, a row
// of three for a point, and reading and showing a point through such a row.

#include <Eigen/Core>

#include <array>

class QDoubleSpinBox;
class QWidget;

namespace mien::gui
{

// Four decimals, a wide range, no keyboard tracking (a value is taken when typing ends).
QDoubleSpinBox* coordinateField(double step = 0.005);
// Fills `boxes` with three new fields and returns the row that holds them.
QWidget* vectorRow(std::array<QDoubleSpinBox*, 3>& boxes);
Eigen::Vector3f vectorOf(const std::array<QDoubleSpinBox*, 3>& boxes);
void showVector(std::array<QDoubleSpinBox*, 3>& boxes, const Eigen::Vector3f& v);

} // namespace mien::gui
