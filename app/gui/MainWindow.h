#pragma once
// The workstation's main window: the face viewport in the middle; docks for the muscle editor,
// the expression composer and library, the curve editor with its timeline, the display switches
// and the log; menus and toolbars; the book's three modes (adjust, animation, random), whose
// logic lives in the ModeController (Modes.h). It owns the session (document + undo stack) and
// routes every gesture of a dock into one edit of it.

#include "gui/Modes.h"
#include "gui/Session.h"
#include "model/generator/HeadGenerator.h"
#include "render/DisplaySettings.h"

#include <QMainWindow>
#include <QTimer>

#include <filesystem>
#include <map>

class QAction;
class QActionGroup;
class QDockWidget;
class QLabel;
class QMenu;
class QSpinBox;

namespace mien::gui
{

class AnimationPanel;
class DisplayPanel;
class ExpressionComposer;
class AnalysisPanel;
class ExpressionLibraryPanel;
class FaceViewport;
class LandmarksPanel;
class LogPanel;
class MuscleEditor;
class Playback;

class MainWindow : public QMainWindow
{
  Q_OBJECT

public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  Session& session() { return session_; }
  FaceViewport* viewport() const { return viewport_; }
  ExpressionComposer* composer() const { return composer_; }
  ExpressionLibraryPanel* library() const { return library_; }
  AnalysisPanel* analysis() const { return analysis_; }
  LandmarksPanel* landmarks() const { return landmarks_; }
  // Shows the Landmarks dock (raised) and, with `place`, starts its Place mode.
  void showLandmarksTool(bool place);
  MuscleEditor* muscleEditor() const { return muscles_; }
  AnimationPanel* animation() const { return animation_; }
  LogPanel* log() const { return log_; }
  Playback* playback() const { return playback_; }
  ModeController* modes() const { return modes_; }

  // Opens a project or anything an importer reads; on failure shows why and keeps the document.
  // `options`: the importer's options as text (checked against its declaration).
  // A take (Live Link, OpenFace, py-feat CSV, Rhubarb, Moho) into a clip of the document, one
  // undo step, shown in the curve editor; false, with a message, for a bad take (nothing changes).
  bool importClip(const std::filesystem::path& take);
  bool openFile(const std::filesystem::path& path, const std::string& importer = {},
                const std::map<std::string, std::string>& options = {});
  bool saveTo(const std::filesystem::path& path);
  // File ▸ Rig imported mesh…: the document's mesh rigged with the default face's rig, library and
  // clips (model::transferRig) by the known topology's landmarks or the Landmarks tool's, as one
  // undo step, with the figures in the log. False, with a message naming the missing or bad
  // landmark (and nothing changed), when neither set is usable.
  bool rigImportedMesh();
  // A new document on the default head generated with `head` (File ▸ New, File ▸ New head…).
  void newDocument(const model::HeadParameters& head = {});
  // File ▸ New head…: the head's parameters in a dialog, then newDocument.
  void newHeadDialog();

  // The modes, forwarded to the ModeController (see there).
  Mode mode() const { return modes_->mode(); }
  void setMode(Mode mode) { modes_->setMode(mode); }
  model::PrimitiveValues shownValues() const { return modes_->shownValues(); }
  void applyExpression(const QString& name, float intensity = 1.0f) { modes_->applyExpression(name, intensity); }
  void proposeRandom() { modes_->proposeRandom(); }
  void keepRandom() { modes_->keepRandom(); }

  // Where autosave writes the unsaved document; removed on a clean exit.
  static std::filesystem::path recoveryPath();
  // After a crash the recovery file is still there: asks whether to open it.
  void offerRecovery();
  // Opens the recovery file as an unsaved document (saving goes to the original file).
  bool recover();

  // Without a person in front of it (tests, --screenshot) the window asks nothing: no question
  // about unsaved changes, errors go to the log only.
  void setInteractive(bool interactive) { interactive_ = interactive; }
  // Rig imported mesh… on a mesh with no mouth parts asks whether to carry the default face's
  // mouth in (`mien rig --mouth`); without a person in front of it, this answers.
  void setRigCarriesMouth(bool carry) { rigCarriesMouth_ = carry; }

protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

private:
  void createDocks();
  void createActions();
  void createMenus();
  void createToolBars();
  void connectSession();
  void restoreSettings();
  void saveSettings();

  void createModes();
  void modeChanged(Mode mode);
  void refreshPose();
  void refreshTitle();
  void setDisplay(const render::DisplaySettings& display);
  bool maybeSave();
  bool save();
  bool saveAs();
  void openDialog();
  void importDialog(const std::string& importer);
  void importClipDialog();
  void exportDialog();
  void renderImageDialog();
  void addRecent(const QString& path);
  void rebuildRecentMenu();
  void about();
  void autosave();
  void message(const QString& text, bool warning = false);

  Session session_;
  model::HeadParameters head_; // the last new head's parameters: File ▸ New head… starts from them
  FaceViewport* viewport_ = nullptr;
  ExpressionComposer* composer_ = nullptr;
  ExpressionLibraryPanel* library_ = nullptr;
  AnalysisPanel* analysis_ = nullptr;
  LandmarksPanel* landmarks_ = nullptr;
  QDockWidget* landmarksDock_ = nullptr;
  MuscleEditor* muscles_ = nullptr;
  AnimationPanel* animation_ = nullptr;
  DisplayPanel* displayPanel_ = nullptr;
  LogPanel* log_ = nullptr;
  Playback* playback_ = nullptr;
  ModeController* modes_ = nullptr;
  QLabel* status_ = nullptr;
  std::vector<QDockWidget*> docks_;

  bool poseStale_ = false; // an edit changed what the shown pose depends on (see connectSession)
  QActionGroup* modeGroup_ = nullptr;
  QActionGroup* displayGroup_ = nullptr;
  QAction* showMuscles_ = nullptr;
  QAction* showNormals_ = nullptr;
  QAction* showTags_ = nullptr;
  // View ▸ Warped default face: the default face as File ▸ Rig imported mesh… warped it onto the
  // mesh, drawn over the rigged face for checking the fit, until that step is undone.
  QAction* showWarpedSource_ = nullptr;
  Eigen::Matrix3Xf warpedSource_;
  Eigen::Matrix3Xi warpedSourceTriangles_;
  int warpedSourceUndoIndex_ = -1; // the undo stack's index just after the rig step
  void updateWarpedSource();
  QAction* playAction_ = nullptr;
  QAction* loopAction_ = nullptr;
  QAction* nextRandom_ = nullptr;
  QAction* keepRandom_ = nullptr;
  QAction* useRandom_ = nullptr;
  QSpinBox* randomInterval_ = nullptr;
  QSpinBox* randomSeed_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* importMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;

  QTimer autosaveTimer_;
  bool interactive_ = true;
  bool rigCarriesMouth_ = false;
};

} // namespace mien::gui
