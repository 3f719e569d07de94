#pragma once
// Where grid lines and labels go: "nice" steps (1, 2 or 5 times a power of ten) at least a given
// number of pixels apart, shared by the graph view and the timeline so their rulers agree.

#include <QString>

#include <vector>

namespace mien::gui
{

// The smallest nice step (1, 2, 5 x 10^k) that is >= minStep; minStep must be > 0.
double niceStep(double minStep);

// Multiples of `step` within [from, to].
std::vector<double> ticksBetween(double from, double to, double step);

// A tick value with as many decimals as the step needs ("0.25", "1.5", "10").
QString tickLabel(double value, double step);

} // namespace mien::gui
