// The Landmarks tool and File ▸ Rig imported mesh…, driven as a user would: a click on the face
// places the current landmark on a skin vertex (one undo step), Symmetric places the mirror too,
// the landmarks file saves and loads back equal, a bad file changes nothing and says why, and a
// mesh-only document with landmarks is rigged in one undo step.

#include "WindowTest.h"
#include "gui/FaceViewport.h"
#include "gui/LandmarksPanel.h"
#include "gui/LogPanel.h"
#include "gui/MainWindow.h"
#include "model/generator/DefaultFace.h"
#include "model/mesh/Landmarks.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <QFile>
#include <QListWidget>
#include <QTemporaryDir>

namespace
{

using mien::testing::sendMouse;

class LandmarksTool : public mien::testing::WindowTest
{
protected:
  mien::gui::LandmarksPanel* panel() { return window->landmarks(); }
  const mien::model::Landmarks& landmarks() { return session().face().landmarks; }
  Eigen::Vector3f rest(int vertex) { return session().face().mesh.restPositions().col(vertex); }
  float size()
  {
    const auto& p = session().face().mesh.restPositions();
    return (p.rowwise().maxCoeff() - p.rowwise().minCoeff()).norm();
  }
  // Clicks the viewport where `point` appears.
  void clickOn(const Eigen::Vector3f& point)
  {
    mien::gui::FaceViewport* view = window->viewport();
    const QPointF at = view->project(point);
    sendMouse(view, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
    sendMouse(view, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
  }
  QString rowText(const std::string& name)
  {
    for (int row = 0; row < panel()->list()->count(); ++row)
    {
      if (panel()->list()->item(row)->data(Qt::UserRole).toString().toStdString() == name)
      {
        return panel()->list()->item(row)->text();
      }
    }
    return {};
  }
};

TEST_F(LandmarksTool, AClickOnTheFacePlacesTheCurrentLandmarkOnAVertexAndUndoRemovesIt)
{
  const mien::model::Landmarks original = landmarks();
  const mien::model::Landmark* nose = original.find("nose_tip");
  ASSERT_NE(nose, nullptr) << "the default head places its own landmarks";
  const Eigen::Vector3f where = mien::model::landmarkPosition(*nose, session().face().mesh.restPositions());
  panel()->clearAll();
  ASSERT_TRUE(landmarks().empty());
  EXPECT_FALSE(rowText("nose_tip").contains(QStringLiteral("✔")));

  window->showLandmarksTool(true);
  EXPECT_EQ(window->viewport()->tool(), mien::gui::FaceViewport::Tool::Landmark);
  panel()->setCurrent("nose_tip");
  const int steps = session().undoStack()->count();
  clickOn(where);

  const mien::model::Landmark* placed = landmarks().find("nose_tip");
  ASSERT_NE(placed, nullptr);
  ASSERT_GE(placed->vertex, 0) << "snapped to a skin vertex";
  EXPECT_LT((rest(placed->vertex) - where).norm(), 0.02f * size()) << "on the vertex under the mouse";
  EXPECT_EQ(session().undoStack()->count(), steps + 1);
  EXPECT_EQ(session().undoStack()->undoText(), "Place landmark nose_tip");
  EXPECT_TRUE(rowText("nose_tip").contains(QStringLiteral("✔")));
  EXPECT_NE(panel()->current(), "nose_tip") << "it moves on to the next one not placed";
  EXPECT_EQ(window->viewport()->scene()->landmarkPointsShown(), 1);

  session().undoStack()->undo();
  EXPECT_EQ(landmarks().find("nose_tip"), nullptr);
  EXPECT_FALSE(rowText("nose_tip").contains(QStringLiteral("✔")));
  EXPECT_EQ(window->viewport()->scene()->landmarkPointsShown(), 0);
}

TEST_F(LandmarksTool, SymmetricPlacesTheMirrorLandmarkAtTheMirroredPoint)
{
  const mien::model::Landmarks original = landmarks();
  const int outer = original.find("left_eye_outer")->vertex;
  panel()->clearAll();
  panel()->setSymmetric(true);
  panel()->setCurrent("left_eye_outer");
  panel()->placeAt(outer);
  ASSERT_NE(landmarks().find("left_eye_outer"), nullptr);
  const mien::model::Landmark* mirror = landmarks().find("right_eye_outer");
  ASSERT_NE(mirror, nullptr);
  Eigen::Vector3f mirrored = rest(outer);
  mirrored.x() = -mirrored.x();
  EXPECT_LT((rest(mirror->vertex) - mirrored).norm(), 0.01f * size());
  EXPECT_LT(rest(mirror->vertex).x(), 0.0f) << "on the other side";
  session().undoStack()->undo(); // one step for both
  EXPECT_EQ(landmarks().find("left_eye_outer"), nullptr);
  EXPECT_EQ(landmarks().find("right_eye_outer"), nullptr);
}

TEST_F(LandmarksTool, SaveAndLoadRoundTripAndABadFileChangesNothing)
{
  QTemporaryDir dir;
  const mien::model::Landmarks original = landmarks();
  ASSERT_FALSE(original.empty());
  const QString path = dir.filePath("face.landmarks.json");
  ASSERT_TRUE(panel()->saveFile(path)) << panel()->statusText().toStdString();
  panel()->clearAll();
  ASSERT_TRUE(landmarks().empty());
  ASSERT_TRUE(panel()->loadFile(path)) << panel()->statusText().toStdString();
  EXPECT_EQ(landmarks(), original);

  const QString bad = dir.filePath("bad.json");
  QFile file(bad);
  ASSERT_TRUE(file.open(QIODevice::WriteOnly));
  file.write(R"({"format": "mien-landmarks", "version": 1, "landmarks": {"nose_tip": "here"}})");
  file.close();
  const int steps = session().undoStack()->count();
  EXPECT_FALSE(panel()->loadFile(bad));
  EXPECT_EQ(landmarks(), original);
  EXPECT_EQ(session().undoStack()->count(), steps);
  EXPECT_TRUE(panel()->statusText().contains("bad.json")) << panel()->statusText().toStdString();
  EXPECT_TRUE(panel()->statusText().contains("nose_tip")) << panel()->statusText().toStdString();
}

TEST_F(LandmarksTool, RigImportedMeshRigsAMeshOnlyDocumentInOneUndoStep)
{
  const mien::model::Document defaults = mien::model::defaultDocument();
  mien::model::Document meshOnly;
  meshOnly.face = mien::model::meshOnlyFace(defaults.face.mesh);
  ASSERT_TRUE(meshOnly.face.rig.muscles.empty());
  session().replaceDocument(meshOnly, {});

  // Without landmarks it is refused, naming one, and nothing changes.
  const int warnings = window->log()->warningCount();
  EXPECT_FALSE(window->rigImportedMesh());
  EXPECT_GT(window->log()->warningCount(), warnings);
  EXPECT_TRUE(window->log()->toPlainText().contains("Landmarks tool"));
  EXPECT_EQ(session().undoStack()->count(), 0);
  EXPECT_TRUE(session().face().rig.muscles.empty());

  // Guess all places every landmark in one undo step (on the default head's own mesh, near its own).
  panel()->guessAll();
  EXPECT_EQ(session().face().landmarks.size(), defaults.face.landmarks.size());
  EXPECT_EQ(session().undoStack()->count(), 1);
  EXPECT_NE(session().face().landmarks.find("nose_tip"), nullptr);
  session().undoStack()->undo();
  EXPECT_TRUE(session().face().landmarks.empty());

  // With the default head's landmarks (as the tool would place them) it is rigged.
  panel()->clearAll();
  session().edit("Landmarks", mien::gui::DocumentParts::ofLandmarks(defaults.face.landmarks));
  const int steps = session().undoStack()->count();
  ASSERT_TRUE(window->rigImportedMesh());
  EXPECT_EQ(session().face().rig.muscles.size(), 38u);
  EXPECT_EQ(session().face().mesh.vertexCount(), defaults.face.mesh.vertexCount());
  EXPECT_EQ(session().document().library.size(), defaults.library.size());
  EXPECT_EQ(session().undoStack()->count(), steps + 1);
  EXPECT_TRUE(window->log()->toPlainText().contains("38 muscles"));
  // Asked to, the rig carries the default face's mouth in too (the mesh has no mouth parts), in
  // the same one step.
  session().undoStack()->undo();
  window->setRigCarriesMouth(true);
  ASSERT_TRUE(window->rigImportedMesh());
  EXPECT_GT(session().face().mesh.vertexCount(), defaults.face.mesh.vertexCount());
  EXPECT_TRUE(std::any_of(session().face().parts.begin(), session().face().parts.end(),
                          [](const mien::model::MeshPart& part) { return part.name == "tongue"; }));
  EXPECT_EQ(session().undoStack()->count(), steps + 1);
  window->setRigCarriesMouth(false);
  session().undoStack()->undo();
  ASSERT_TRUE(window->rigImportedMesh());
  mien::testing::settle(50);
  // The warped default face is drawn over the rigged mesh, for checking the fit, until undone.
  ASSERT_NE(window->viewport()->scene(), nullptr);
  EXPECT_GT(window->viewport()->scene()->guideTrianglesShown(), 1000);

  session().undoStack()->undo();
  mien::testing::settle(50);
  EXPECT_EQ(window->viewport()->scene()->guideTrianglesShown(), 0);
  EXPECT_TRUE(session().face().rig.muscles.empty());
  EXPECT_EQ(session().document().library.size(), 0);
  EXPECT_EQ(session().face().landmarks, defaults.face.landmarks);
  session().undoStack()->redo();
  EXPECT_EQ(session().face().rig.muscles.size(), 38u);
}

} // namespace
