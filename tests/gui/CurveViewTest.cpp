// The curve editor's widgets, driven by synthesised mouse and keyboard events under a real
// (xcb) display. The fixture plays the application: it records every clipEdited and calls
// setClip back, as the undo stack will.

#include "gui/curves/CurveView.h"
#include "gui/curves/CurveEditorPanel.h"
#include "gui/curves/TimelineWidget.h"
#include "gui/curves/TransportBar.h"

#include <QApplication>
#include <QCheckBox>
#include <QLabel>
#include <QMouseEvent>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <QTreeWidget>
#include <QWheelEvent>

#include <gtest/gtest.h>

#include <cmath>

using mien::gui::CurveView;
using mien::gui::KeyRef;
using mien::gui::TangentSide;
using mien::model::Clip;
using mien::model::Curve;
using mien::model::Extrapolation;
using mien::model::HandleType;
using mien::model::Interpolation;
using mien::model::Key;

namespace
{

Key key(double t, double v, Interpolation interpolation = Interpolation::Bezier)
{
  Key k;
  k.time = t;
  k.value = v;
  k.interpolation = interpolation;
  return k;
}

// jaw: linear 0 -> 1 over [0, 1]; brow: Bezier (0.5, 0.5) -> (1.5, 0.2). 10 fps: a frame is 0.1 s.
Clip testClip()
{
  Clip clip;
  clip.name = "test";
  clip.fps = 10;
  clip.curves["jaw"].insertKey(key(0, 0, Interpolation::Linear));
  clip.curves["jaw"].insertKey(key(1, 1, Interpolation::Linear));
  clip.curves["brow"].insertKey(key(0.5, 0.5));
  clip.curves["brow"].insertKey(key(1.5, 0.2));
  return clip;
}

struct Edit
{
  Clip clip;
  QString action;
  int mergeId;
};

void send(QWidget* w, QEvent::Type type, QPointF pos, Qt::MouseButton button, Qt::MouseButtons buttons,
          Qt::KeyboardModifiers modifiers)
{
  QMouseEvent event(type, pos, w->mapToGlobal(pos), button, buttons, modifiers);
  QApplication::sendEvent(w, &event);
}

class CurveViewTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    view.resize(822, 422); // a plot of 822 x 400 px below the 22 px ruler
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    view.setClip(testClip());
    view.setVisibleRange(0, 2, 0, 1); // 411 px per second, 400 px per unit value
    QObject::connect(&view, &CurveView::clipEdited, [this](const Clip& after, const QString& action, int mergeId) {
      edits.push_back({after, action, mergeId});
      view.setClip(after);
    });
  }

  QPointF at(const std::string& primitive, std::size_t index) const
  {
    const Key& k = view.currentClip().curves.at(primitive).keys()[index];
    return view.viewToScreen({k.time, k.value});
  }

  // A left-button drag through `steps` moves, as a user makes it (buttons held while moving).
  void drag(QPointF from, QPointF to, int steps = 4, Qt::KeyboardModifiers mods = Qt::NoModifier)
  {
    send(&view, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton, mods);
    for (int i = 1; i <= steps; ++i)
    {
      send(&view, QEvent::MouseMove, from + (to - from) * i / steps, Qt::NoButton, Qt::LeftButton, mods);
    }
    send(&view, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton, mods);
  }

  const Key& keyOf(const std::string& primitive, std::size_t index) const
  {
    return view.currentClip().curves.at(primitive).keys()[index];
  }

  CurveView view;
  std::vector<Edit> edits;
};

} // namespace

TEST_F(CurveViewTest, ViewMappingRoundTripsAndSpansThePlot)
{
  const QRectF plot = view.plotRect();
  EXPECT_EQ(plot.top(), CurveView::rulerHeight);
  const QPointF bottomLeft = view.viewToScreen({0, 0});
  const QPointF topRight = view.viewToScreen({2, 1});
  EXPECT_NEAR(bottomLeft.x(), plot.left(), 1e-9);
  EXPECT_NEAR(bottomLeft.y(), plot.bottom(), 1e-9);
  EXPECT_NEAR(topRight.x(), plot.right(), 1e-9);
  EXPECT_NEAR(topRight.y(), plot.top(), 1e-9);
  for (QPointF tv : {QPointF(0.3, 0.7), QPointF(-1.5, 4.25), QPointF(1.999, -0.01)})
  {
    const QPointF back = view.screenToView(view.viewToScreen(tv));
    EXPECT_NEAR(back.x(), tv.x(), 1e-12);
    EXPECT_NEAR(back.y(), tv.y(), 1e-12);
  }
  const QPointF px(123.5, 77.25);
  const QPointF again = view.viewToScreen(view.screenToView(px));
  EXPECT_NEAR(again.x(), px.x(), 1e-9);
  EXPECT_NEAR(again.y(), px.y(), 1e-9);
}

TEST_F(CurveViewTest, ClickSelectsAKeyAndShiftTogglesAnother)
{
  QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, at("jaw", 1).toPoint());
  EXPECT_EQ(view.selectedKeys(), (std::vector<KeyRef>{{"jaw", 1}}));
  QTest::mouseClick(&view, Qt::LeftButton, Qt::ShiftModifier, at("brow", 0).toPoint());
  EXPECT_EQ(view.selectedKeys(), (std::vector<KeyRef>{{"brow", 0}, {"jaw", 1}}));
  QTest::mouseClick(&view, Qt::LeftButton, Qt::ShiftModifier, at("jaw", 1).toPoint());
  EXPECT_EQ(view.selectedKeys(), (std::vector<KeyRef>{{"brow", 0}}));
  // A plain click on another key replaces the selection; on empty space clears it.
  QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, at("jaw", 0).toPoint());
  EXPECT_EQ(view.selectedKeys(), (std::vector<KeyRef>{{"jaw", 0}}));
  QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, QPoint(700, 60));
  EXPECT_TRUE(view.selectedKeys().empty());
  EXPECT_TRUE(edits.empty()); // selecting is not an edit
}

TEST_F(CurveViewTest, DragMovesTheKeySnappedToFrames)
{
  const QPointF from = at("jaw", 1); // (1, 1)
  // 0.234 s right (snaps to +0.2 s) and 120 px (0.3) down.
  drag(from, from + QPointF(std::round(0.234 * 411), 120));
  ASSERT_FALSE(edits.empty());
  const Key& moved = edits.back().clip.curves.at("jaw").keys()[1];
  EXPECT_DOUBLE_EQ(moved.time, 1.2);
  EXPECT_NEAR(moved.value, 0.7, 1e-12);
  EXPECT_EQ(edits.back().clip.curves.at("jaw").keys()[0], keyOf("jaw", 0)); // the other stays
  EXPECT_EQ(edits.back().action, "Move key");
  EXPECT_EQ(view.selectedKeys(), (std::vector<KeyRef>{{"jaw", 1}}));
}

TEST_F(CurveViewTest, DragWithoutSnappingFollowsTheMouse)
{
  view.setSnapping(false);
  const QPointF from = at("jaw", 1);
  drag(from, from + QPointF(96, 0));
  ASSERT_FALSE(edits.empty());
  EXPECT_NEAR(keyOf("jaw", 1).time, 1 + 96.0 / 411, 1e-12);
}

TEST_F(CurveViewTest, DragOfSeveralSelectedKeysMovesThemAll)
{
  view.setSelectedKeys({{"jaw", 1}, {"brow", 0}});
  drag(at("brow", 0), at("brow", 0) + QPointF(41.1, -40));
  ASSERT_FALSE(edits.empty());
  EXPECT_DOUBLE_EQ(keyOf("brow", 0).time, 0.6);
  EXPECT_NEAR(keyOf("brow", 0).value, 0.6, 1e-12);
  EXPECT_DOUBLE_EQ(keyOf("jaw", 1).time, 1.1);
  EXPECT_NEAR(keyOf("jaw", 1).value, 1.1, 1e-12);
  EXPECT_DOUBLE_EQ(keyOf("jaw", 0).time, 0.0); // unselected
}

TEST_F(CurveViewTest, ShiftDragKeepsTheDominantAxisOnly)
{
  QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, at("jaw", 1).toPoint());
  // Mostly sideways: the value must not change.
  drag(at("jaw", 1), at("jaw", 1) + QPointF(82.2, 30), 4, Qt::ShiftModifier);
  ASSERT_FALSE(edits.empty());
  EXPECT_DOUBLE_EQ(keyOf("jaw", 1).time, 1.2);
  EXPECT_EQ(keyOf("jaw", 1).value, 1.0);
  EXPECT_EQ(view.selectedKeys(), (std::vector<KeyRef>{{"jaw", 1}})); // not toggled off
  // Mostly up: the time must not change.
  drag(at("jaw", 1), at("jaw", 1) + QPointF(30, -80), 4, Qt::ShiftModifier);
  EXPECT_DOUBLE_EQ(keyOf("jaw", 1).time, 1.2);
  EXPECT_NEAR(keyOf("jaw", 1).value, 1.2, 1e-12);
}

TEST_F(CurveViewTest, OneDragIsOneMergeIdAndEachDragGetsItsOwn)
{
  drag(at("jaw", 1), at("jaw", 1) + QPointF(0, 100), 5);
  ASSERT_EQ(edits.size(), 5u);
  const int first = edits.front().mergeId;
  EXPECT_NE(first, 0);
  for (const Edit& e : edits)
  {
    EXPECT_EQ(e.mergeId, first);
  }
  edits.clear();
  drag(at("jaw", 1), at("jaw", 1) + QPointF(0, -60), 3);
  ASSERT_EQ(edits.size(), 3u);
  EXPECT_NE(edits.front().mergeId, 0);
  EXPECT_NE(edits.front().mergeId, first);
  EXPECT_EQ(edits.back().mergeId, edits.front().mergeId);
  edits.clear();
  view.deleteSelectedKeys();
  ASSERT_EQ(edits.size(), 1u);
  EXPECT_EQ(edits.front().mergeId, 0); // a single edit merges with nothing
}

TEST_F(CurveViewTest, EscapeCancelsADragWithinItsUndoStep)
{
  const Clip original = view.currentClip();
  const QPointF from = at("jaw", 1);
  send(&view, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
  send(&view, QEvent::MouseMove, from + QPointF(80, 50), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  ASSERT_EQ(edits.size(), 1u);
  EXPECT_FALSE(edits.back().clip == original);
  QTest::keyClick(&view, Qt::Key_Escape);
  ASSERT_EQ(edits.size(), 2u);
  EXPECT_TRUE(edits.back().clip == original);
  EXPECT_EQ(edits.back().mergeId, edits.front().mergeId);
  // Further moves of the same press do nothing.
  send(&view, QEvent::MouseMove, from + QPointF(120, 50), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  send(&view, QEvent::MouseButtonRelease, from + QPointF(120, 50), Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
  EXPECT_EQ(edits.size(), 2u);
  EXPECT_EQ(view.selectedKeys(), (std::vector<KeyRef>{{"jaw", 1}}));
}

TEST_F(CurveViewTest, BoxSelectionSelectsTheKeysInside)
{
  // From empty space above-left of jaw's first key to below brow's first key: jaw 0 (0, 0)
  // and brow 0 (0.5, 0.5) are inside; jaw 1 (1, 1) and brow 1 (1.5, 0.2) are not.
  const QPointF a = view.viewToScreen({-0.1, 0.6}), b = view.viewToScreen({0.7, -0.1});
  drag(a, b);
  EXPECT_EQ(view.selectedKeys(), (std::vector<KeyRef>{{"brow", 0}, {"jaw", 0}}));
  EXPECT_TRUE(edits.empty());
  // Shift adds a second box to the selection.
  drag(view.viewToScreen({1.4, 0.3}), view.viewToScreen({1.6, 0.1}), 4, Qt::ShiftModifier);
  EXPECT_EQ(view.selectedKeys(), (std::vector<KeyRef>{{"brow", 0}, {"brow", 1}, {"jaw", 0}}));
}

TEST_F(CurveViewTest, DeleteKeyRemovesTheSelectedKeys)
{
  view.setSelectedKeys({{"jaw", 0}, {"brow", 1}});
  view.setFocus();
  QTest::keyClick(&view, Qt::Key_Delete);
  ASSERT_EQ(edits.size(), 1u);
  const Clip& after = edits.back().clip;
  ASSERT_EQ(after.curves.at("jaw").size(), 1u);
  EXPECT_EQ(after.curves.at("jaw").keys()[0].time, 1.0);
  ASSERT_EQ(after.curves.at("brow").size(), 1u);
  EXPECT_EQ(after.curves.at("brow").keys()[0].time, 0.5);
  EXPECT_EQ(edits.back().action, "Delete keys");
  EXPECT_TRUE(view.selectedKeys().empty());
}

TEST_F(CurveViewTest, CopyAndPasteAtThePlayheadKeepRelativeTimes)
{
  view.setSelectedKeys({{"brow", 0}, {"brow", 1}, {"jaw", 1}}); // at 0.5, 1.5 and 1.0
  view.setFocus();
  QTest::keyClick(&view, Qt::Key_C, Qt::ControlModifier);
  EXPECT_TRUE(edits.empty());
  view.setPlayhead(3.0);
  QTest::keyClick(&view, Qt::Key_V, Qt::ControlModifier);
  ASSERT_EQ(edits.size(), 1u);
  const Curve& brow = edits.back().clip.curves.at("brow");
  const Curve& jaw = edits.back().clip.curves.at("jaw");
  ASSERT_EQ(brow.size(), 4u);
  EXPECT_DOUBLE_EQ(brow.keys()[2].time, 3.0);
  EXPECT_DOUBLE_EQ(brow.keys()[2].value, 0.5);
  EXPECT_DOUBLE_EQ(brow.keys()[3].time, 4.0);
  EXPECT_DOUBLE_EQ(brow.keys()[3].value, 0.2);
  ASSERT_EQ(jaw.size(), 3u);
  EXPECT_DOUBLE_EQ(jaw.keys()[2].time, 3.5);
  EXPECT_DOUBLE_EQ(jaw.keys()[2].value, 1.0);
  EXPECT_EQ(jaw.keys()[2].interpolation, Interpolation::Linear);
  // The pasted keys are the new selection.
  EXPECT_EQ(view.selectedKeys(), (std::vector<KeyRef>{{"brow", 2}, {"brow", 3}, {"jaw", 2}}));
}

TEST_F(CurveViewTest, SetInterpolationAndHandleTypeOfTheSelection)
{
  view.setSelectedKeys({{"jaw", 0}});
  view.setSelectedInterpolation(Interpolation::Constant);
  ASSERT_EQ(edits.size(), 1u);
  EXPECT_EQ(keyOf("jaw", 0).interpolation, Interpolation::Constant);
  EXPECT_EQ(view.currentClip().curves.at("jaw").evaluate(0.9), 0.0); // held, not ramped
  EXPECT_EQ(keyOf("jaw", 1).interpolation, Interpolation::Linear);   // unselected: unchanged

  view.setSelectedKeys({{"brow", 0}, {"brow", 1}});
  view.setSelectedHandleType(HandleType::Free);
  ASSERT_EQ(edits.size(), 2u);
  EXPECT_EQ(keyOf("brow", 0).handle, HandleType::Free);
  EXPECT_EQ(keyOf("brow", 1).handle, HandleType::Free);
  EXPECT_EQ(edits.back().action, "Set handle type");
}

TEST_F(CurveViewTest, DraggingAnOutHandleSetsItsSlopeAndMakesTheKeyFree)
{
  view.setSelectedKeys({{"brow", 0}}); // (0.5, 0.5), AutoClamped, flat (an extremum's neighbour)
  const Key before = keyOf("brow", 0);
  const auto knob = view.handlePosition({"brow", 0}, TangentSide::Out);
  ASSERT_TRUE(knob.has_value());
  EXPECT_NEAR(knob->x(), 0.5 + 1.0 / 3, 1e-12); // a third of the segment to the next key
  const QPointF from = view.viewToScreen(*knob);
  const QPointF to = from + QPointF(0, -80); // 0.2 up at the same time
  drag(from, to);
  ASSERT_FALSE(edits.empty());
  const Key& k = keyOf("brow", 0);
  const QPointF mouse = view.screenToView(to);
  EXPECT_NEAR(k.outSlope, (mouse.y() - 0.5) / (mouse.x() - 0.5), 1e-9);
  EXPECT_NEAR(k.outSlope, 0.2 / (1.0 / 3) + before.outSlope, 1e-9);
  EXPECT_EQ(k.handle, HandleType::Free);
  EXPECT_EQ(k.inSlope, before.inSlope);
  EXPECT_EQ(k.time, before.time); // the key itself did not move
  EXPECT_EQ(k.value, before.value);
  EXPECT_EQ(edits.back().action, "Move handle");
}

TEST_F(CurveViewTest, DraggingAnAlignedKeysInHandleKeepsBothSlopesEqual)
{
  view.setSelectedKeys({{"brow", 1}});
  view.setSelectedHandleType(HandleType::Aligned);
  const auto knob = view.handlePosition({"brow", 1}, TangentSide::In);
  ASSERT_TRUE(knob.has_value());
  const QPointF from = view.viewToScreen(*knob);
  drag(from, from + QPointF(0, 60)); // down on the left: a rising slope
  const Key& k = keyOf("brow", 1);
  EXPECT_EQ(k.handle, HandleType::Aligned);
  EXPECT_GT(k.inSlope, 0.4);
  EXPECT_EQ(k.inSlope, k.outSlope);
}

TEST_F(CurveViewTest, SetClipKeepsTheSelectionWhereKeysStillExist)
{
  view.setSelectedKeys({{"jaw", 1}, {"brow", 1}});
  Clip smaller = testClip();
  smaller.curves["brow"].removeKey(1);
  view.setClip(smaller);
  EXPECT_EQ(view.selectedKeys(), (std::vector<KeyRef>{{"jaw", 1}}));
}

TEST_F(CurveViewTest, InsertKeyAtThePlayheadUsesTheCurvesValue)
{
  view.setPlayhead(0.5);
  view.setActiveCurves({"jaw"});
  view.insertKeysOnTargetCurves();
  ASSERT_EQ(edits.size(), 1u);
  const Curve& jaw = view.currentClip().curves.at("jaw");
  ASSERT_EQ(jaw.size(), 3u);
  EXPECT_EQ(jaw.keys()[1].time, 0.5);
  EXPECT_DOUBLE_EQ(jaw.keys()[1].value, 0.5);
  EXPECT_EQ(view.currentClip().curves.at("brow").size(), 2u); // not a target
  view.insertKeyAtPlayhead("head_y", 12.5);                   // a new curve
  EXPECT_EQ(view.currentClip().curves.at("head_y").keys().at(0).value, 12.5);
}

TEST_F(CurveViewTest, TargetExtrapolationIsEmitted)
{
  view.setActiveCurves({"brow"});
  view.setTargetExtrapolation(Extrapolation::Linear, Extrapolation::Cycle);
  ASSERT_EQ(edits.size(), 1u);
  EXPECT_EQ(keyOf("brow", 0).time, 0.5);
  EXPECT_EQ(view.currentClip().curves.at("brow").postExtrapolation(), Extrapolation::Cycle);
  EXPECT_EQ(view.currentClip().curves.at("brow").preExtrapolation(), Extrapolation::Linear);
  EXPECT_EQ(view.currentClip().curves.at("jaw").postExtrapolation(), Extrapolation::Constant);
}

TEST_F(CurveViewTest, KeyboardSelectAllAndFrame)
{
  view.setFocus();
  QTest::keyClick(&view, Qt::Key_A);
  EXPECT_EQ(view.selectedKeys().size(), 4u);
  QTest::keyClick(&view, Qt::Key_A, Qt::AltModifier);
  EXPECT_TRUE(view.selectedKeys().empty());
  view.setSelectedKeys({{"brow", 1}});
  QTest::keyClick(&view, Qt::Key_F); // frames the one key (1.5, 0.2)
  EXPECT_TRUE(view.visibleRange().contains(QPointF(1.5, 0.2)));
  EXPECT_LE(view.visibleRange().width(), 1.2);
  view.setVisibleRange(10, 11, 10, 11);
  QTest::keyClick(&view, Qt::Key_Home);
  const QRectF r = view.visibleRange();
  EXPECT_LT(r.left(), 0.0);
  EXPECT_GT(r.right(), 1.5);
  EXPECT_LT(r.top(), 0.0); // top() is the smallest value
  EXPECT_GT(r.bottom(), 1.0);
}

TEST_F(CurveViewTest, WheelZoomsAboutTheCursorAndCtrlZoomsValuesOnly)
{
  const QPointF cursor = view.viewToScreen({0.5, 0.25});
  auto wheel = [&](int delta, Qt::KeyboardModifiers mods) {
    QWheelEvent event(cursor, view.mapToGlobal(cursor), QPoint(), QPoint(0, delta), Qt::NoButton, mods,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(&view, &event);
  };
  wheel(120, Qt::NoModifier); // in
  QRectF r = view.visibleRange();
  EXPECT_LT(r.width(), 2.0);
  EXPECT_LT(r.height(), 1.0);
  const QPointF under = view.screenToView(cursor); // the point under the cursor stays put
  EXPECT_NEAR(under.x(), 0.5, 1e-12);
  EXPECT_NEAR(under.y(), 0.25, 1e-12);
  const double width = r.width();
  wheel(-120, Qt::ControlModifier); // out, values only
  r = view.visibleRange();
  EXPECT_NEAR(r.width(), width, 1e-12);
  EXPECT_GT(r.height(), 0.9);
}

TEST_F(CurveViewTest, MiddleDragPansWithoutEditing)
{
  const QPointF from(400, 200), to(441.1, 240);
  send(&view, QEvent::MouseButtonPress, from, Qt::MiddleButton, Qt::MiddleButton, Qt::NoModifier);
  send(&view, QEvent::MouseMove, to, Qt::NoButton, Qt::MiddleButton, Qt::NoModifier);
  send(&view, QEvent::MouseButtonRelease, to, Qt::MiddleButton, Qt::NoButton, Qt::NoModifier);
  const QRectF r = view.visibleRange();
  EXPECT_NEAR(r.left(), -0.1, 1e-9); // content follows the mouse: 0.1 s right, 0.1 down
  EXPECT_NEAR(r.top(), 0.1, 1e-9);
  EXPECT_NEAR(r.width(), 2.0, 1e-9);
  EXPECT_TRUE(edits.empty());
}

TEST_F(CurveViewTest, ClickInTheRulerRequestsThePlayhead)
{
  double requested = -1;
  QObject::connect(&view, &CurveView::playheadRequested, [&](double t) { requested = t; });
  QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier,
                    QPoint(static_cast<int>(view.viewToScreen({0.73, 0}).x()), 10));
  EXPECT_DOUBLE_EQ(requested, 0.7); // snapped to the 10 fps frame
  EXPECT_TRUE(edits.empty());
}

TEST(TimelineWidget, ClickAndDragRequestThePlayheadOnFrames)
{
  mien::gui::TimelineWidget timeline;
  timeline.resize(600, 40);
  timeline.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&timeline));
  timeline.setClip(testClip());
  EXPECT_EQ(timeline.shownEnd(), 1.5);
  std::vector<double> requested;
  QObject::connect(&timeline, &mien::gui::TimelineWidget::playheadRequested, [&](double t) { requested.push_back(t); });
  QTest::mouseClick(&timeline, Qt::LeftButton, Qt::NoModifier, QPoint(static_cast<int>(timeline.timeToX(0.73)), 20));
  ASSERT_EQ(requested.size(), 1u);
  EXPECT_DOUBLE_EQ(requested[0], 0.7);
  send(&timeline, QEvent::MouseMove, QPointF(timeline.timeToX(1.28), 20), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  ASSERT_EQ(requested.size(), 2u);
  EXPECT_DOUBLE_EQ(requested[1], 1.3);
  EXPECT_NEAR(timeline.xToTime(timeline.timeToX(0.42)), 0.42, 1e-12);
}

TEST(TransportBar, ReportsUserActionsButNotProgrammaticState)
{
  mien::gui::TransportBar bar;
  std::vector<bool> played;
  QObject::connect(&bar, &mien::gui::TransportBar::playToggled, [&](bool on) { played.push_back(on); });
  bar.setPlaying(true);
  EXPECT_TRUE(played.empty());
  EXPECT_TRUE(bar.isPlaying());
  bar.playButton()->click();
  EXPECT_EQ(played, std::vector<bool>{false});
  bar.setTime(1.5);
  bar.setFps(24);
  EXPECT_TRUE(bar.timeLabel()->text().contains("frame 36")) << bar.timeLabel()->text().toStdString();
}

TEST(CurveEditorPanel, ForwardsEditsAndListsCurvesWithVisibility)
{
  mien::gui::CurveEditorPanel panel;
  panel.resize(900, 500);
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  panel.setClip(testClip());
  ASSERT_EQ(panel.curveList()->topLevelItemCount(), 2);
  int edits = 0, poses = 0;
  QObject::connect(&panel, &mien::gui::CurveEditorPanel::clipEdited,
                   [&](const Clip&, const QString&, int) { ++edits; });
  QObject::connect(&panel, &mien::gui::CurveEditorPanel::keyPoseRequested, [&] { ++poses; });
  panel.curveList()->topLevelItem(1)->setCheckState(0, Qt::Unchecked); // "jaw" (sorted)
  EXPECT_FALSE(panel.curveView()->isCurveVisible("jaw"));
  EXPECT_TRUE(panel.curveView()->isCurveVisible("brow"));
  panel.setPlayhead(0.8);
  panel.insertKeys(); // no list selection, no key selection: every visible curve
  EXPECT_EQ(edits, 1);
  for (QAction* action : panel.toolBar()->actions())
  {
    if (action->text() == "Key pose")
    {
      action->trigger();
    }
  }
  EXPECT_EQ(poses, 1);
}

// Not a pixel comparison (fonts differ between machines): it renders the panel the way a user
// sees it, for people to look at, and checks the graph is dark with coloured curves on it.
TEST(CurveEditorPanel, Screenshot)
{
  mien::gui::CurveEditorPanel panel;
  panel.resize(1100, 560);
  Clip clip;
  clip.name = "Talk";
  clip.fps = 24;
  Curve& jaw = clip.curves["jaw"];
  for (auto [t, v] : {std::pair{0.0, 0.0}, {0.5, 0.8}, {1.0, 0.2}, {1.5, 0.6}, {2.0, 0.0}})
  {
    jaw.insertKey(key(t, v));
  }
  Curve& lid = clip.curves["left_eyelid"];
  for (auto [t, v] : {std::pair{0.25, 0.0}, {1.25, 1.0}, {1.75, 0.3}})
  {
    lid.insertKey(key(t, v, Interpolation::Linear));
  }
  Curve& smile = clip.curves["zygomatic_major_left"];
  smile.insertKey(key(0.2, 0.1));
  smile.insertKey(key(0.8, 0.65));
  smile.insertKey(key(1.2, 0.4));
  smile.setPreExtrapolation(Extrapolation::Cycle);
  smile.setPostExtrapolation(Extrapolation::Cycle);
  panel.setClip(clip);
  panel.setPlayhead(0.9);
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  panel.curveView()->frameAll();
  panel.curveView()->setSelectedKeys({{"jaw", 1}, {"zygomatic_major_left", 1}});
  const QImage image = panel.grab().toImage();
  ASSERT_TRUE(image.save(MIEN_TEST_OUTPUT_DIR "/curve-editor.png"));
  const QPoint graph = panel.curveView()->mapTo(&panel, QPoint(panel.curveView()->width() - 5, 40));
  EXPECT_LT(qGray(image.pixel(graph)), 80); // dark background
  const QPointF keyPixel = panel.curveView()->viewToScreen({0.5, 0.8});
  const QColor selected = image.pixelColor(panel.curveView()->mapTo(&panel, keyPixel.toPoint()));
  EXPECT_GT(selected.red(), 200); // the selected key is drawn orange
  EXPECT_LT(selected.blue(), 100);
}

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  // Listing the tests (gtest_discover_tests, at build time) must work without a display.
  if (GTEST_FLAG_GET(list_tests))
  {
    return RUN_ALL_TESTS();
  }
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
