#pragma once
// Automatic curve colours. Each name hashes to a preferred slot of a palette of well-separated
// colours, so a curve keeps its colour across sessions and clips; within one clip a name whose
// slot is taken by an (alphabetically) earlier curve takes the next free slot, so the curves on
// screen never share a colour while the palette lasts.

#include <QColor>

#include <map>
#include <string>
#include <vector>

namespace mien::gui
{

// The colour a name prefers (its palette slot).
QColor automaticCurveColour(const std::string& primitive);

// Distinct colours for the given names (distinct as long as there are no more names than
// palette entries).
std::map<std::string, QColor> automaticCurveColours(std::vector<std::string> primitives);

} // namespace mien::gui
