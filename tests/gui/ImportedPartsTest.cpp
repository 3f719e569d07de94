// An imported mesh's parts and texture in the workstation: the Display dock lists the parts,
// unticking one hides it in the viewport, the texture can be switched off; and the options
// dialog built from a plugin's declared options gives text the plugin interface accepts.

#include "GuiTestSupport.h"
#include "common/DocumentLoader.h"
#include "gui/FaceViewport.h"
#include "gui/MainWindow.h"
#include "gui/PluginOptionsDialog.h"
#include "model/generator/DefaultFace.h"
#include "model/pose/PoseEvaluator.h"

#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QListWidget>
#include <QRadioButton>
#include <QSettings>
#include <QSpinBox>
#include <QTemporaryDir>

namespace
{

using mien::gui::MainWindow;

// Strongly red pixels: the tile's checker cells (the default face has none this red).
int redPixels(const QImage& frame)
{
  int n = 0;
  for (int y = 0; y < frame.height(); y += 2)
  {
    for (int x = 0; x < frame.width(); x += 2)
    {
      const QColor c = frame.pixelColor(x, y);
      n += c.red() > 120 && c.green() < 60 && c.blue() < 60;
    }
  }
  return n;
}

TEST(ImportedParts, TheDisplayDockListsPartsAndHidesThemAndTheTexture)
{
  MainWindow window;
  window.setInteractive(false);
  window.resize(1200, 800);
  window.show();
  ASSERT_TRUE(mien::testing::waitForFrames(*window.viewport(), 1));
  auto* parts = window.findChild<QListWidget*>("displayParts");
  ASSERT_NE(parts, nullptr);
  // The default face's parts: its skin, what is inside its mouth, its ears, its hair, its brows and
  // the eyes' lining and the lashes.
  ASSERT_EQ(parts->count(), 10);
  EXPECT_EQ(parts->item(1)->text(), "teeth");
  EXPECT_TRUE(parts->isVisibleTo(&window));

  ASSERT_TRUE(window.openFile(std::string(MIEN_SOURCE_DIR) + "/tests/data/textured/tile.obj"));
  ASSERT_TRUE(mien::testing::waitForFrames(*window.viewport(), 2));
  ASSERT_EQ(parts->count(), 2);
  EXPECT_EQ(parts->item(0)->text(), "checker");
  EXPECT_TRUE(parts->isVisibleTo(&window));
  const int textured = redPixels(window.viewport()->grabFramebuffer());
  EXPECT_GT(textured, 500);

  // Unticking "checker" hides the textured half: the red cells go.
  parts->item(0)->setCheckState(Qt::Unchecked);
  EXPECT_EQ(window.viewport()->display().hiddenParts, std::vector<std::string>{"checker"});
  ASSERT_TRUE(mien::testing::waitForFrames(*window.viewport(), 1));
  EXPECT_LT(redPixels(window.viewport()->grabFramebuffer()), textured / 20);
  parts->item(0)->setCheckState(Qt::Checked);
  EXPECT_TRUE(window.viewport()->display().hiddenParts.empty());

  // The texture switch: off shows the parts' plain colours.
  QCheckBox* texture = nullptr;
  for (QCheckBox* box : window.findChildren<QCheckBox*>())
  {
    if (box->text() == "Texture")
    {
      texture = box;
    }
  }
  ASSERT_NE(texture, nullptr);
  EXPECT_TRUE(texture->isEnabled());
  texture->setChecked(false);
  EXPECT_FALSE(window.viewport()->display().showTexture);
  ASSERT_TRUE(mien::testing::waitForFrames(*window.viewport(), 1));
  EXPECT_LT(redPixels(window.viewport()->grabFramebuffer()), textured / 20);

  // A new face forgets the old one's hidden parts.
  parts->item(1)->setCheckState(Qt::Unchecked);
  window.newDocument();
  EXPECT_TRUE(window.viewport()->display().hiddenParts.empty());
  EXPECT_EQ(parts->count(), 10);
  window.close();
}

TEST(ImportedParts, AnImportedMorphTargetShowsOverThePoseAtItsWeight)
{
  // A face with morph targets: the default library exported as a GLB.
  QTemporaryDir dir;
  const std::filesystem::path glb = dir.filePath("face.glb").toStdString();
  const mien::model::Document doc = mien::model::defaultDocument({.triangles = 4000});
  mien::model::PosedFace rest;
  mien::model::PoseEvaluator(doc.face).evaluate(doc.buildPrimitives().defaults(), rest);
  const auto& registry = mien::app::registry();
  mien::plugin::writeWith(registry.exporterFor(glb), doc, rest, glb, {{"clip_targets", "none"}});

  MainWindow window;
  window.setInteractive(false);
  window.resize(1200, 800);
  window.show();
  ASSERT_TRUE(window.openFile(glb));
  auto* target = window.findChild<QComboBox*>("morphTarget");
  auto* weight = window.findChild<QDoubleSpinBox*>("morphWeight");
  ASSERT_TRUE(target && weight);
  ASSERT_EQ(target->count(), doc.library.size() + 1); // "(none)" first
  const mien::model::Face& face = window.session().face();
  const mien::model::MorphTarget& happy = face.morphTargets[1];
  ASSERT_EQ(happy.name, "Happiness");
  weight->setValue(0.5);
  target->setCurrentText("Happiness");
  const Eigen::Matrix3Xf expected = face.mesh.restPositions() + 0.5f * happy.deltas;
  EXPECT_LT((window.viewport()->posed().positions - expected).cwiseAbs().maxCoeff(), 1e-5f);
  // Nothing in the document changed: it is a view.
  EXPECT_FALSE(window.session().isModified());
  target->setCurrentIndex(0);
  EXPECT_EQ(window.viewport()->posed().positions, face.mesh.restPositions());
  window.close();
}

TEST(ImportedParts, TheOptionsDialogIsBuiltFromTheDeclarationAndGivesCheckedText)
{
  const std::vector<mien::plugin::OptionSpec> specs = {
    {"normals", "bool", "false", "Write normals"},
    {"levels", "int", "2", "How many"},
    {"fps", "float", "30", "Frames per second"},
    {"mode", "string", "frames", "Which"},
  };
  mien::gui::PluginOptionsDialog dialog("Options", specs);
  auto* normals = dialog.findChild<QCheckBox*>("option_normals");
  auto* levels = dialog.findChild<QSpinBox*>("option_levels");
  auto* fps = dialog.findChild<QDoubleSpinBox*>("option_fps");
  auto* mode = dialog.findChild<QLineEdit*>("option_mode");
  ASSERT_TRUE(normals && levels && fps && mode);
  // The defaults show first.
  EXPECT_FALSE(normals->isChecked());
  EXPECT_EQ(levels->value(), 2);
  EXPECT_DOUBLE_EQ(fps->value(), 30.0);
  EXPECT_EQ(mode->text(), "frames");
  EXPECT_EQ(normals->toolTip(), "Write normals");
  normals->setChecked(true);
  levels->setValue(5);
  fps->setValue(24.5);
  mode->setText("none");
  const mien::plugin::OptionText text = dialog.values();
  const mien::plugin::Options options = mien::plugin::Options::resolve(specs, text, "test");
  EXPECT_TRUE(options.flag("normals"));
  EXPECT_EQ(options.integer("levels"), 5);
  EXPECT_DOUBLE_EQ(options.number("fps"), 24.5);
  EXPECT_EQ(options.text("mode"), "none");
  // No options: no dialog, empty text.
  EXPECT_EQ(mien::gui::PluginOptionsDialog::ask(nullptr, "None", {}), mien::plugin::OptionText{});
}

// The Display dock's see-through wireframe and normals stride reach the viewport's settings,
// and what it draws: the x-ray has no skin colour, a sparser stride draws fewer normals.
TEST(DisplayDock, SeeThroughWireframeAndNormalsStrideReachTheViewport)
{
  QSettings().remove("display"); // the default display, whatever a test before left
  MainWindow window;
  window.setInteractive(false);
  window.resize(1200, 800);
  window.show();
  ASSERT_TRUE(mien::testing::waitForFrames(*window.viewport(), 1));
  auto* xray = window.findChild<QRadioButton*>("displayMode:wireframe-xray");
  auto* every = window.findChild<QSpinBox*>("normalsEvery");
  ASSERT_NE(xray, nullptr);
  ASSERT_NE(every, nullptr);
  EXPECT_EQ(every->value(), 0);
  EXPECT_EQ(every->text(), "auto");

  const auto warm = [](const QImage& frame) {
    int n = 0;
    for (int y = 0; y < frame.height(); y += 2)
    {
      for (int x = 0; x < frame.width(); x += 2)
      {
        const QColor c = frame.pixelColor(x, y);
        n += c.red() > c.blue() + 30 ? 1 : 0;
      }
    }
    return n;
  };
  EXPECT_GT(warm(window.viewport()->grabFramebuffer()), 2000) << "the skin is warm";
  xray->setChecked(true);
  EXPECT_EQ(window.viewport()->display().mode, mien::render::DisplayMode::WireframeXray);
  ASSERT_TRUE(mien::testing::waitForFrames(*window.viewport(), 1));
  EXPECT_LT(warm(window.viewport()->grabFramebuffer()), 50) << "edges only, in one cool colour";

  const auto normalPixels = [](const QImage& frame) {
    int n = 0;
    for (int y = 0; y < frame.height(); ++y)
    {
      for (int x = 0; x < frame.width(); ++x)
      {
        const QColor c = frame.pixelColor(x, y);
        n += c.blue() > 200 && c.red() < 110 ? 1 : 0;
      }
    }
    return n;
  };
  window.findChild<QRadioButton*>("displayMode:points")->setChecked(true);
  for (QCheckBox* box : window.findChildren<QCheckBox*>())
  {
    if (box->text() == "Face" || box->text() == "Left eye" || box->text() == "Right eye")
    {
      box->setChecked(false);
    }
    if (box->text() == "Normals")
    {
      box->setChecked(true);
    }
  }
  EXPECT_TRUE(window.viewport()->display().showNormals);
  EXPECT_FALSE(window.viewport()->display().showFace);
  every->setValue(1);
  EXPECT_EQ(window.viewport()->display().normalsEvery, 1);
  ASSERT_TRUE(mien::testing::waitForFrames(*window.viewport(), 1));
  const int all = normalPixels(window.viewport()->grabFramebuffer());
  every->setValue(40);
  EXPECT_EQ(window.viewport()->display().normalsEvery, 40);
  ASSERT_TRUE(mien::testing::waitForFrames(*window.viewport(), 1));
  const int sparse = normalPixels(window.viewport()->grabFramebuffer());
  EXPECT_GT(sparse, 0);
  EXPECT_LT(sparse, all);

  // The display choices persist (QSettings): put them back for the tests after this one.
  every->setValue(0);
  window.findChild<QRadioButton*>("displayMode:smooth")->setChecked(true);
  for (QCheckBox* box : window.findChildren<QCheckBox*>())
  {
    if (box->text() == "Face" || box->text() == "Left eye" || box->text() == "Right eye")
    {
      box->setChecked(true);
    }
    if (box->text() == "Normals")
    {
      box->setChecked(false);
    }
  }
  EXPECT_EQ(window.viewport()->display(), mien::render::DisplaySettings{});
  window.close();
}

} // namespace
