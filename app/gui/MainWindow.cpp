#include "gui/MainWindow.h"

#include "gui/AnalysisPanel.h"
#include "gui/AnimationPanel.h"
#include "gui/DisplayPanel.h"
#include "gui/ExpressionComposer.h"
#include "gui/ExpressionLibraryPanel.h"
#include "gui/FaceViewport.h"
#include "gui/LandmarksPanel.h"
#include "gui/LogPanel.h"
#include "gui/MuscleEditor.h"
#include "gui/Playback.h"
#include "model/generator/DefaultFace.h"
#include "render/VtkMessages.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QMenuBar>
#include <QMetaObject>
#include <QPointer>
#include <QScrollArea>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QToolBar>

namespace mien::gui
{

namespace
{

// Raised whenever a dock is added or removed: a saved layout of another version is not restored.
constexpr int docksVersion = 3; // 2: the Analysis dock; 3: the Landmarks dock

QDockWidget* dock(QMainWindow* window, const QString& title, const QString& name, QWidget* content,
                  Qt::DockWidgetArea area)
{
  auto* d = new QDockWidget(title, window);
  d->setObjectName(name); // saveState() keys the layout by object name
  d->setWidget(content);
  d->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable | QDockWidget::DockWidgetClosable);
  window->addDockWidget(area, d);
  return d;
}

} // namespace

MainWindow::MainWindow(QWidget* parent)
  : QMainWindow(parent)
{
  setObjectName("MainWindow");
  setAcceptDrops(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks | QMainWindow::AllowNestedDocks);
  playback_ = new Playback(this);
  viewport_ = new FaceViewport;
  viewport_->setObjectName("viewport");
  setCentralWidget(viewport_);
  createDocks();
  createActions();
  createMenus();
  createToolBars();
  connectSession();
  status_ = new QLabel;
  statusBar()->addPermanentWidget(status_);
  connect(&autosaveTimer_, &QTimer::timeout, this, &MainWindow::autosave);

  session_.replaceDocument(model::defaultDocument(), {});
  restoreSettings();
  message(tr("Default face: %1 vertices, %2 muscles, %3 expressions")
            .arg(session_.face().mesh.vertexCount())
            .arg(session_.face().rig.muscles.size())
            .arg(session_.document().library.size()));
}

MainWindow::~MainWindow()
{
  render::setVtkMessageSink({}); // the log goes with the window
}

void MainWindow::createDocks()
{
  muscles_ = new MuscleEditor(session_);
  composer_ = new ExpressionComposer;
  library_ = new ExpressionLibraryPanel(session_);
  analysis_ = new AnalysisPanel(session_);
  landmarks_ = new LandmarksPanel(session_);
  animation_ = new AnimationPanel(session_, *playback_, [this] { return shownValues(); });
  displayPanel_ = new DisplayPanel;
  log_ = new LogPanel;
  // VTK's errors and warnings (from any thread) go to the log, as the program's own do.
  render::setVtkMessageSink([log = QPointer<LogPanel>(log_)](const render::VtkMessage& message) {
    if (message.kind == render::VtkMessageKind::text)
    {
      return;
    }
    const QString text = QStringLiteral("VTK: ") + QString::fromStdString(message.text);
    QMetaObject::invokeMethod(
      qApp,
      [log, text] {
        if (log)
        {
          log->append(text, true);
        }
      },
      Qt::QueuedConnection);
  });

  QDockWidget* muscleDock = dock(this, tr("Muscle editor"), "muscleDock", muscles_, Qt::LeftDockWidgetArea);
  QDockWidget* composerDock = dock(this, tr("Expression composer"), "composerDock", composer_, Qt::RightDockWidgetArea);
  QDockWidget* libraryDock = dock(this, tr("Expression library"), "libraryDock", library_, Qt::RightDockWidgetArea);
  QDockWidget* curveDock = dock(this, tr("Curve editor"), "curveDock", animation_, Qt::BottomDockWidgetArea);
  auto* displayScroll = new QScrollArea; // tabbed with the muscle editor: must not make it taller
  displayScroll->setWidgetResizable(true);
  displayScroll->setFrameShape(QFrame::NoFrame);
  displayScroll->setWidget(displayPanel_);
  QDockWidget* displayDock = dock(this, tr("Display"), "displayDock", displayScroll, Qt::LeftDockWidgetArea);
  QDockWidget* logDock = dock(this, tr("Log"), "logDock", log_, Qt::BottomDockWidgetArea);
  QDockWidget* analysisDock = dock(this, tr("Analysis"), "analysisDock", analysis_, Qt::RightDockWidgetArea);
  landmarksDock_ = dock(this, tr("Landmarks"), "landmarksDock", landmarks_, Qt::LeftDockWidgetArea);
  // The side columns run the full height; the curve editor sits under the face only, as in
  // Blender's default layout.
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  splitDockWidget(composerDock, libraryDock, Qt::Vertical);
  tabifyDockWidget(muscleDock, displayDock);
  tabifyDockWidget(displayDock, landmarksDock_);
  muscleDock->raise();
  tabifyDockWidget(curveDock, logDock);
  curveDock->raise();
  tabifyDockWidget(libraryDock, analysisDock);
  libraryDock->raise();
  docks_ = {muscleDock, composerDock, libraryDock, curveDock, displayDock, logDock, analysisDock, landmarksDock_};
  // The face gets the most room; the docks their natural widths (the saved layout wins later).
  resizeDocks({muscleDock, composerDock}, {330, 470}, Qt::Horizontal);
  resizeDocks({composerDock, libraryDock}, {620, 380}, Qt::Vertical);
  resizeDocks({curveDock}, {320}, Qt::Vertical);

  connect(library_, &ExpressionLibraryPanel::message, this, &MainWindow::message);
  connect(muscles_, &MuscleEditor::message, this, &MainWindow::message);
  connect(analysis_, &AnalysisPanel::message, this, &MainWindow::message);
  connect(analysis_, &AnalysisPanel::residualChanged, viewport_, &FaceViewport::setSkinValues);
  connect(landmarks_, &LandmarksPanel::message, this, &MainWindow::message);
  // The landmark spheres are the Landmarks tool's: drawn while its dock is showing, not over the
  // face the rest of the time (the default head has all 37).
  struct Spheres
  {
    std::vector<Eigen::Vector3f> points;
    int highlighted = -1;
    bool shown = false;
  };
  const auto spheres = std::make_shared<Spheres>();
  const auto drawSpheres = [this, spheres] {
    viewport_->setLandmarkPoints(spheres->shown ? spheres->points : std::vector<Eigen::Vector3f>{},
                                 spheres->shown ? spheres->highlighted : -1);
  };
  connect(landmarks_, &LandmarksPanel::pointsChanged, this,
          [spheres, drawSpheres](const std::vector<Eigen::Vector3f>& points, int highlighted) {
            spheres->points = points;
            spheres->highlighted = highlighted;
            drawSpheres();
          });
  connect(landmarksDock_, &QDockWidget::visibilityChanged, this, [spheres, drawSpheres](bool visible) {
    spheres->shown = visible;
    drawSpheres();
  });
  connect(landmarks_, &LandmarksPanel::placingChanged, viewport_, [this](bool placing) {
    if (placing)
    {
      viewport_->setTool(FaceViewport::Tool::Landmark);
    }
    else if (viewport_->tool() == FaceViewport::Tool::Landmark)
    {
      viewport_->setTool(FaceViewport::Tool::Camera);
    }
  });
  connect(muscles_, &MuscleEditor::toolRequested, landmarks_, [this](FaceViewport::Tool tool) {
    if (tool != FaceViewport::Tool::Landmark)
    {
      landmarks_->setPlacing(false); // another tool took the viewport's clicks
    }
  });
  connect(viewport_, &FaceViewport::landmarkPicked, landmarks_, &LandmarksPanel::placeAt);
  connect(animation_, &AnimationPanel::message, this, &MainWindow::message);
  connect(muscles_, &MuscleEditor::selectedMuscleChanged, viewport_, &FaceViewport::setSelectedMuscle);
  connect(muscles_, &MuscleEditor::toolRequested, viewport_, &FaceViewport::setTool);
  connect(muscles_, &MuscleEditor::brushChanged, viewport_, &FaceViewport::setBrush);
  connect(viewport_, &FaceViewport::muscleHandleDragged, muscles_, &MuscleEditor::handleDragged);
  connect(viewport_, &FaceViewport::muscleShapeHandleDragged, muscles_, &MuscleEditor::shapeHandleDragged);
  connect(viewport_, &FaceViewport::muscleClicked, muscles_, &MuscleEditor::selectMuscle);
  connect(viewport_, &FaceViewport::pivotDragged, muscles_, &MuscleEditor::pivotDragged);
  connect(viewport_, &FaceViewport::brushStroke, muscles_, &MuscleEditor::brushStroke);
  connect(displayPanel_, &DisplayPanel::displayEdited, this, &MainWindow::setDisplay);
  connect(displayPanel_, &DisplayPanel::morphEdited, this, [this](const model::MorphWeights& weights) {
    viewport_->setMorphWeights(weights);
    refreshPose();
  });
  connect(playback_, &Playback::playingChanged, this, [this](bool playing) { playAction_->setChecked(playing); });
  createModes();
}

void MainWindow::updateWarpedSource()
{
  // The rig step undone (or the history restarted by New and Open): the warp no longer applies.
  if (warpedSourceUndoIndex_ >= 0 && session_.undoStack()->index() != warpedSourceUndoIndex_)
  {
    warpedSourceUndoIndex_ = -1;
    warpedSource_.resize(3, 0);
    warpedSourceTriangles_.resize(3, 0);
  }
  const bool available = warpedSourceUndoIndex_ >= 0;
  showWarpedSource_->setEnabled(available);
  const bool shown = available && showWarpedSource_->isChecked();
  viewport_->setGuideMesh(shown ? warpedSource_ : Eigen::Matrix3Xf(3, 0),
                          shown ? warpedSourceTriangles_ : Eigen::Matrix3Xi(3, 0));
}

void MainWindow::showLandmarksTool(bool place)
{
  landmarksDock_->show();
  landmarksDock_->raise();
  if (place)
  {
    landmarks_->setPlacing(true);
  }
}

void MainWindow::createModes()
{
  // Made after the playing action's connection above, so that the action is checked before
  // playing switches to animation mode.
  modes_ = new ModeController(session_, *playback_, *animation_, this);
  connect(modes_, &ModeController::modeChanged, this, &MainWindow::modeChanged);
  connect(modes_, &ModeController::shownValuesChanged, this, &MainWindow::refreshPose);
  connect(modes_, &ModeController::message, this, &MainWindow::message);
  connect(composer_, &ExpressionComposer::valuesEdited, modes_, &ModeController::valuesEdited);
  connect(composer_, &ExpressionComposer::unitValuesEdited, modes_, &ModeController::namedValuesEdited);
  // A layer edit is the project's, whatever the mode: one undo step of the session.
  connect(composer_, &ExpressionComposer::unitWeightsEdited, this,
          [this](const std::string& layer, const std::string& unit, const model::NamedWeights& weights,
                 const QString& action) { session_.setUnitWeights(layer, unit, weights, action); });
  connect(composer_, &ExpressionComposer::unitWeightsReset, this,
          [this](const std::string& layer, const std::string& unit) { session_.resetUnitWeights(layer, unit); });
  connect(library_, &ExpressionLibraryPanel::applyRequested, modes_, &ModeController::applyExpression);
}

void MainWindow::createActions()
{
  modeGroup_ = new QActionGroup(this);
  const std::pair<Mode, QString> modes[] = {
    {Mode::Adjust, tr("&Adjust")}, {Mode::Animation, tr("A&nimation")}, {Mode::Random, tr("&Random")}};
  int n = 1;
  for (const auto& [mode, text] : modes)
  {
    QAction* a = modeGroup_->addAction(text);
    a->setCheckable(true);
    a->setData(static_cast<int>(mode));
    a->setShortcut(QKeySequence(QString("F%1").arg(n++)));
    a->setObjectName(QString("mode:%1").arg(static_cast<int>(mode)));
    connect(a, &QAction::triggered, this, [this, mode = mode] { setMode(mode); });
  }
  modeGroup_->actions().front()->setChecked(true);

  displayGroup_ = new QActionGroup(this);
  const std::pair<render::DisplayMode, QString> displays[] = {
    {render::DisplayMode::Smooth, tr("&Smooth")},
    {render::DisplayMode::Flat, tr("&Flat")},
    {render::DisplayMode::Wireframe, tr("&Wireframe")},
    {render::DisplayMode::Points, tr("&Points")},
    {render::DisplayMode::Comic, tr("&Comic")},
    {render::DisplayMode::WireframeXray, tr("Wireframe, see-&through")}};
  n = 1;
  for (const auto& [mode, text] : displays)
  {
    QAction* a = displayGroup_->addAction(text);
    a->setCheckable(true);
    a->setData(static_cast<int>(mode));
    a->setShortcut(QKeySequence(QString("Alt+%1").arg(n++)));
    a->setObjectName(QString("display:%1").arg(render::displayModeName(mode)));
    connect(a, &QAction::triggered, this, [this, mode = mode] {
      render::DisplaySettings d = viewport_->display();
      d.mode = mode;
      setDisplay(d);
    });
  }
  const auto toggle = [this](const QString& text, const QString& key, bool render::DisplaySettings::*field) {
    auto* a = new QAction(text, this);
    a->setCheckable(true);
    a->setShortcut(QKeySequence(key));
    connect(a, &QAction::toggled, this, [this, field](bool on) {
      render::DisplaySettings d = viewport_->display();
      if (d.*field != on)
      {
        d.*field = on;
        setDisplay(d);
      }
    });
    return a;
  };
  showMuscles_ = toggle(tr("Muscle &vectors"), "Alt+M", &render::DisplaySettings::showMuscles);
  showNormals_ = toggle(tr("&Normals"), "Alt+N", &render::DisplaySettings::showNormals);
  showTags_ = toggle(tr("&Tag points"), "Alt+T", &render::DisplaySettings::showTags);

  playAction_ = new QAction(tr("&Play"), this);
  playAction_->setCheckable(true);
  playAction_->setShortcut(QKeySequence(Qt::Key_Space));
  playAction_->setShortcutContext(Qt::WidgetWithChildrenShortcut); // the viewport's, not a text field's
  connect(playAction_, &QAction::triggered, playback_, &Playback::setPlaying);
  viewport_->addAction(playAction_);
  loopAction_ = new QAction(tr("&Loop"), this);
  loopAction_->setCheckable(true);
  loopAction_->setChecked(playback_->looping());
  connect(loopAction_, &QAction::toggled, playback_, &Playback::setLooping);

  nextRandom_ = new QAction(tr("&Next proposal"), this);
  nextRandom_->setShortcut(QKeySequence("Ctrl+J"));
  connect(nextRandom_, &QAction::triggered, modes_, &ModeController::proposeRandom);
  keepRandom_ = new QAction(tr("&Keep in library"), this);
  keepRandom_->setShortcut(QKeySequence("Ctrl+K"));
  connect(keepRandom_, &QAction::triggered, modes_, &ModeController::keepRandom);
  useRandom_ = new QAction(tr("&Use as pose"), this);
  connect(useRandom_, &QAction::triggered, modes_, &ModeController::useRandom);
}

void MainWindow::createMenus()
{
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&New"), QKeySequence::New, this, [this] {
    if (maybeSave())
    {
      newDocument();
    }
  });
  file->addAction(tr("New &head…"), this, &MainWindow::newHeadDialog);
  file->addAction(tr("&Open…"), QKeySequence::Open, this, &MainWindow::openDialog);
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  file->addSeparator();
  file->addAction(tr("&Save"), QKeySequence::Save, this, &MainWindow::save);
  file->addAction(tr("Save &As…"), QKeySequence::SaveAs, this, &MainWindow::saveAs);
  file->addSeparator();
  importMenu_ = file->addMenu(tr("&Import"));
  file->addAction(tr("Import &clip…"), QKeySequence("Ctrl+Shift+I"), this, &MainWindow::importClipDialog);
  file->addAction(tr("Ri&g imported mesh…"), this, &MainWindow::rigImportedMesh)
    ->setToolTip(tr("Carry the default face's rig, library and clips onto this mesh by its landmarks"));
  file->addAction(tr("&Export…"), QKeySequence("Ctrl+E"), this, &MainWindow::exportDialog);
  file->addAction(tr("Render &image…"), QKeySequence("Ctrl+R"), this, &MainWindow::renderImageDialog);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = session_.undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = session_.undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);

  viewMenu_ = menuBar()->addMenu(tr("&View"));
  for (QAction* a : displayGroup_->actions())
  {
    viewMenu_->addAction(a);
  }
  viewMenu_->addSeparator();
  viewMenu_->addAction(showMuscles_);
  viewMenu_->addAction(showNormals_);
  viewMenu_->addAction(showTags_);
  showWarpedSource_ = viewMenu_->addAction(tr("&Warped default face (after rigging)"));
  showWarpedSource_->setCheckable(true);
  showWarpedSource_->setEnabled(false);
  showWarpedSource_->setToolTip(tr("The default face as File ▸ Rig imported mesh… warped it onto this mesh, drawn "
                                   "over it as a translucent ghost, to check the fit"));
  connect(showWarpedSource_, &QAction::toggled, this, &MainWindow::updateWarpedSource);
  connect(&session_, &Session::documentReplaced, this, &MainWindow::updateWarpedSource);
  connect(session_.undoStack(), &QUndoStack::indexChanged, this,
          &MainWindow::updateWarpedSource); // after the step: the index is the one stepped to
  viewMenu_->addSeparator();
  QMenu* camera = viewMenu_->addMenu(tr("&Camera"));
  const std::pair<render::CameraPreset, QString> presets[] = {
    {render::CameraPreset::Front, tr("&Front")},
    {render::CameraPreset::Left, tr("&Left")},
    {render::CameraPreset::Right, tr("&Right")},
    {render::CameraPreset::ThreeQuarter, tr("&Three-quarter")},
    {render::CameraPreset::Top, tr("T&op")}};
  int n = 1;
  for (const auto& [preset, text] : presets)
  {
    QAction* a = camera->addAction(text, this, [this, preset = preset] { viewport_->setCameraPreset(preset); });
    a->setShortcut(QKeySequence(QString("Ctrl+%1").arg(n++)));
    a->setObjectName(QString("camera:%1").arg(static_cast<int>(preset)));
  }
  viewMenu_->addSeparator();
  QMenu* panels = viewMenu_->addMenu(tr("&Docks"));
  for (QDockWidget* d : docks_)
  {
    panels->addAction(d->toggleViewAction());
  }

  QMenu* modeMenu = menuBar()->addMenu(tr("&Mode"));
  for (QAction* a : modeGroup_->actions())
  {
    modeMenu->addAction(a);
  }
  modeMenu->addSeparator();
  modeMenu->addAction(playAction_);
  modeMenu->addAction(loopAction_);
  modeMenu->addSeparator();
  modeMenu->addAction(nextRandom_);
  modeMenu->addAction(keepRandom_);
  modeMenu->addAction(useRandom_);

  QMenu* tools = menuBar()->addMenu(tr("&Tools"));
  tools->addAction(tr("&Landmarks"), this, [this] { showLandmarksTool(true); });

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Mien"), this, &MainWindow::about);
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
  rebuildRecentMenu();
}

void MainWindow::createToolBars()
{
  QToolBar* modes = addToolBar(tr("Mode"));
  modes->setObjectName("modeToolBar");
  for (QAction* a : modeGroup_->actions())
  {
    modes->addAction(a);
  }
  modes->addSeparator();
  modes->addAction(playAction_);
  modes->addAction(loopAction_);
  modes->addSeparator();
  modes->addAction(nextRandom_);
  modes->addAction(keepRandom_);
  modes->addAction(useRandom_);
  modes->addWidget(new QLabel(tr(" every ")));
  randomInterval_ = new QSpinBox;
  randomInterval_->setRange(1, 60);
  randomInterval_->setValue(3);
  randomInterval_->setSuffix(tr(" s"));
  randomInterval_->setToolTip(tr("How often random mode proposes a new expression"));
  connect(randomInterval_, &QSpinBox::valueChanged, modes_, &ModeController::setRandomInterval);
  modes->addWidget(randomInterval_);
  modes->addWidget(new QLabel(tr(" seed ")));
  randomSeed_ = new QSpinBox;
  randomSeed_->setRange(0, 999999);
  randomSeed_->setValue(1);
  connect(randomSeed_, &QSpinBox::valueChanged, modes_,
          [this](int seed) { modes_->setRandomSeed(static_cast<std::uint64_t>(seed)); });
  modes->addWidget(randomSeed_);

  QToolBar* display = addToolBar(tr("Display"));
  display->setObjectName("displayToolBar");
  for (QAction* a : displayGroup_->actions())
  {
    display->addAction(a);
  }
  display->addSeparator();
  display->addAction(showMuscles_);
  display->addAction(showNormals_);
  display->addAction(showTags_);

  QToolBar* camera = addToolBar(tr("Camera"));
  camera->setObjectName("cameraToolBar");
  const std::pair<render::CameraPreset, QString> presets[] = {{render::CameraPreset::Front, tr("Front")},
                                                              {render::CameraPreset::Left, tr("Left")},
                                                              {render::CameraPreset::Right, tr("Right")},
                                                              {render::CameraPreset::ThreeQuarter, tr("¾")},
                                                              {render::CameraPreset::Top, tr("Top")}};
  for (const auto& [preset, text] : presets)
  {
    camera->addAction(text, this, [this, preset = preset] { viewport_->setCameraPreset(preset); });
  }
  const bool random = modes_->mode() == Mode::Random;
  nextRandom_->setEnabled(random);
  keepRandom_->setEnabled(random);
  useRandom_->setEnabled(random);
}

void MainWindow::connectSession()
{
  connect(&session_, &Session::documentReplaced, this, [this] {
    playback_->pause();
    // The scene goes first: the old one refers to the face the session has just replaced.
    viewport_->setFace(&session_.face());
    // A new face has its own parts: hide those it hides (eye shells, lash cards), and say what its
    // scene could not show.
    render::DisplaySettings display = viewport_->display();
    display.hiddenParts.clear();
    for (const model::MeshPart& part : session_.face().parts)
    {
      if (part.hidden)
      {
        display.hiddenParts.push_back(part.name);
      }
    }
    displayPanel_->setParts(session_.face().parts);
    displayPanel_->setHasTexture(!session_.face().baseColourTexture.empty() ||
                                 !session_.face().baseColourImage.empty());
    displayPanel_->setMorphTargets(session_.face().morphTargets);
    setDisplay(display);
    if (viewport_->scene() != nullptr)
    {
      for (const std::string& warning : viewport_->scene()->warnings())
      {
        message(QString::fromStdString(warning), true);
      }
    }
    composer_->setPrimitives(session_.primitives());
    composer_->setVocabularies(session_.vocabularies(), session_.document().vocabularies);
    refreshPose();
    refreshTitle();
  });
  // One edit, one evaluation: the signals of an edit only mark the pose stale, and the pose is
  // evaluated once when the whole edit is in (Session::edited). The composer's sliders are
  // rebuilt only when the set of primitives changes, not when a handle moves.
  connect(&session_, &Session::primitivesChanged, this, [this] { composer_->setPrimitives(session_.primitives()); });
  connect(&session_, &Session::vocabulariesChanged, this,
          [this] { composer_->setVocabularies(session_.vocabularies(), session_.document().vocabularies); });
  connect(&session_, &Session::rigChanged, this, [this] { viewport_->rigChanged(); });
  connect(&session_, &Session::tagsChanged, this, [this] { viewport_->tagsChanged(); });
  connect(&session_, &Session::poseChanged, this, [this] { poseStale_ = true; });
  connect(&session_, &Session::clipsChanged, this,
          [this] { poseStale_ = poseStale_ || modes_->mode() == Mode::Animation; });
  connect(&session_, &Session::edited, this, [this] {
    if (poseStale_)
    {
      poseStale_ = false;
      refreshPose();
    }
  });
  connect(&session_, &Session::fileChanged, this, &MainWindow::refreshTitle);
  connect(session_.undoStack(), &QUndoStack::indexChanged, this, [this] {
    if (session_.isModified() && !autosaveTimer_.isActive() && autosaveTimer_.interval() > 0)
    {
      autosaveTimer_.start();
    }
  });
}

void MainWindow::refreshPose()
{
  const model::PrimitiveValues values = shownValues();
  viewport_->showPose(values);
  composer_->setValues(values);
  muscles_->setPose(values);
}

void MainWindow::modeChanged(Mode mode)
{
  for (QAction* a : modeGroup_->actions())
  {
    a->setChecked(a->data().toInt() == static_cast<int>(mode));
  }
  const bool random = mode == Mode::Random;
  nextRandom_->setEnabled(random);
  keepRandom_->setEnabled(random);
  useRandom_->setEnabled(random);
  composer_->setEditable(!random); // the composer shows the proposal there, read-only
  const QString names[] = {tr("Adjust"), tr("Animation"), tr("Random")};
  status_->setText(tr("Mode: %1").arg(names[static_cast<int>(mode)]));
}

void MainWindow::setDisplay(const render::DisplaySettings& display)
{
  viewport_->setDisplay(display);
  displayPanel_->setDisplay(display);
  for (QAction* a : displayGroup_->actions())
  {
    a->setChecked(a->data().toInt() == static_cast<int>(display.mode));
  }
  const QSignalBlocker b1(showMuscles_), b2(showNormals_), b3(showTags_);
  showMuscles_->setChecked(display.showMuscles);
  showNormals_->setChecked(display.showNormals);
  showTags_->setChecked(display.showTags);
}

void MainWindow::refreshTitle()
{
  const std::filesystem::path& path = session_.filePath();
  const QString name = path.empty() ? tr("Default face") : QString::fromStdString(path.filename().string());
  setWindowTitle(QString("%1[*] — Mien").arg(name));
  setWindowModified(session_.isModified());
}

void MainWindow::message(const QString& text, bool warning)
{
  log_->append(text, warning);
  statusBar()->showMessage(text, warning ? 8000 : 4000);
}

void MainWindow::closeEvent(QCloseEvent* event)
{
  if (!maybeSave())
  {
    event->ignore();
    return;
  }
  playback_->pause();
  saveSettings();
  // A clean exit leaves nothing to recover.
  QFile::remove(QString::fromStdString(recoveryPath().string()));
  event->accept();
}

void MainWindow::restoreSettings()
{
  QSettings settings;
  if (!restoreGeometry(settings.value("window/geometry").toByteArray()))
  {
    resize(1600, 1000);
  }
  // The docks as the user left them, unless the set of docks has changed since (a layout saved
  // without the Analysis dock would put it beside the library instead of in a tab with it).
  if (settings.value("window/docksVersion", 1).toInt() == docksVersion)
  {
    restoreState(settings.value("window/state").toByteArray(), docksVersion);
  }
  render::DisplaySettings d;
  d.mode = render::displayModeFromName(settings.value("display/mode", "smooth").toString().toStdString())
             .value_or(render::DisplayMode::Smooth);
  d.showMuscles = settings.value("display/muscles", false).toBool();
  d.showNormals = settings.value("display/normals", false).toBool();
  d.showTags = settings.value("display/tags", false).toBool();
  d.showFace = settings.value("display/face", true).toBool();
  d.showLeftEye = settings.value("display/leftEye", true).toBool();
  d.showRightEye = settings.value("display/rightEye", true).toBool();
  d.subdivision = std::clamp(settings.value("display/subdivision", 0).toInt(), 0, 2);
  d.normalsEvery = std::max(0, settings.value("display/normalsEvery", 0).toInt());
  setDisplay(d);
  autosaveTimer_.setInterval(std::max(0, settings.value("autosave/seconds", 60).toInt()) * 1000);
  autosaveTimer_.setSingleShot(true);
}

void MainWindow::saveSettings()
{
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState(docksVersion));
  settings.setValue("window/docksVersion", docksVersion);
  const render::DisplaySettings d = viewport_->display();
  settings.setValue("display/mode", render::displayModeName(d.mode));
  settings.setValue("display/muscles", d.showMuscles);
  settings.setValue("display/normals", d.showNormals);
  settings.setValue("display/tags", d.showTags);
  settings.setValue("display/face", d.showFace);
  settings.setValue("display/leftEye", d.showLeftEye);
  settings.setValue("display/rightEye", d.showRightEye);
  settings.setValue("display/subdivision", d.subdivision);
  settings.setValue("display/normalsEvery", d.normalsEvery);
}

} // namespace mien::gui
