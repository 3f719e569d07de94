#pragma once
// A tool bar action with a tool tip that calls a slot: the docks' tool bars (the library, the
// muscle list, the curve editor) are made of them. Header-only and free of dependencies beyond Qt
// Widgets, so that the curve editor's library (below the workstation) uses it too.

#include <QAction>
#include <QObject>
#include <QString>
#include <QToolBar>

namespace mien::gui
{

// Adds an action `text` with the tool tip `tip` to `bar`; triggering it calls `slot` in `context`.
template <typename Slot>
QAction* addToolBarAction(QToolBar* bar, QObject* context, const QString& text, const QString& tip, Slot slot)
{
  QAction* action = bar->addAction(text);
  action->setToolTip(tip);
  QObject::connect(action, &QAction::triggered, context, slot);
  return action;
}

} // namespace mien::gui
