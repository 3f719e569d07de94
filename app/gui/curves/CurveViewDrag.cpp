// The curve view's mouse: the drag state machine. A press records what is under the cursor and
// waits (Pending); moving past a small threshold turns it into a drag of that kind (moving keys,
// moving a handle, a box selection), each with a new merge id so that the drag's edits make one
// undo step; a release without a drag is a click. Panning and the ruler's playhead start at once.

#include "gui/curves/CurveView.h"

#include "gui/MergeId.h"

#include <QMouseEvent>

#include <algorithm>
#include <cmath>

namespace mien::gui
{

namespace
{

constexpr double dragThreshold = 3; // pixels before a press becomes a drag
constexpr double maxSlope = 1e6;    // keeps a handle dragged onto its key finite

} // namespace

bool CurveView::draggingEdit() const
{
  return drag_ == DragMode::MoveKeys || drag_ == DragMode::MoveHandle;
}

void CurveView::endDragIfSuperseded(const model::Clip& clip)
{
  // A clip from elsewhere (an undo during the drag, say) ends the drag: its steps were computed
  // from a clip that is no longer the current one.
  if (draggingEdit() && (!lastEmitted_ || !(*lastEmitted_ == clip)))
  {
    drag_ = DragMode::None;
  }
}

void CurveView::cancelDrag()
{
  // Cancel: the clip as it was, under the drag's mergeId, so the undo step nets to nothing.
  if (lastEmitted_ && !(*lastEmitted_ == dragClip_))
  {
    emitEdit(dragClip_, drag_ == DragMode::MoveKeys ? tr("Move keys") : tr("Move handle"), dragMergeId_);
  }
  setSelection({dragKeys_.begin(), dragKeys_.end()});
  drag_ = DragMode::None;
  update();
}

double CurveView::timeAtRuler(double x) const
{
  const double t = screenToView({x, 0}).x();
  return std::max(0.0, snapping_ ? snapToFrame(t, clip_.fps) : t);
}

void CurveView::mousePressEvent(QMouseEvent* event)
{
  const QPointF pixel = event->position();
  pressPixel_ = lastPixel_ = pixel;
  toggleOnRelease_ = selectOnlyOnRelease_ = false;
  if (event->button() == Qt::MiddleButton ||
      (event->button() == Qt::LeftButton && (event->modifiers() & Qt::AltModifier)))
  {
    drag_ = DragMode::Pan;
    setCursor(Qt::ClosedHandCursor);
    return;
  }
  if (event->button() != Qt::LeftButton)
  {
    QWidget::mousePressEvent(event);
    return;
  }
  if (pixel.y() < rulerHeight)
  {
    drag_ = DragMode::Playhead;
    emit playheadRequested(timeAtRuler(pixel.x()));
    return;
  }
  pressGraph(pixel, event->modifiers() & Qt::ShiftModifier);
}

void CurveView::pressGraph(QPointF pixel, bool shift)
{
  pressHit_ = hitTest(pixel);
  drag_ = DragMode::Pending;
  switch (pressHit_.kind)
  {
    case Hit::Kind::Handle: pendingAs_ = DragMode::MoveHandle; break;
    case Hit::Kind::Key:
      pendingAs_ = DragMode::MoveKeys;
      if (selection_.count(pressHit_.key) == 0)
      {
        std::set<KeyRef> selection = shift ? selection_ : std::set<KeyRef>{};
        selection.insert(pressHit_.key);
        setSelection(std::move(selection));
      }
      else
      {
        // Already selected: the press may start moving the whole selection, so what a click
        // means (toggle off / select only this) is decided on release.
        (shift ? toggleOnRelease_ : selectOnlyOnRelease_) = true;
      }
      break;
    case Hit::Kind::Nothing:
      pendingAs_ = DragMode::BoxSelect;
      boxAdds_ = shift;
      break;
  }
}

void CurveView::beginDrag()
{
  drag_ = pendingAs_;
  dragClip_ = clip_;
  dragKeys_ = selectedKeys();
  dragMergeId_ = newMergeId();
  lastEmitted_.reset();
  selectionBeforeBox_ = boxAdds_ ? selection_ : std::set<KeyRef>{};
}

void CurveView::mouseMoveEvent(QMouseEvent* event)
{
  const QPointF pixel = event->position();
  const bool shift = event->modifiers() & Qt::ShiftModifier;
  if (drag_ == DragMode::Pending)
  {
    const QPointF d = pixel - pressPixel_;
    if (std::hypot(d.x(), d.y()) < dragThreshold)
    {
      return;
    }
    beginDrag();
  }
  switch (drag_)
  {
    case DragMode::MoveKeys: dragKeys(pixel, shift); break;
    case DragMode::MoveHandle: dragHandle(pixel); break;
    case DragMode::BoxSelect: dragBox(pixel); break;
    case DragMode::Pan: setView(view_.panned(screenToView(lastPixel_) - screenToView(pixel))); break;
    case DragMode::Playhead: emit playheadRequested(timeAtRuler(pixel.x())); break;
    case DragMode::None:
    case DragMode::Pending: break;
  }
  lastPixel_ = pixel;
}

void CurveView::dragKeys(QPointF pixel, bool constrain)
{
  QPointF d = pixel - pressPixel_;
  if (constrain)
  {
    (std::abs(d.x()) >= std::abs(d.y()) ? d.ry() : d.rx()) = 0;
  }
  const QPointF by = view_.toViewDelta(d, plotRect());
  std::vector<KeyRef> moved;
  const model::Clip after = moveKeys(dragClip_, dragKeys_, by.x(), by.y(), snapping_ ? clip_.fps : 0, &moved);
  if (lastEmitted_ && *lastEmitted_ == after)
  {
    return; // a step within one frame that snapping swallowed
  }
  setSelection({moved.begin(), moved.end()});
  emitEdit(after, dragKeys_.size() == 1 ? tr("Move key") : tr("Move keys"), dragMergeId_);
}

void CurveView::dragHandle(QPointF pixel)
{
  const model::Key* k = findKey(dragClip_, pressHit_.key);
  if (k == nullptr)
  {
    return;
  }
  const QPointF tv = screenToView(pixel);
  // A handle cannot cross its key in time: the slope is taken from the side it belongs to.
  const double minDt = 1e-6 * view_.timeSpan();
  const double slope = pressHit_.side == TangentSide::Out ? (tv.y() - k->value) / std::max(tv.x() - k->time, minDt)
                                                          : (k->value - tv.y()) / std::max(k->time - tv.x(), minDt);
  const model::Clip after =
    setTangent(dragClip_, pressHit_.key, pressHit_.side, std::clamp(slope, -maxSlope, maxSlope));
  if (lastEmitted_ && *lastEmitted_ == after)
  {
    return;
  }
  emitEdit(after, tr("Move handle"), dragMergeId_);
}

void CurveView::dragBox(QPointF pixel)
{
  std::set<KeyRef> selection = selectionBeforeBox_;
  selection.merge(keysInBox(QRectF(pressPixel_, pixel).normalized()));
  setSelection(std::move(selection));
  update();
}

void CurveView::mouseReleaseEvent(QMouseEvent* event)
{
  if (drag_ == DragMode::Pending)
  {
    click();
  }
  if (drag_ == DragMode::Pan)
  {
    unsetCursor();
  }
  drag_ = DragMode::None;
  update();
  QWidget::mouseReleaseEvent(event);
}

void CurveView::click()
{
  if (pendingAs_ == DragMode::MoveKeys)
  {
    if (toggleOnRelease_)
    {
      std::set<KeyRef> selection = selection_;
      selection.erase(pressHit_.key);
      setSelection(std::move(selection));
    }
    else if (selectOnlyOnRelease_)
    {
      setSelection({pressHit_.key});
    }
  }
  else if (pendingAs_ == DragMode::BoxSelect && !boxAdds_)
  {
    setSelection({});
  }
}

} // namespace mien::gui
