// The curve view's state (the clip, the selection, visibility and colours), its edits (each
// emitted as the whole clip after it) and its keyboard shortcuts. The rest of the class lives
// beside it: CurveViewTransform.cpp (mapping, framing, zoom), CurveViewHitTest.cpp,
// CurveViewDrag.cpp (the mouse) and CurveViewPaint.cpp.

#include "gui/curves/CurveView.h"

#include "gui/curves/CurveColours.h"

#include <QKeyEvent>

#include <algorithm>
#include <cmath>

namespace mien::gui
{

CurveView::CurveView(QWidget* parent)
  : QWidget(parent)
{
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

// ---------------------------------------------------------------------------------------------
// State

void CurveView::setClip(const model::Clip& clip)
{
  endDragIfSuperseded(clip);
  const bool otherClip = clip.name != clip_.name;
  clip_ = clip;
  std::vector<std::string> names;
  for (const auto& [primitive, curve] : clip_.curves)
  {
    names.push_back(primitive);
  }
  automatic_ = automaticCurveColours(names);
  std::set<KeyRef> kept;
  for (const KeyRef& ref : selection_)
  {
    if (findKey(clip_, ref) != nullptr)
    {
      kept.insert(ref);
    }
  }
  setSelection(std::move(kept));
  if (otherClip)
  {
    framed_ = false;
  }
  const bool hasKeys =
    std::any_of(clip_.curves.begin(), clip_.curves.end(), [](const auto& entry) { return !entry.second.empty(); });
  if (!framed_ && hasKeys)
  {
    frameAll();
    framed_ = true;
  }
  update();
}

void CurveView::setPlayhead(double seconds)
{
  if (std::isfinite(seconds) && seconds != playhead_)
  {
    playhead_ = seconds;
    update();
  }
}

void CurveView::setCurveVisible(const std::string& primitive, bool visible)
{
  if (visible)
  {
    hidden_.erase(primitive);
  }
  else
  {
    hidden_.insert(primitive);
    // Hidden keys cannot be seen, so they must not be edited by accident.
    std::set<KeyRef> kept;
    for (const KeyRef& ref : selection_)
    {
      if (ref.primitive != primitive)
      {
        kept.insert(ref);
      }
    }
    setSelection(std::move(kept));
  }
  update();
}

bool CurveView::isCurveVisible(const std::string& primitive) const
{
  return hidden_.count(primitive) == 0;
}

void CurveView::setCurveColour(const std::string& primitive, const QColor& colour)
{
  if (colour.isValid())
  {
    colours_[primitive] = colour;
  }
  else
  {
    colours_.erase(primitive);
  }
  update();
}

QColor CurveView::curveColour(const std::string& primitive) const
{
  if (const auto it = colours_.find(primitive); it != colours_.end())
  {
    return it->second;
  }
  const auto it = automatic_.find(primitive);
  return it != automatic_.end() ? it->second : automaticCurveColour(primitive);
}

void CurveView::setActiveCurves(const std::vector<std::string>& primitives)
{
  active_ = primitives;
}

std::vector<std::string> CurveView::targetCurves() const
{
  if (!active_.empty())
  {
    return active_;
  }
  std::vector<std::string> targets;
  for (const KeyRef& ref : selection_)
  {
    if (targets.empty() || targets.back() != ref.primitive) // selection_ is sorted by curve
    {
      targets.push_back(ref.primitive);
    }
  }
  if (targets.empty())
  {
    for (const auto& [primitive, curve] : clip_.curves)
    {
      if (isCurveVisible(primitive))
      {
        targets.push_back(primitive);
      }
    }
  }
  return targets;
}

void CurveView::setSnapping(bool on)
{
  if (on != snapping_)
  {
    snapping_ = on;
    emit snappingChanged(on);
  }
}

std::vector<KeyRef> CurveView::selectedKeys() const
{
  return {selection_.begin(), selection_.end()};
}

void CurveView::setSelectedKeys(const std::vector<KeyRef>& keys)
{
  std::set<KeyRef> selection;
  for (const KeyRef& ref : keys)
  {
    if (findKey(clip_, ref) != nullptr && isCurveVisible(ref.primitive))
    {
      selection.insert(ref);
    }
  }
  setSelection(std::move(selection));
}

void CurveView::setSelection(std::set<KeyRef> selection)
{
  if (selection != selection_)
  {
    selection_ = std::move(selection);
    update();
    emit selectionChanged();
  }
}

void CurveView::selectAll()
{
  std::set<KeyRef> all;
  for (const auto& [primitive, curve] : clip_.curves)
  {
    if (isCurveVisible(primitive))
    {
      for (std::size_t i = 0; i < curve.size(); ++i)
      {
        all.insert({primitive, i});
      }
    }
  }
  setSelection(std::move(all));
}

void CurveView::clearSelection()
{
  setSelection({});
}

// ---------------------------------------------------------------------------------------------
// Edits

void CurveView::emitEdit(const model::Clip& after, const QString& action, int mergeId)
{
  lastEmitted_ = after;
  emit clipEdited(after, action, mergeId);
}

void CurveView::insertKeyAtPlayhead(const QString& primitive, double value)
{
  const std::string name = primitive.toStdString();
  std::vector<KeyRef> inserted;
  model::Clip after = insertKeys(clip_, {name}, playhead_, &inserted);
  after = moveKeys(after, inserted, 0, value - findKey(after, inserted.front())->value, 0);
  setSelection({inserted.begin(), inserted.end()});
  emitEdit(after, tr("Insert key"), 0);
}

void CurveView::insertKeysOnTargetCurves()
{
  const std::vector<std::string> targets = targetCurves();
  if (targets.empty())
  {
    return;
  }
  std::vector<KeyRef> inserted;
  const model::Clip after = insertKeys(clip_, targets, playhead_, &inserted);
  setSelection({inserted.begin(), inserted.end()});
  emitEdit(after, targets.size() == 1 ? tr("Insert key") : tr("Insert keys"), 0);
}

void CurveView::deleteSelectedKeys()
{
  if (selection_.empty())
  {
    return;
  }
  const QString action = selection_.size() == 1 ? tr("Delete key") : tr("Delete keys");
  const model::Clip after = removeKeys(clip_, selectedKeys());
  setSelection({});
  emitEdit(after, action, 0);
}

void CurveView::copySelectedKeys()
{
  if (!selection_.empty())
  {
    clipboard_ = copyKeys(clip_, selectedKeys());
  }
}

void CurveView::pasteKeys()
{
  if (clipboard_.empty())
  {
    return;
  }
  std::vector<KeyRef> pasted;
  const model::Clip after = mien::gui::pasteKeys(clip_, clipboard_, playhead_, &pasted);
  setSelection({pasted.begin(), pasted.end()});
  emitEdit(after, tr("Paste keys"), 0);
}

void CurveView::setSelectedInterpolation(model::Interpolation mode)
{
  if (!selection_.empty())
  {
    emitEdit(setInterpolation(clip_, selectedKeys(), mode), tr("Set interpolation"), 0);
  }
}

void CurveView::setSelectedHandleType(model::HandleType type)
{
  if (!selection_.empty())
  {
    emitEdit(setHandleType(clip_, selectedKeys(), type), tr("Set handle type"), 0);
  }
}

void CurveView::setTargetExtrapolation(model::Extrapolation pre, model::Extrapolation post)
{
  const std::vector<std::string> targets = targetCurves();
  const model::Clip after = setExtrapolation(clip_, targets, pre, post);
  if (!(after == clip_))
  {
    emitEdit(after, tr("Set extrapolation"), 0);
  }
}

// ---------------------------------------------------------------------------------------------
// Keyboard

void CurveView::keyPressEvent(QKeyEvent* event)
{
  if (event->key() == Qt::Key_Escape && draggingEdit())
  {
    cancelDrag();
  }
  else if (event->matches(QKeySequence::Copy))
  {
    copySelectedKeys();
  }
  else if (event->matches(QKeySequence::Paste))
  {
    pasteKeys();
  }
  else if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace)
  {
    deleteSelectedKeys();
  }
  else if (event->key() == Qt::Key_A && event->modifiers() == Qt::NoModifier)
  {
    selectAll();
  }
  else if (event->key() == Qt::Key_A && event->modifiers() == Qt::AltModifier)
  {
    clearSelection();
  }
  else if (event->key() == Qt::Key_F)
  {
    frameSelected();
  }
  else if (event->key() == Qt::Key_Home)
  {
    frameAll();
  }
  else
  {
    QWidget::keyPressEvent(event);
  }
}

} // namespace mien::gui
