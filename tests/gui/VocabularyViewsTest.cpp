// The composer's FACS and ARKit views and the project's own layers, driven as a user would: an AU
// slider sets the primitives by the layer's weights in one undo step, the readout names the units,
// ARKit's shapes the rig cannot make are listed greyed out with their reason, the muscle editor
// names a muscle's action units, and a layer weight edited in the table is one undo step that the
// project keeps through a save and a reopen.

#include "WindowTest.h"
#include "gui/ExpressionComposer.h"
#include "gui/MainWindow.h"
#include "gui/MuscleEditor.h"
#include "gui/UnitSliders.h"
#include "gui/UnitWeightsEditor.h"
#include "model/formats/ProjectFile.h"

#include <gtest/gtest.h>

#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>

namespace
{

class VocabularyViews : public mien::testing::WindowTest
{
protected:
  // Drags `slider` to `value` (of 0..1) in a few steps, pressed and released as a mouse does.
  static void drag(QSlider* slider, double value)
  {
    slider->setSliderDown(true);
    const int target = static_cast<int>(value * mien::gui::UnitSliders::sliderSteps);
    for (int step = 1; step <= 4; ++step)
    {
      slider->setValue(slider->value() + (target - slider->value()) * step / 4);
    }
    slider->setValue(target);
    slider->setSliderDown(false);
  }
  float poseValue(const std::string& primitive)
  {
    const auto index = session().primitives().find(primitive);
    return session().poseValues()[static_cast<size_t>(*index)];
  }
  QSlider* unit(const std::string& layer, const std::string& name)
  {
    return window->composer()->unitSliders(layer)->slider(name);
  }
  // The table row of `primitive` in the layer's weights editor, or -1.
  static int rowOf(QTableWidget* table, const QString& primitive)
  {
    for (int r = 0; r < table->rowCount(); ++r)
    {
      if (table->item(r, 0)->text() == primitive)
      {
        return r;
      }
    }
    return -1;
  }
};

TEST_F(VocabularyViews, AnAuSliderSetsThePrimitivesByTheLayersWeightsInOneUndoStep)
{
  window->composer()->views()->setCurrentIndex(1); // FACS
  QSlider* au12 = unit("facs", "AU12");
  ASSERT_NE(au12, nullptr);
  const int steps = session().undoStack()->count();
  drag(au12, 0.5);
  EXPECT_EQ(session().undoStack()->count(), steps + 1) << "one drag, one undo step";
  // As the model evaluates it: rest + 0.5 × 1.3 on both zygomatic majors.
  const mien::model::Vocabulary& facs = *session().vocabularies().find("facs");
  const mien::model::PrimitiveValues expected = facs.evaluate({{"AU12", 0.5f}}, session().primitives().defaults());
  const auto lzm = *session().primitives().find("Left_Zygomatic_Major");
  EXPECT_FLOAT_EQ(poseValue("Left_Zygomatic_Major"), expected[static_cast<size_t>(lzm)]);
  EXPECT_FLOAT_EQ(poseValue("Left_Zygomatic_Major"), 0.65f);
  EXPECT_FLOAT_EQ(poseValue("Right_Zygomatic_Major"), 0.65f);
  EXPECT_EQ(au12->value(), 500) << "the slider shows the unit's amount in the pose";
  EXPECT_TRUE(window->composer()->readout().startsWith("FACS AU12 ")) << window->composer()->readout().toStdString();
  EXPECT_EQ(session().undoStack()->undoText(), "Set AU12");

  session().undoStack()->undo();
  EXPECT_TRUE(session().pose().values.empty()) << "undo brings the rest pose back whole";
  EXPECT_EQ(au12->value(), 0);
  EXPECT_TRUE(window->composer()->readout().startsWith("FACS neutral"));

  // A side's slider moves that side only; ARKit's shapes move through their own layer.
  drag(unit("facs", "AU12L"), 1.0);
  EXPECT_FLOAT_EQ(poseValue("Left_Zygomatic_Major"), 1.3f);
  EXPECT_FLOAT_EQ(poseValue("Right_Zygomatic_Major"), 0.0f);
  EXPECT_TRUE(window->composer()->readout().startsWith("FACS AUL12 ")) << window->composer()->readout().toStdString();
  session().undoStack()->undo();
  drag(unit("arkit", "jawOpen"), 1.0);
  EXPECT_FLOAT_EQ(poseValue("jaw"), 22.0f); // AU26 (14) + 8
}

TEST_F(VocabularyViews, TheReadoutNamesTheUnitsThePoseHolds)
{
  drag(unit("facs", "AU6"), 1.0);
  drag(unit("facs", "AU12"), 1.0);
  const QString readout = window->composer()->readout();
  EXPECT_TRUE(readout.startsWith("FACS AU6+12 · ARKit ")) << readout.toStdString();
  EXPECT_TRUE(readout.contains("mouthSmileLeft") && readout.contains("cheekSquintRight")) << readout.toStdString();
  EXPECT_EQ(unit("facs", "AU6")->value(), 1000);
  EXPECT_EQ(unit("arkit", "mouthSmileLeft")->value(), 1000) << "the ARKit view reads the same pose";
}

TEST_F(VocabularyViews, ArkitListsAllFiftyTwoShapesAndGreysOutWhatTheRigCannotMake)
{
  int sliders = 0;
  for (QSlider* s : window->composer()->unitSliders("arkit")->findChildren<QSlider*>())
  {
    sliders += s->objectName().startsWith("unit:") ? 1 : 0;
  }
  EXPECT_EQ(sliders, 52);
  for (const char* name : {"tongueOut", "cheekPuff", "jawForward", "jawLeft", "jawRight", "mouthClose"})
  {
    QSlider* s = unit("arkit", name);
    ASSERT_NE(s, nullptr) << name;
    EXPECT_FALSE(s->isEnabled()) << name;
    EXPECT_TRUE(s->toolTip().contains("unsupported")) << s->toolTip().toStdString();
  }
  EXPECT_TRUE(unit("arkit", "tongueOut")->toolTip().contains("no tongue"));
  EXPECT_TRUE(unit("arkit", "mouthSmileLeft")->isEnabled());
}

TEST_F(VocabularyViews, TheMuscleEditorNamesTheMusclesActionUnits)
{
  const int zygomatic = session().face().rig.findMuscle("Left_Zygomatic_Major");
  ASSERT_GE(zygomatic, 0);
  window->muscleEditor()->selectMuscle(zygomatic);
  auto* line = window->findChild<QLabel*>("muscleActionUnits");
  ASSERT_NE(line, nullptr);
  EXPECT_EQ(line->text(), "AU12 (lip corner puller)");
  window->muscleEditor()->selectMuscle(session().face().rig.findMuscle("Left_Orbicularis_Oculi"));
  EXPECT_EQ(line->text(), "AU6 (cheek raiser), AU7 (lid tightener)");

  // The line follows the project's layer: the zygomatic added to AU6 names AU6 too.
  mien::gui::UnitWeightsEditor* editor = window->composer()->weightsEditor("facs");
  editor->showUnit("AU6");
  editor->primitiveChooser()->setCurrentText("Left_Zygomatic_Major");
  editor->addButton()->click();
  window->muscleEditor()->selectMuscle(zygomatic);
  EXPECT_EQ(line->text(), "AU6 (cheek raiser), AU12 (lip corner puller)");
}

TEST_F(VocabularyViews, ALayerWeightEditIsOneUndoStepAndTheProjectKeepsIt)
{
  window->composer()->views()->setCurrentIndex(1);
  mien::gui::UnitWeightsEditor* editor = window->composer()->weightsEditor("facs");
  editor->showUnit("AU12L");
  QTableWidget* table = editor->table();
  ASSERT_EQ(table->rowCount(), 1);
  const int row = rowOf(table, "Left_Zygomatic_Major");
  ASSERT_GE(row, 0);
  EXPECT_EQ(table->item(row, 1)->text(), "1.3");
  const int steps = session().undoStack()->count();
  table->item(row, 1)->setText("0.9");
  mien::testing::settle(); // the table is rebuilt once the item's change is over
  EXPECT_EQ(session().undoStack()->count(), steps + 1);
  EXPECT_TRUE(window->isWindowModified());
  const mien::model::NamedWeights* kept = session().document().vocabularies.find("facs", "AU12L");
  ASSERT_NE(kept, nullptr);
  EXPECT_EQ(*kept, (mien::model::NamedWeights{{"Left_Zygomatic_Major", 0.9f}}));
  EXPECT_EQ(table->item(rowOf(table, "Left_Zygomatic_Major"), 1)->text(), "0.9") << "the table shows the edit";
  // The slider moves by the new weight, and ARKit's mouthSmileLeft (AU12L at 1) follows it.
  drag(unit("facs", "AU12L"), 1.0);
  EXPECT_FLOAT_EQ(poseValue("Left_Zygomatic_Major"), 0.9f);
  session().undoStack()->undo();
  drag(unit("arkit", "mouthSmileLeft"), 1.0);
  EXPECT_FLOAT_EQ(poseValue("Left_Zygomatic_Major"), 0.9f);
  session().undoStack()->undo();

  // Add and remove a primitive: one step each.
  editor->primitiveChooser()->setCurrentText("Left_Risorius");
  editor->addButton()->click();
  ASSERT_GE(rowOf(table, "Left_Risorius"), 0);
  table->setCurrentCell(rowOf(table, "Left_Zygomatic_Major"), 0);
  editor->removeButton()->click();
  EXPECT_EQ(rowOf(table, "Left_Zygomatic_Major"), -1);
  EXPECT_EQ(session().document().vocabularies.find("facs", "AU12L")->size(), 1u);
  session().undoStack()->undo(); // the removal
  session().undoStack()->undo(); // the addition
  EXPECT_EQ(*session().document().vocabularies.find("facs", "AU12L"),
            (mien::model::NamedWeights{{"Left_Zygomatic_Major", 0.9f}}));

  // Saved and reopened, the project has its own layer; the file says so.
  QTemporaryDir dir;
  const std::filesystem::path path = dir.filePath("face.mien").toStdString();
  ASSERT_TRUE(window->saveTo(path));
  const mien::model::Document saved = session().document();
  EXPECT_EQ(mien::model::loadProject(path).document.vocabularies, saved.vocabularies);
  ASSERT_TRUE(window->openFile(path));
  EXPECT_EQ(session().document().vocabularies, saved.vocabularies);
  editor = window->composer()->weightsEditor("facs");
  editor->showUnit("AU12L");
  EXPECT_EQ(editor->table()->item(0, 1)->text(), "0.9");
  EXPECT_TRUE(editor->resetButton()->isEnabled());

  // Back to the built-in weights: one step, undone like any other.
  editor->resetButton()->click();
  EXPECT_TRUE(session().document().vocabularies.empty());
  EXPECT_EQ(editor->table()->item(0, 1)->text(), "1.3");
  EXPECT_EQ(session().undoStack()->count(), 1);
  session().undoStack()->undo();
  EXPECT_EQ(session().document().vocabularies, saved.vocabularies);
}

} // namespace
