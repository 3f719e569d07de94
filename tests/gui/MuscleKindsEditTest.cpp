// The muscle editor with every muscle kind, driven as a user would under Xvfb: a sphincter's
// axis dragged in the view, a sheet added, edited in its fields, refused when a field makes it a
// shape the formulas cannot use, mirrored and deleted — each one undo step, all undone exactly.

#include "WindowTest.h"
#include "gui/FaceViewport.h"
#include "gui/MainWindow.h"
#include "gui/MuscleEditor.h"
#include "model/rig/LinearMuscle.h"
#include "model/rig/MuscleShapes.h"

#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTableWidget>

#include <functional>

namespace
{

using mien::gui::FaceViewport;
using namespace mien::model;

using mien::testing::sendMouse;

// Presses on `from`, moves to `to` in five steps and releases there.
void drag(QWidget* w, QPointF from, QPointF to)
{
  sendMouse(w, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
  for (int step = 1; step <= 5; ++step)
  {
    sendMouse(w, QEvent::MouseMove, from + (to - from) * (step / 5.0), Qt::NoButton, Qt::LeftButton);
  }
  sendMouse(w, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
}

Eigen::Vector3f handleOf(const Muscle& m, MuscleHandle role)
{
  for (const MuscleHandlePoint& h : muscleHandles(m))
  {
    if (h.role == role)
    {
      return h.position;
    }
  }
  ADD_FAILURE() << "no handle " << muscleHandleName(role) << " on " << m.name;
  return Eigen::Vector3f::Zero();
}

class MuscleKindsEditing : public mien::testing::WindowTest
{
protected:
  const Rig& rig() { return session().face().rig; }
  template <typename T>
  T* field(const char* name)
  {
    T* w = window->muscleEditor()->findChild<T*>(name);
    EXPECT_NE(w, nullptr) << name;
    return w;
  }

  // One of the linear kind's eases (`ease`, shown in the editor's field `fieldName`) of the pair
  // `left` and `right`, as a user edits it: the field shows the rig's value, setting it to `value`
  // sets both sides in one undo step, `check(before, muscle)` then tests what it changed in the
  // muscle's pull, and undo puts the rig and the field back exactly.
  void editEaseMirroredAndUndo(const char* left, const char* right, const char* fieldName, float Muscle::*ease,
                               float value, const std::function<void(const Rig& before, int muscle)>& check)
  {
    const int muscle = rig().findMuscle(left);
    const int partner = rig().findMuscle(right);
    ASSERT_GE(muscle, 0);
    ASSERT_GE(partner, 0);
    window->muscleEditor()->selectMuscle(muscle);
    const Rig before = rig();
    const int steps = session().undoStack()->count();
    QDoubleSpinBox* box = field<QDoubleSpinBox>(fieldName);
    ASSERT_NE(box, nullptr);
    const double shown = before.muscles[static_cast<size_t>(muscle)].*ease;
    EXPECT_NEAR(box->value(), shown, 1e-6);
    box->setValue(value);
    EXPECT_FLOAT_EQ(rig().muscles[static_cast<size_t>(muscle)].*ease, value);
    EXPECT_FLOAT_EQ(rig().muscles[static_cast<size_t>(partner)].*ease, value) << "symmetric editing";
    EXPECT_EQ(session().undoStack()->count(), steps + 1);
    check(before, muscle);
    session().undoStack()->undo();
    EXPECT_EQ(rig().muscles, before.muscles);
    EXPECT_NEAR(box->value(), shown, 1e-6);
  }
};

// How far the muscle (at full contraction) moves a point.
float displacementOf(const Muscle& m, Eigen::Vector3f p)
{
  const Eigen::Vector3f start = p;
  MuscleKernel(m, 1.0f).displace(p.data());
  return (p - start).norm();
}

TEST_F(MuscleKindsEditing, DraggingASphinctersAxisInTheViewWidensItAndItsPartner)
{
  const int ring = rig().findMuscle("Left_Orbicularis_Oculi");
  const int partner = rig().findMuscle("Right_Orbicularis_Oculi");
  ASSERT_GE(ring, 0);
  ASSERT_GE(partner, 0);
  FaceViewport* viewport = window->viewport();
  window->muscleEditor()->selectMuscle(ring);
  viewport->setTool(FaceViewport::Tool::Muscles);
  mien::testing::settle(100);
  const Rig before = rig();
  const Muscle& muscle = before.muscles[static_cast<size_t>(ring)];
  EXPECT_EQ(window->muscleEditor()->table()->item(ring, 2)->text(), "sphincter");
  const QPointF centre = viewport->project(muscle.sphincter.centre);
  const QPointF axis = viewport->project(handleOf(muscle, MuscleHandle::AxisX));
  ASSERT_TRUE(viewport->rect().contains(axis.toPoint()));
  const QPointF outward = (axis - centre) / std::hypot(axis.x() - centre.x(), axis.y() - centre.y());
  drag(viewport, axis, axis + 15.0 * outward);
  // Left to look at: the selected sphincter's region, rim, depth slab and handles.
  viewport->grabFramebuffer().save(MIEN_TEST_OUTPUT_DIR "/sphincter-handles.png");

  const Muscle& after = rig().muscles[static_cast<size_t>(ring)];
  EXPECT_GT(after.sphincter.semiAxisX, muscle.sphincter.semiAxisX * 1.02f) << "dragged outwards";
  EXPECT_EQ(after.sphincter.semiAxisY, muscle.sphincter.semiAxisY);
  EXPECT_EQ(after.sphincter.centre, muscle.sphincter.centre);
  EXPECT_FALSE(shapeFault(after));
  // Symmetric editing (on by default): the right eye's ring is the mirror image.
  const Muscle& mirrored = rig().muscles[static_cast<size_t>(partner)];
  EXPECT_EQ(mirrored.sphincter.semiAxisX, after.sphincter.semiAxisX);
  EXPECT_EQ(mirrored.sphincter.centre.x(), -after.sphincter.centre.x());
  EXPECT_EQ(session().undoStack()->count(), 1) << "one drag, one undo step";
  EXPECT_TRUE(session().undoStack()->undoText().startsWith("Move"));
  session().undoStack()->undo();
  EXPECT_EQ(rig().muscles, before.muscles);
}

TEST_F(MuscleKindsEditing, ASheetIsAddedEditedRefusedMirroredAndDeletedInUndoSteps)
{
  const Rig before = rig();
  QSignalSpy messages(window->muscleEditor(), &mien::gui::MuscleEditor::message);
  window->muscleEditor()->addMuscle(MuscleKind::Sheet);
  ASSERT_EQ(rig().muscles.size(), before.muscles.size() + 1);
  const int sheet = static_cast<int>(rig().muscles.size()) - 1;
  EXPECT_EQ(rig().muscles.back().kind, MuscleKind::Sheet);
  EXPECT_FALSE(shapeFault(rig().muscles.back()));
  EXPECT_EQ(window->muscleEditor()->selectedMuscle(), sheet);
  EXPECT_EQ(window->muscleEditor()->table()->item(sheet, 2)->text(), "sheet");
  EXPECT_EQ(field<QLabel>("muscleKind")->text(), "sheet");
  window->grab().save(MIEN_TEST_OUTPUT_DIR "/sheet-editor.png"); // left to look at: the sheet's page

  // A field: the sheet's width, one undo step.
  const float width = rig().muscles.back().sheet.width;
  field<QDoubleSpinBox>("sheetWidth")->setValue(2.0 * width);
  EXPECT_NEAR(rig().muscles.back().sheet.width, 2.0f * width, 1e-4f);
  EXPECT_EQ(session().undoStack()->count(), 2);

  // The fibres turned along the normal: refused by name, the sheet as it was.
  const Muscle beforeRefusal = rig().muscles.back();
  ASSERT_EQ(beforeRefusal.sheet.normal, Eigen::Vector3f::UnitZ());
  auto* fibre = field<QWidget>("sheetFibre");
  const QList<QDoubleSpinBox*> xyz = fibre->findChildren<QDoubleSpinBox*>();
  ASSERT_EQ(xyz.size(), 3);
  xyz[2]->setValue(1.0); // (0, -1, 1): still a direction in the plane
  xyz[1]->setValue(0.0); // (0, 0, 1): along the normal
  EXPECT_EQ(rig().muscles.back().sheet.fibre, Eigen::Vector3f(0, -1, 1));
  ASSERT_FALSE(messages.isEmpty());
  EXPECT_TRUE(messages.back().at(0).toString().contains("fibre")) << messages.back().at(0).toString().toStdString();
  EXPECT_EQ(xyz[1]->value(), -1.0) << "the page shows the sheet as it is";
  EXPECT_EQ(session().undoStack()->count(), 3);

  // Mirrored to the other side: a sheet, reflected.
  field<QComboBox>("muscleSide")->setCurrentIndex(static_cast<int>(Side::Left));
  EXPECT_EQ(rig().muscles.back().side, Side::Left);
  window->muscleEditor()->mirrorMuscle();
  ASSERT_EQ(rig().muscles.size(), before.muscles.size() + 2);
  const Muscle& source = rig().muscles[static_cast<size_t>(sheet)];
  const Muscle& partner = rig().muscles.back();
  EXPECT_EQ(partner.kind, MuscleKind::Sheet);
  EXPECT_EQ(partner.side, Side::Right);
  EXPECT_EQ(partner.sheet.origin.x(), -source.sheet.origin.x());
  EXPECT_EQ(partner.sheet.width, source.sheet.width);
  EXPECT_EQ(source.mirror, partner.name);

  // Deleted: the partner goes, and the source forgets it.
  window->muscleEditor()->selectMuscle(static_cast<int>(rig().muscles.size()) - 1);
  window->muscleEditor()->deleteMuscle();
  ASSERT_EQ(rig().muscles.size(), before.muscles.size() + 1);
  EXPECT_TRUE(rig().muscles.back().mirror.empty());

  while (session().undoStack()->canUndo())
  {
    session().undoStack()->undo();
  }
  EXPECT_EQ(rig().muscles, before.muscles) << "every step undone exactly";
}

TEST_F(MuscleKindsEditing, DraggingASheetsFarCornerSetsItsWidthAndLength)
{
  window->muscleEditor()->addMuscle(MuscleKind::Sheet);
  FaceViewport* viewport = window->viewport();
  viewport->setTool(FaceViewport::Tool::Muscles);
  mien::testing::settle(100);
  const Muscle before = rig().muscles.back();
  const QPointF corner = viewport->project(handleOf(before, MuscleHandle::FarCornerPlus));
  const QPointF origin = viewport->project(before.sheet.origin);
  ASSERT_TRUE(viewport->rect().contains(corner.toPoint()));
  // Away from the attachment edge's middle: wider and longer.
  drag(viewport, corner, corner + 0.3 * (corner - origin));
  viewport->grabFramebuffer().save(MIEN_TEST_OUTPUT_DIR "/sheet-handles.png");
  const Muscle& after = rig().muscles.back();
  EXPECT_GT(after.sheet.width, before.sheet.width * 1.05f);
  EXPECT_GT(after.sheet.length, before.sheet.length * 1.05f);
  EXPECT_EQ(after.sheet.origin, before.sheet.origin);
  EXPECT_FALSE(shapeFault(after));
  EXPECT_EQ(session().undoStack()->count(), 2) << "the add, then the drag";
}

} // namespace

// A linear muscle's eases are fields of the editor (editEaseMirroredAndUndo). A softer edge pulls less near the zone's edge: the same contraction moves the skin otherwise.
TEST_F(MuscleKindsEditing, ALinearMusclesSoftEdgeIsEditedMirroredAndUndone)
{
  editEaseMirroredAndUndo("Left_Zygomatic_Major", "Right_Zygomatic_Major", "linearEdgeSoftness", &Muscle::edgeSoftness,
                          0.25f, [&](const Rig& before, int smile) {
                            const auto displacement = [&](const Rig& r) {
                              const Muscle& m = r.muscles[static_cast<size_t>(smile)];
                              const Eigen::Vector3f axis = (m.head - m.tail).normalized();
                              const Eigen::Vector3f side = axis.cross(Eigen::Vector3f::UnitZ()).normalized();
                              const float angle = (m.zoneDegrees - 4.0f) * 3.14159265f / 180.0f; // inside the edge
                              return displacementOf(m, m.tail + 0.3f * m.falloffEnd *
                                                                  (std::cos(angle) * axis + std::sin(angle) * side));
                            };
                            EXPECT_GT(std::abs(displacement(rig()) - displacement(before)), 1e-3f);
                          });
}

// Its soft end: on the axis, nine tenths of the way through the fall-off band (where Waters' r is
// 0.156), the softer end pulls less.
TEST_F(MuscleKindsEditing, ALinearMusclesSoftEndIsEditedMirroredAndUndone)
{
  editEaseMirroredAndUndo("Left_Angular_Depressor", "Right_Angular_Depressor", "linearEndSoftness",
                          &Muscle::endSoftness, 0.6f, [&](const Rig& before, int frown) {
                            const auto displacement = [&](const Rig& r) {
                              const Muscle& m = r.muscles[static_cast<size_t>(frown)];
                              const Eigen::Vector3f axis = (m.head - m.tail).normalized();
                              return displacementOf(
                                m, m.tail + (m.falloffStart + 0.9f * (m.falloffEnd - m.falloffStart)) * axis);
                            };
                            EXPECT_LT(displacement(rig()), 0.8f * displacement(before));
                          });
}

// Its soft tail: the default smile's is 0.7; a third of the way from the tail, on the axis, eased
// over 0.2 of the length the pull there is whole; over 0.7 it was q² (3 - 2q) of it, q = 0.48.
TEST_F(MuscleKindsEditing, ALinearMusclesSoftTailIsEditedMirroredAndUndone)
{
  ASSERT_FLOAT_EQ(rig().muscles[static_cast<size_t>(rig().findMuscle("Left_Zygomatic_Major"))].tailSoftness, 0.7f);
  editEaseMirroredAndUndo("Left_Zygomatic_Major", "Right_Zygomatic_Major", "linearTailSoftness", &Muscle::tailSoftness,
                          0.2f, [&](const Rig& before, int smile) {
                            const auto displacement = [&](const Rig& r) {
                              const Muscle& m = r.muscles[static_cast<size_t>(smile)];
                              return displacementOf(m, m.tail + (m.head - m.tail) / 3.0f);
                            };
                            EXPECT_GT(displacement(rig()), 2.0f * displacement(before));
                          });
}
