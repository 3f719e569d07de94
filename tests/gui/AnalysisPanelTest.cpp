// The Analysis dock as a user drives it: a posed copy of the face chosen as the target, fitted on
// the worker thread, the residual drawn on the face, the values kept as an expression and used as
// the pose (one undo step each); a target of another mesh refused by name; a fit cancelled.

#include "gui/AnalysisPanel.h"
#include "WindowTest.h"
#include "gui/FaceViewport.h"
#include "gui/MainWindow.h"
#include "model/pose/PoseEvaluator.h"

#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTemporaryDir>

#include <cmath>
#include <fstream>

namespace
{

using mien::gui::AnalysisPanel;

// `positions` over the face's triangles, written as an OBJ.
void writeObj(const std::string& path, const Eigen::Matrix3Xf& positions, const mien::model::Face& face)
{
  std::ofstream out(path);
  for (Eigen::Index v = 0; v < positions.cols(); ++v)
  {
    out << "v " << positions(0, v) << ' ' << positions(1, v) << ' ' << positions(2, v) << '\n';
  }
  for (int t = 0; t < face.mesh.triangleCount(); ++t)
  {
    out << "f " << face.mesh.triangles()(0, t) + 1 << ' ' << face.mesh.triangles()(1, t) + 1 << ' '
        << face.mesh.triangles()(2, t) + 1 << '\n';
  }
}

// The face posed by `values`, written as an OBJ.
void writePosedObj(const std::string& path, const mien::model::Face& face, const mien::model::PrimitiveValues& values)
{
  mien::model::PosedFace posed;
  mien::model::PoseEvaluator::evaluateReference(face, values, posed);
  writeObj(path, posed.positions, face);
}

bool waitForFit(AnalysisPanel& panel, int timeoutMs = 30000)
{
  QElapsedTimer timer;
  timer.start();
  while (panel.fitting() && timer.elapsed() < timeoutMs)
  {
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  mien::testing::settle(50);
  return !panel.fitting();
}

class AnalysisDock : public mien::testing::WindowTest
{
protected:
  QTemporaryDir dir;
};

TEST_F(AnalysisDock, AFittedTargetIsDrawnKeptAndUsedInUndoSteps)
{
  const mien::model::Face& face = session().face();
  const mien::model::PrimitiveSet set(face.rig);
  const mien::model::PrimitiveValues smile =
    mien::model::toValues(*session().document().library.find("Happiness"), set);
  const std::string path = dir.filePath("smile.obj").toStdString();
  writePosedObj(path, face, smile);

  AnalysisPanel* panel = window->analysis();
  ASSERT_TRUE(panel->setTargetFile(QString::fromStdString(path)));
  panel->fit();
  ASSERT_TRUE(waitForFit(*panel));
  ASSERT_NE(panel->result(), nullptr);
  EXPECT_GT(panel->result()->explained, 0.999f);
  EXPECT_LT(panel->result()->max, 1e-3f * panel->result()->size);
  EXPECT_TRUE(window->viewport()->scene()->showsSkinValues()) << "the residual is drawn on the face";
  window->viewport()->grabFramebuffer().save(MIEN_TEST_OUTPUT_DIR "/analysis-residual.png");
  EXPECT_EQ(session().undoStack()->count(), 0) << "fitting changes nothing";

  panel->keepAsExpression("Smile analysed");
  ASSERT_NE(session().document().library.find("Smile analysed"), nullptr);
  EXPECT_EQ(session().undoStack()->count(), 1);
  panel->applyToPose();
  EXPECT_EQ(session().undoStack()->count(), 2);
  const mien::model::PrimitiveValues pose = session().poseValues();
  for (int i = 0; i < set.size(); ++i)
  {
    EXPECT_FLOAT_EQ(pose[static_cast<size_t>(i)], panel->result()->values[static_cast<size_t>(i)]) << set[i].name;
  }
  session().undoStack()->undo();
  session().undoStack()->undo();
  EXPECT_EQ(session().document().library.find("Smile analysed"), nullptr);
}

TEST_F(AnalysisDock, ATargetOfAnotherMeshIsRefusedByName)
{
  const std::string path = dir.filePath("triangle.obj").toStdString();
  std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  QSignalSpy messages(window->analysis(), &AnalysisPanel::message);
  EXPECT_FALSE(window->analysis()->setTargetFile(QString::fromStdString(path)));
  ASSERT_EQ(messages.size(), 1);
  EXPECT_TRUE(messages.front().at(0).toString().contains("triangle.obj: 3 vertices; the face has"))
    << messages.front().at(0).toString().toStdString();
  EXPECT_FALSE(window->analysis()->hasTarget());
}

TEST_F(AnalysisDock, ACancelledFitKeepsNothing)
{
  const mien::model::Face& face = session().face();
  const mien::model::PrimitiveSet set(face.rig);
  const std::string path = dir.filePath("anger.obj").toStdString();
  writePosedObj(path, face, mien::model::toValues(*session().document().library.find("Anger"), set));
  AnalysisPanel* panel = window->analysis();
  ASSERT_TRUE(panel->setTargetFile(QString::fromStdString(path)));
  panel->fit();
  panel->cancel();
  ASSERT_TRUE(waitForFit(*panel));
  EXPECT_EQ(panel->result(), nullptr);
  EXPECT_FALSE(window->viewport()->scene()->showsSkinValues());
}

TEST_F(AnalysisDock, WhatTheRigCannotMakeIsDrawnRedWhereItIs)
{
  // A cheek puff: the cheeks pushed out sideways, which no muscle does.
  const mien::model::Face& face = session().face();
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  const float size = (rest.rowwise().maxCoeff() - rest.rowwise().minCoeff()).norm();
  const std::string path = dir.filePath("puff.obj").toStdString();
  Eigen::Matrix3Xf puffed = rest;
  const Eigen::Vector3f cheek = face.rig.leftEyeCentre + Eigen::Vector3f(0.02f, -0.12f, 0.0f) * size;
  for (Eigen::Index v = 0; v < puffed.cols(); ++v)
  {
    const Eigen::Vector3f p = rest.col(v);
    const Eigen::Vector3f mirrored(std::fabs(p.x()), p.y(), p.z());
    const float d = (mirrored - cheek).norm() / (0.08f * size);
    if (d < 1.0f)
    {
      puffed(0, v) += (p.x() > 0 ? 1.0f : -1.0f) * 0.03f * size * 0.5f * (1.0f + std::cos(3.14159265f * d));
    }
  }
  writeObj(path, puffed, face);
  AnalysisPanel* panel = window->analysis();
  ASSERT_TRUE(panel->setTargetFile(QString::fromStdString(path)));
  panel->fit();
  ASSERT_TRUE(waitForFit(*panel));
  ASSERT_NE(panel->result(), nullptr);
  EXPECT_LT(panel->result()->explained, 0.5f);
  const QImage frame = window->viewport()->grabFramebuffer();
  frame.save(MIEN_TEST_OUTPUT_DIR "/analysis-puff-residual.png"); // left to look at
  int red = 0;
  for (int y = 0; y < frame.height(); y += 2)
  {
    for (int x = 0; x < frame.width(); x += 2)
    {
      const QColor c = frame.pixelColor(x, y);
      red += c.red() > c.green() + 80 && c.red() > c.blue() + 80 ? 1 : 0;
    }
  }
  EXPECT_GT(red, 50) << "the cheeks are drawn red";
}

} // namespace
