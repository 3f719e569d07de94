// The workstation end to end, driven by synthesised input under Xvfb: a slider moves the face,
// undo restores it exactly, a muscle handle follows the mouse, keys edited in the curve view
// change the clip, the timeline plays, modes switch without losing edits, and a saved project
// reopens equal.

#include "WindowTest.h"
#include "gui/AnimationPanel.h"
#include "gui/ExpressionComposer.h"
#include "gui/ExpressionLibraryPanel.h"
#include "gui/FaceViewport.h"
#include "gui/HeadDialog.h"
#include "gui/LogPanel.h"
#include "gui/MainWindow.h"
#include "gui/MergeId.h"
#include "gui/MuscleEditor.h"
#include "gui/Playback.h"
#include "gui/curves/CurveEditorPanel.h"
#include "gui/curves/CurveView.h"
#include "model/formats/ProjectFile.h"

#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QListWidget>
#include <QMouseEvent>
#include <QPointer>
#include <QRegularExpression>
#include <QSlider>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

namespace
{

using mien::gui::Mode;

using mien::testing::sendMouse;

// Drags the second key of the jaw curve of clip 0 straight up the curve view, in two moves.
void dragSecondJawKeyUp(mien::gui::AnimationPanel* animation, double pixels)
{
  animation->setClipIndex(0);
  mien::gui::CurveView* view = animation->curves()->curveView();
  view->frameAll();
  mien::testing::settle(50);
  const mien::model::Key key = animation->clip()->curves.at("jaw").keys()[1];
  const QPointF at = view->viewToScreen(QPointF(key.time, key.value));
  sendMouse(view, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
  sendMouse(view, QEvent::MouseMove, at + QPointF(0, -pixels / 3), Qt::NoButton, Qt::LeftButton);
  sendMouse(view, QEvent::MouseMove, at + QPointF(0, -pixels), Qt::NoButton, Qt::LeftButton);
  sendMouse(view, QEvent::MouseButtonRelease, at + QPointF(0, -pixels), Qt::LeftButton, Qt::NoButton);
}

class Workstation : public mien::testing::WindowTest
{
};

TEST_F(Workstation, OpensOnTheDefaultFaceAndDrawsIt)
{
  EXPECT_GT(session().face().mesh.vertexCount(), 10000);
  EXPECT_EQ(session().face().rig.muscles.size(), 38u); // docs/default-face.md
  const QImage frame = window->viewport()->grabFramebuffer();
  // The middle of the view is mostly lit skin (warm), not the grey-blue background.
  int skin = 0;
  int total = 0;
  for (int y = frame.height() / 3; y < 2 * frame.height() / 3; y += 4)
  {
    for (int x = frame.width() / 3; x < 2 * frame.width() / 3; x += 4, ++total)
    {
      const QColor c = frame.pixelColor(x, y);
      skin += c.red() > c.blue() + 30 ? 1 : 0;
    }
  }
  EXPECT_GT(skin, total / 2) << skin << " of " << total << " pixels are skin";
  EXPECT_FALSE(window->isWindowModified());
}

// File ▸ New head…: the dialog's fields hold the table's parameters, within their ranges; the
// new document is the head the generator makes of them, and the next dialog starts from them.
TEST_F(Workstation, ANewHeadIsGeneratedFromTheDialogsParameters)
{
  mien::gui::HeadDialog dialog(mien::model::HeadParameters{}, window.get());
  QDoubleSpinBox* age = dialog.field("age");
  QDoubleSpinBox* build = dialog.field("build");
  ASSERT_TRUE(age && build && dialog.field("nose_width"));
  EXPECT_EQ(age->minimum(), -1.0);
  EXPECT_EQ(age->maximum(), 1.0);
  age->setValue(3.0); // clamped to the range, as typing it would be
  build->setValue(-0.5);
  dialog.show();
  mien::testing::settle(50);
  dialog.grab().save(MIEN_TEST_OUTPUT_DIR "/head-dialog.png"); // left to look at
  dialog.hide();
  const mien::model::HeadParameters p = dialog.parameters();
  EXPECT_FLOAT_EQ(p.age, 1.0f);
  EXPECT_FLOAT_EQ(p.build, -0.5f);
  window->newDocument(p);
  const mien::model::Face expected = mien::model::generateHead(p);
  ASSERT_EQ(session().face().mesh.vertexCount(), expected.mesh.vertexCount());
  EXPECT_EQ(session().face().mesh.restPositions(), expected.mesh.restPositions());
  EXPECT_EQ(session().face().rig.muscles.size(), 38u);
  EXPECT_FALSE(window->isWindowModified());
  EXPECT_TRUE(window->log()->toPlainText().contains("New document on a head with age=1, build=-0.5"))
    << window->log()->toPlainText().toStdString();
}

// The Pivots page's neck fade: off makes the whole head turn rigidly, one undo step; a top below
// the bottom is refused (the fields go back); new heights are one step each.
TEST_F(Workstation, TheNeckFadeIsEditedOnThePivotsPage)
{
  auto* fade = window->findChild<QCheckBox*>("neckFade");
  auto* top = window->findChild<QDoubleSpinBox*>("neckFadeTop");
  auto* bottom = window->findChild<QDoubleSpinBox*>("neckFadeBottom");
  ASSERT_TRUE(fade && top && bottom);
  const mien::model::NeckFade original = *session().face().rig.neckFade;
  EXPECT_TRUE(fade->isChecked());
  EXPECT_FLOAT_EQ(static_cast<float>(top->value()), original.top);
  fade->setChecked(false);
  EXPECT_FALSE(session().face().rig.neckFade);
  EXPECT_EQ(session().undoStack()->count(), 1);
  session().undoStack()->undo();
  ASSERT_TRUE(session().face().rig.neckFade);
  EXPECT_EQ(*session().face().rig.neckFade, original);
  EXPECT_TRUE(fade->isChecked());
  top->setValue(original.bottom - 10.0); // below the bottom: refused
  EXPECT_EQ(*session().face().rig.neckFade, original);
  EXPECT_FLOAT_EQ(static_cast<float>(top->value()), original.top);
  top->setValue(original.top + 5.0);
  EXPECT_FLOAT_EQ(session().face().rig.neckFade->top, original.top + 5.0f);
  fade->parentWidget()->grab().save(MIEN_TEST_OUTPUT_DIR "/pivots-page.png"); // left to look at
}

TEST_F(Workstation, ASliderMovesTheFaceAndUndoRestoresItExactly)
{
  const Eigen::Matrix3Xf rest = window->viewport()->posed().positions;
  QSlider* slider = window->composer()->slider("Left_Zygomatic_Major");
  ASSERT_NE(slider, nullptr);
  // A sweep: press, several moves, release (the way a user drags).
  slider->setSliderDown(true);
  for (int v = 100; v <= 600; v += 100)
  {
    slider->setValue(v);
  }
  slider->setSliderDown(false);
  const Eigen::Matrix3Xf smiling = window->viewport()->posed().positions;
  EXPECT_GT((smiling - rest).cwiseAbs().maxCoeff(), 1e-3f) << "the zygomatic pulls the mouth corner";
  // Linked pair: the right side moved too, mirrored.
  EXPECT_FLOAT_EQ(session().pose().values.at("Right_Zygomatic_Major"),
                  session().pose().values.at("Left_Zygomatic_Major"));
  EXPECT_EQ(session().undoStack()->count(), 1) << "one sweep is one undo step";
  EXPECT_TRUE(window->isWindowModified());

  session().undoStack()->undo();
  EXPECT_TRUE(session().pose().values.empty());
  EXPECT_EQ(window->viewport()->posed().positions, rest) << "undo restores every point exactly";
  EXPECT_EQ(slider->value(), slider->minimum());
  session().undoStack()->redo();
  EXPECT_EQ(window->viewport()->posed().positions, smiling);
}

TEST_F(Workstation, DraggingAMuscleHeadMovesItAndIsOneUndoStep)
{
  mien::gui::FaceViewport* viewport = window->viewport();
  window->muscleEditor()->selectMuscle(0);
  viewport->setTool(mien::gui::FaceViewport::Tool::Muscles);
  mien::testing::settle(100);
  const mien::model::LinearMuscle before = session().face().rig.muscles[0];
  const mien::model::LinearMuscle partnerBefore = session().face().rig.muscles[1];
  const QPointF head = viewport->project(before.head);
  ASSERT_TRUE(viewport->rect().contains(head.toPoint()));
  sendMouse(viewport, QEvent::MouseButtonPress, head, Qt::LeftButton, Qt::LeftButton);
  for (int step = 1; step <= 5; ++step)
  {
    sendMouse(viewport, QEvent::MouseMove, head + QPointF(0, -4.0 * step), Qt::NoButton, Qt::LeftButton);
  }
  sendMouse(viewport, QEvent::MouseButtonRelease, head + QPointF(0, -20), Qt::LeftButton, Qt::NoButton);
  const mien::model::LinearMuscle after = session().face().rig.muscles[0];
  // Left to look at: the selected muscle's zone, fall-off rings and handles, and the pivots.
  viewport->grabFramebuffer().save(MIEN_TEST_OUTPUT_DIR "/muscle-handles.png");
  EXPECT_GT(after.head.y(), before.head.y() + 1e-3f) << "dragged up the screen";
  EXPECT_EQ(after.tail, before.tail);
  // Symmetric editing (on by default) moved the partner to the mirrored place.
  const mien::model::LinearMuscle partner = session().face().rig.muscles[1];
  EXPECT_NE(partner.head, partnerBefore.head);
  EXPECT_FLOAT_EQ(partner.head.x(), -after.head.x());
  EXPECT_FLOAT_EQ(partner.head.y(), after.head.y());
  EXPECT_EQ(session().undoStack()->count(), 1);
  EXPECT_TRUE(session().undoStack()->undoText().startsWith("Move"));
  session().undoStack()->undo();
  EXPECT_EQ(session().face().rig.muscles[0], before);
  EXPECT_EQ(session().face().rig.muscles[1], partnerBefore);
}

TEST_F(Workstation, KeysMovedInTheCurveViewChangeTheClip)
{
  mien::gui::AnimationPanel* animation = window->animation();
  animation->setClipIndex(0);
  const mien::model::Clip before = *animation->clip();
  // The jaw curve's second key, dragged up.
  const auto& jaw = before.curves.at("jaw");
  ASSERT_GE(jaw.size(), 2u);
  const mien::model::Key key = jaw.keys()[1];
  dragSecondJawKeyUp(animation, 30);
  const mien::model::Clip& after = *animation->clip();
  EXPECT_GT(after.curves.at("jaw").keys()[1].value, key.value);
  EXPECT_DOUBLE_EQ(after.curves.at("jaw").keys()[1].time, key.time) << "a vertical drag keeps the time";
  EXPECT_EQ(session().undoStack()->count(), 1) << "one drag, one undo step";
  session().undoStack()->undo();
  EXPECT_EQ(*animation->clip(), before);
}

TEST_F(Workstation, AnimationModeAutoKeysAndThePlayheadDrivesTheFace)
{
  window->setMode(Mode::Animation);
  window->animation()->newClip();
  const int clip = window->animation()->clipIndex();
  window->playback()->seek(0.0);
  window->composer()->field("jaw")->setValue(4.0);
  window->playback()->seek(1.0);
  window->composer()->field("jaw")->setValue(20.0);
  const mien::model::Clip& keyed = session().document().clips[static_cast<size_t>(clip)];
  ASSERT_EQ(keyed.curves.count("jaw"), 1u);
  EXPECT_EQ(keyed.curves.at("jaw").size(), 2u);
  EXPECT_TRUE(session().pose().values.empty()) << "animation edits key the clip, not the pose";

  window->playback()->seek(0.5);
  const float halfway = window->shownValues()[static_cast<size_t>(*session().primitives().find("jaw"))];
  EXPECT_GT(halfway, 5.0f);
  EXPECT_LT(halfway, 19.0f);
  EXPECT_NEAR(window->composer()->field("jaw")->value(), halfway, 1e-3);
}

TEST_F(Workstation, PlaybackAdvancesFrameByFrameAndLoops)
{
  window->setMode(Mode::Animation);
  window->animation()->setClipIndex(0);
  mien::gui::Playback* playback = window->playback();
  playback->seek(0.0);
  const double fps = playback->fps();
  std::vector<Eigen::Matrix3Xf> frames;
  for (int i = 0; i < 10; ++i)
  {
    playback->step();
    frames.push_back(window->viewport()->posed().positions);
  }
  EXPECT_NEAR(playback->time(), 10.0 / fps, 1e-9);
  EXPECT_NE(frames.front(), frames.back()) << "the Talk clip moves the jaw";
  playback->setLooping(true);
  playback->seek(playback->end());
  playback->step();
  EXPECT_DOUBLE_EQ(playback->time(), playback->start()) << "looping wraps to the start";
  // Real-time play for a moment: the clock runs by the wall clock and the face is redrawn.
  playback->seek(0.0);
  const int drawn = window->viewport()->framesDrawn();
  QElapsedTimer wall;
  wall.start();
  playback->play();
  EXPECT_TRUE(playback->playing());
  // Until the clock has run past 0.1 s (a loaded machine delivers the timer late; a clock that
  // does not run fails after 5 s).
  while (playback->time() <= 0.1 && wall.elapsed() < 5000)
  {
    mien::testing::settle(20);
  }
  const double played = playback->time();
  const double elapsed = static_cast<double>(wall.elapsed()) / 1000.0;
  playback->pause();
  EXPECT_FALSE(playback->playing());
  // The clock follows the wall clock (to a frame), however slowly frames are drawn.
  EXPECT_GT(played, 0.1);
  EXPECT_LE(played, std::min(elapsed, playback->end()) + 1.0 / fps + 1e-9);
  EXPECT_GT(window->viewport()->framesDrawn(), drawn);
}

TEST_F(Workstation, SwitchingModesNeverLosesEdits)
{
  session().setPrimitive("jaw", 12.0f);
  const mien::model::Expression pose = session().pose();
  window->setMode(Mode::Random);
  window->proposeRandom();
  const mien::model::PrimitiveValues proposal = window->shownValues();
  EXPECT_NE(proposal, session().poseValues()) << "random mode shows its proposal";
  const int libraryBefore = session().document().library.size();
  window->keepRandom();
  EXPECT_EQ(session().document().library.size(), libraryBefore + 1);
  window->setMode(Mode::Animation);
  window->setMode(Mode::Adjust);
  EXPECT_EQ(session().pose(), pose);
  EXPECT_EQ(window->shownValues(), session().poseValues());
}

TEST_F(Workstation, LibraryApplyAndNewFromCurrent)
{
  window->applyExpression("Happiness");
  const mien::model::Expression* happiness = session().document().library.find("Happiness");
  ASSERT_NE(happiness, nullptr);
  EXPECT_EQ(session().poseValues(), mien::model::toValues(*happiness, session().primitives()));
  window->library()->newFromCurrent("My smile");
  const mien::model::Expression* mine = session().document().library.find("My smile");
  ASSERT_NE(mine, nullptr);
  EXPECT_EQ(mien::model::toValues(*mine, session().primitives()), session().poseValues());
  window->library()->select("My smile");
  window->library()->renameSelected("Happiness"); // taken: refused, nothing changes
  EXPECT_NE(session().document().library.find("My smile"), nullptr);
  session().undoStack()->undo(); // the new expression
  EXPECT_EQ(session().document().library.find("My smile"), nullptr);
}

TEST_F(Workstation, SaveReopenCompare)
{
  QTemporaryDir dir;
  session().setPrimitive("jaw", 7.5f);
  window->muscleEditor()->selectMuscle(2);
  window->muscleEditor()->renameMuscle("Left_Depressor");
  const std::filesystem::path path = dir.filePath("face.mien").toStdString();
  ASSERT_TRUE(window->saveTo(path));
  EXPECT_FALSE(window->isWindowModified());
  const mien::model::Document saved = session().document();
  EXPECT_TRUE(window->openFile(path));
  EXPECT_EQ(session().document(), saved);
  EXPECT_EQ(session().face().rig.muscles[2].name, "Left_Depressor");
  EXPECT_EQ(session().undoStack()->count(), 0) << "a reopened document starts a fresh history";
}

TEST_F(Workstation, ABadFileIsReportedAndTheDocumentStays)
{
  QTemporaryDir dir;
  const QString path = dir.filePath("broken.mien");
  QFile file(path);
  ASSERT_TRUE(file.open(QIODevice::WriteOnly));
  file.write("{\"format\": \"mien\", \"version\": 1, \"mesh\": 5}");
  file.close();
  session().setPrimitive("jaw", 3.0f);
  const mien::model::Document before = session().document();
  EXPECT_FALSE(window->openFile(path.toStdString()));
  EXPECT_EQ(session().document(), before);
  EXPECT_FLOAT_EQ(session().pose().values.at("jaw"), 3.0f);
  EXPECT_GE(window->log()->warningCount(), 1);
  EXPECT_TRUE(window->log()->toPlainText().contains("broken.mien"));
}

TEST_F(Workstation, RenamingAMuscleRenamesItsReferencesInOneStep)
{
  window->applyExpression("Happiness");
  const int steps = session().undoStack()->count();
  window->muscleEditor()->selectMuscle(0);
  window->muscleEditor()->renameMuscle("Left_Smile");
  EXPECT_EQ(session().undoStack()->count(), steps + 1);
  EXPECT_EQ(session().face().rig.muscles[1].mirror, "Left_Smile");
  EXPECT_EQ(session().pose().values.count("Left_Zygomatic_Major"), 0u);
  EXPECT_GT(session().pose().values.at("Left_Smile"), 0.0f);
  EXPECT_GT(session().document().library.find("Happiness")->values.at("Left_Smile"), 0.0f);
  session().undoStack()->undo();
  EXPECT_EQ(session().face().rig.muscles[0].name, "Left_Zygomatic_Major");
  EXPECT_GT(session().document().library.find("Happiness")->values.at("Left_Zygomatic_Major"), 0.0f);
}

// The muscle hold is offered in the tag brush; painted where the smile pulls the cheek, the view
// shows the cheek held back at once (the same pose, the same evaluator), and undo lets it go.
TEST_F(Workstation, PaintingTheMuscleHoldHoldsTheSkinThereAgainstTheMuscles)
{
  window->applyExpression("Happiness");
  mien::gui::FaceViewport* viewport = window->viewport();
  viewport->setTool(mien::gui::FaceViewport::Tool::TagBrush);
  QComboBox* tag = window->findChild<QComboBox*>("activeTag");
  ASSERT_NE(tag, nullptr);
  ASSERT_GE(tag->findText(mien::model::tagnames::muscleHold), 0) << "offered with the jaw's and lids' tags";
  tag->setCurrentText(mien::model::tagnames::muscleHold);
  // The skin vertex the smile moves most, and where it is on the screen.
  const Eigen::Matrix3Xf& rest = session().face().mesh.restPositions();
  const Eigen::Matrix3Xf smiling = viewport->posed().positions;
  int most = 0;
  for (int v = 0; v < rest.cols(); ++v)
  {
    most = (smiling.col(v) - rest.col(v)).norm() > (smiling.col(most) - rest.col(most)).norm() ? v : most;
  }
  const float moved = (smiling.col(most) - rest.col(most)).norm();
  ASSERT_GT(moved, 1.0f);
  const QPointF at = viewport->project(smiling.col(most));
  ASSERT_TRUE(viewport->rect().contains(at.toPoint()));
  for (int stroke = 0; stroke < 4; ++stroke) // strokes build the weight up towards 1
  {
    sendMouse(viewport, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
    sendMouse(viewport, QEvent::MouseMove, at + QPointF(1, 0), Qt::NoButton, Qt::LeftButton);
    sendMouse(viewport, QEvent::MouseButtonRelease, at + QPointF(1, 0), Qt::LeftButton, Qt::NoButton);
  }
  const mien::model::Tag* hold = session().face().tags.find(mien::model::tagnames::muscleHold);
  ASSERT_NE(hold, nullptr);
  const auto entry = std::find(hold->vertices.begin(), hold->vertices.end(), most);
  ASSERT_NE(entry, hold->vertices.end()) << "the brush reached the vertex it was put on";
  const float w = hold->weights[static_cast<size_t>(entry - hold->vertices.begin())];
  ASSERT_GT(w, 0.2f);
  const float held = (viewport->posed().positions.col(most) - rest.col(most)).norm();
  EXPECT_NEAR(held, (1.0f - w) * moved, 0.05f * moved) << "weight " << w;
  while (session().undoStack()->canUndo() && session().face().tags.find(mien::model::tagnames::muscleHold) != nullptr)
  {
    session().undoStack()->undo();
  }
  EXPECT_NEAR((viewport->posed().positions.col(most) - rest.col(most)).norm(), moved, 1e-4f * moved);
}

TEST_F(Workstation, PaintingATagChangesItsWeights)
{
  mien::gui::FaceViewport* viewport = window->viewport();
  viewport->setTool(mien::gui::FaceViewport::Tool::TagBrush);
  const mien::model::TagSet before = session().face().tags;
  // Paint a new tag at the middle of the face.
  window->findChild<QComboBox*>("activeTag")->setCurrentText("cheek");
  const QPointF centre(viewport->width() / 2.0, viewport->height() / 2.0);
  sendMouse(viewport, QEvent::MouseButtonPress, centre, Qt::LeftButton, Qt::LeftButton);
  sendMouse(viewport, QEvent::MouseMove, centre + QPointF(10, 0), Qt::NoButton, Qt::LeftButton);
  sendMouse(viewport, QEvent::MouseButtonRelease, centre + QPointF(10, 0), Qt::LeftButton, Qt::NoButton);
  const mien::model::Tag* cheek = session().face().tags.find("cheek");
  ASSERT_NE(cheek, nullptr);
  EXPECT_GT(cheek->vertices.size(), 5u);
  for (const float w : cheek->weights)
  {
    EXPECT_GT(w, 0.0f);
    EXPECT_LE(w, 1.0f);
  }
  EXPECT_EQ(session().undoStack()->count(), 1) << "one stroke, one undo step";
  session().undoStack()->undo();
  EXPECT_EQ(session().face().tags, before);
}

} // namespace

namespace
{

TEST_F(Workstation, DraggingTheJawHingeMovesItInTheViewPlane)
{
  mien::gui::FaceViewport* viewport = window->viewport();
  viewport->setTool(mien::gui::FaceViewport::Tool::Muscles);
  mien::testing::settle(100);
  const mien::model::Rig before = session().face().rig;
  const QPointF hinge = viewport->project(before.jaw.pivot);
  ASSERT_TRUE(viewport->rect().contains(hinge.toPoint()));
  sendMouse(viewport, QEvent::MouseButtonPress, hinge, Qt::LeftButton, Qt::LeftButton);
  sendMouse(viewport, QEvent::MouseMove, hinge + QPointF(0, 10), Qt::NoButton, Qt::LeftButton);
  sendMouse(viewport, QEvent::MouseMove, hinge + QPointF(0, 20), Qt::NoButton, Qt::LeftButton);
  sendMouse(viewport, QEvent::MouseButtonRelease, hinge + QPointF(0, 20), Qt::LeftButton, Qt::NoButton);
  const mien::model::Rig& after = session().face().rig;
  EXPECT_LT(after.jaw.pivot.y(), before.jaw.pivot.y()) << "dragged down the screen (front view)";
  EXPECT_NEAR(after.jaw.pivot.z(), before.jaw.pivot.z(), 1e-4f) << "in the view plane";
  EXPECT_EQ(after.muscles, before.muscles);
  EXPECT_EQ(session().undoStack()->count(), 1);
}

} // namespace

namespace
{

TEST_F(Workstation, KeysAddedInTheCurveViewLandInTheClipAsOneStep)
{
  mien::gui::AnimationPanel* animation = window->animation();
  animation->setClipIndex(0);
  const mien::model::Clip before = *animation->clip();
  const size_t jawKeys = before.curves.at("jaw").size();
  window->playback()->seek(0.9); // between the Talk clip's keys
  mien::gui::CurveView* view = animation->curves()->curveView();
  view->insertKeyAtPlayhead("jaw", 7.0);
  const mien::model::Curve& jaw = animation->clip()->curves.at("jaw");
  ASSERT_EQ(jaw.size(), jawKeys + 1);
  bool found = false;
  for (const mien::model::Key& k : jaw.keys())
  {
    found = found || (std::fabs(k.time - 0.9) < 1e-9 && k.value == 7.0);
  }
  EXPECT_TRUE(found) << "a key at the playhead with the given value";
  EXPECT_EQ(session().undoStack()->count(), 1);
  // Key the whole pose: every animated primitive gets a key at the playhead.
  window->playback()->seek(0.5);
  animation->keyPose();
  for (const auto& [name, curve] : animation->clip()->curves)
  {
    bool atPlayhead = false;
    for (const mien::model::Key& k : curve.keys())
    {
      atPlayhead = atPlayhead || std::fabs(k.time - 0.5) < 1e-9;
    }
    EXPECT_TRUE(atPlayhead) << name;
  }
  session().undoStack()->undo();
  session().undoStack()->undo();
  EXPECT_EQ(*animation->clip(), before);
}

// Two gestures in two docks are two undo steps: the curve view's drags and the composer's sweeps
// take their merge ids from one generator (they once had a counter each, both starting at 1, and
// the first sweep after the first key drag merged into it).
TEST_F(Workstation, ACurveDragThenASliderSweepInAnimationModeAreTwoUndoSteps)
{
  window->setMode(Mode::Animation);
  mien::gui::AnimationPanel* animation = window->animation();
  animation->setClipIndex(0);
  const mien::model::Clip before = *animation->clip();
  dragSecondJawKeyUp(animation, 30);
  const mien::model::Clip dragged = *animation->clip();
  ASSERT_NE(dragged, before);
  ASSERT_EQ(session().undoStack()->count(), 1);

  QSlider* slider = window->composer()->slider("Left_Zygomatic_Major");
  slider->setSliderDown(true); // as a press does: a new sweep
  for (int v = 100; v <= 400; v += 100)
  {
    slider->setValue(v);
  }
  slider->setSliderDown(false);
  ASSERT_NE(*animation->clip(), dragged) << "the sweep keyed the clip";
  EXPECT_EQ(session().undoStack()->count(), 2) << "a key drag and a slider sweep are two undo steps";
  session().undoStack()->undo();
  EXPECT_EQ(*animation->clip(), dragged) << "the first undo takes back the sweep only";
  session().undoStack()->undo();
  EXPECT_EQ(*animation->clip(), before);
}

// One edit, one evaluation: a step of a handle drag moves the rig, and the face is posed once
// for it; the composer's sliders and the muscle list stay as they are. Adding a muscle (a new
// primitive) rebuilds them.
TEST_F(Workstation, AHandleDragStepPosesTheFaceOnceAndRebuildsNoSlider)
{
  mien::gui::FaceViewport* viewport = window->viewport();
  const QPointer<QSlider> slider = window->composer()->slider("Left_Zygomatic_Major");
  ASSERT_FALSE(slider.isNull());
  const int shown = viewport->posesShown();
  const mien::model::LinearMuscle muscle = session().face().rig.muscles[0];
  const int drag = mien::gui::newMergeId();
  window->muscleEditor()->handleDragged(0, true, muscle.head + Eigen::Vector3f(0, 1e-3f, 0), drag);
  EXPECT_EQ(viewport->posesShown(), shown + 1) << "one pose evaluated for one drag step";
  window->muscleEditor()->handleDragged(0, true, muscle.head + Eigen::Vector3f(0, 2e-3f, 0), drag);
  EXPECT_EQ(viewport->posesShown(), shown + 2);
  EXPECT_FALSE(slider.isNull()) << "a moved handle rebuilds no slider";
  EXPECT_EQ(session().undoStack()->count(), 1);

  window->muscleEditor()->addMuscle();
  EXPECT_EQ(viewport->posesShown(), shown + 3);
  const std::string added = session().face().rig.muscles.back().name;
  EXPECT_NE(window->composer()->slider(added), nullptr) << "a new muscle gets its slider";
  EXPECT_TRUE(slider.isNull()) << "the sliders were rebuilt for the new set of primitives";
}

TEST_F(Workstation, TheComposerReadsOutTheActionUnitsOfThePose)
{
  EXPECT_TRUE(window->composer()->readout().startsWith("FACS neutral")) << window->composer()->readout().toStdString();
  const mien::model::PrimitiveSet set(session().face().rig);
  session().setPoseValues(mien::model::toValues(*session().document().library.find("Happiness"), set), "smile");
  mien::testing::settle(50);
  const QString readout = window->composer()->readout();
  // A Duchenne smile: the cheek raiser (orbicularis oculi) and the lip-corner puller.
  EXPECT_TRUE(readout.contains(QRegularExpression("^FACS AU([0-9]+\\+)*6\\+12"))) << readout.toStdString();
  EXPECT_TRUE(readout.contains("ARKit ") && readout.contains("mouthSmile")) << readout.toStdString();
}

} // namespace
