#pragma once
// The automatic colour of a curve: derived from its primitive's name only, so a curve keeps its
// colour across sessions, clips and whatever other curves are shown.

#include <QColor>

#include <string>

namespace mien::gui
{

QColor automaticCurveColour(const std::string& primitive);

} // namespace mien::gui
