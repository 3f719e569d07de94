// The main window's file handling: open, save, import, export, render, recent files, drag and
// drop, and autosave with recovery after a crash.

#include "gui/MainWindow.h"

#include "gui/HeadDialog.h"
#include "model/base/Version.h"

#include "common/ClipImport.h"
#include "common/DocumentLoader.h"
#include "gui/AnimationPanel.h"
#include "gui/FaceViewport.h"
#include "gui/LandmarksPanel.h"
#include "gui/PluginOptionsDialog.h"
#include "model/base/AtomicFile.h"
#include "model/formats/ProjectFile.h"
#include "model/generator/DefaultFace.h"
#include "model/generator/KnownTopologies.h"
#include "model/transfer/MouthInterior.h"
#include "model/transfer/RigTransfer.h"

#include <QApplication>
#include <QDateTime>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressDialog>
#include <QSettings>
#include <QStandardPaths>
#include <QTimer>
#include <algorithm>
#include <atomic>
#include <memory>
#include <thread>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <tbb/version.h>
#include <vtkVersion.h>

namespace mien::gui
{

namespace
{

// A file dialog's filter from the registry's importers (mesh or clip): all their extensions, then
// each importer's own.
template <typename Importers>
QString filterOf(const Importers& importers, const QString& everything)
{
  QStringList patterns;
  QStringList each;
  for (const auto& importer : importers)
  {
    QStringList own;
    for (const std::string& ext : importer->extensions())
    {
      own << "*" + QString::fromStdString(ext);
    }
    patterns << own;
    each << QString("%1 (%2)").arg(QString::fromStdString(importer->name()), own.join(' '));
  }
  patterns.removeDuplicates();
  return QObject::tr("%1 (%2);;%3;;All files (*)").arg(everything, patterns.join(' '), each.join(";;"));
}

QString importFilter()
{
  return filterOf(app::registry().importers(), QObject::tr("Everything Mien reads"));
}

} // namespace

bool MainWindow::openFile(const std::filesystem::path& path, const std::string& importer,
                          const std::map<std::string, std::string>& options)
{
  try
  {
    model::LoadedProject loaded = app::loadDocument(path, importer, options);
    for (const std::string& w : loaded.warnings)
    {
      message(QString::fromStdString(w), true);
    }
    // Only a project file is saved back to where it came from; anything imported saves as new.
    const bool project = path.extension() == ".mien";
    session_.replaceDocument(std::move(loaded.document), project ? path : std::filesystem::path());
    addRecent(QString::fromStdString(path.string()));
    message(tr("Opened %1").arg(QString::fromStdString(path.string())));
    return true;
  }
  catch (const std::exception& e)
  {
    message(QString::fromStdString(e.what()), true);
    if (interactive_)
    {
      QMessageBox::critical(this, tr("Cannot open"), QString::fromStdString(e.what()));
    }
    return false;
  }
}

void MainWindow::newDocument(const model::HeadParameters& head)
{
  session_.replaceDocument(model::defaultDocument(head), {});
  head_ = head;
  const std::string described = model::describeHeadParameters(head);
  message(described.empty() ? tr("New document on the default face")
                            : tr("New document on a head with %1").arg(QString::fromStdString(described)));
}

void MainWindow::newHeadDialog()
{
  HeadDialog dialog(head_, this);
  if (dialog.exec() == QDialog::Accepted && maybeSave())
  {
    newDocument(dialog.parameters());
  }
}

bool MainWindow::saveTo(const std::filesystem::path& path)
{
  try
  {
    session_.saveAs(path);
    std::error_code ec;
    std::filesystem::remove(recoveryPath(), ec); // saved: nothing left to recover
    addRecent(QString::fromStdString(path.string()));
    message(tr("Saved %1").arg(QString::fromStdString(path.string())));
    return true;
  }
  catch (const std::exception& e)
  {
    message(QString::fromStdString(e.what()), true);
    if (interactive_)
    {
      QMessageBox::critical(this, tr("Cannot save"), QString::fromStdString(e.what()));
    }
    return false;
  }
}

bool MainWindow::save()
{
  if (session_.filePath().empty())
  {
    return saveAs();
  }
  return saveTo(session_.filePath());
}

bool MainWindow::saveAs()
{
  QString path = QFileDialog::getSaveFileName(
    this, tr("Save project"),
    session_.filePath().empty() ? "face.mien" : QString::fromStdString(session_.filePath().string()),
    tr("Mien projects (*.mien)"));
  if (path.isEmpty())
  {
    return false;
  }
  if (!path.endsWith(".mien"))
  {
    path += ".mien";
  }
  return saveTo(path.toStdString());
}

bool MainWindow::maybeSave()
{
  if (!session_.isModified() || !interactive_)
  {
    return true;
  }
  const auto answer =
    QMessageBox::warning(this, tr("Unsaved changes"), tr("The document has unsaved changes. Save them?"),
                         QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Save)
  {
    return save();
  }
  return answer == QMessageBox::Discard;
}

void MainWindow::openDialog()
{
  if (!maybeSave())
  {
    return;
  }
  const QString path = QFileDialog::getOpenFileName(this, tr("Open"), {}, importFilter());
  if (!path.isEmpty())
  {
    openFile(path.toStdString());
  }
}

void MainWindow::importDialog(const std::string& importer)
{
  if (!maybeSave())
  {
    return;
  }
  const QString path =
    QFileDialog::getOpenFileName(this, tr("Import with %1").arg(QString::fromStdString(importer)), {}, importFilter());
  if (path.isEmpty())
  {
    return;
  }
  std::optional<plugin::OptionText> options = plugin::OptionText{};
  for (const auto& candidate : app::registry().importers())
  {
    if (candidate->name() == importer)
    {
      options =
        PluginOptionsDialog::ask(this, tr("Options of %1").arg(QString::fromStdString(importer)), candidate->options());
    }
  }
  if (options)
  {
    openFile(path.toStdString(), importer, *options);
  }
}

void MainWindow::importClipDialog()
{
  const QString path = QFileDialog::getOpenFileName(
    this, tr("Import clip"), {}, filterOf(app::registry().clipImporters(), tr("Takes and lip sync")));
  if (!path.isEmpty())
  {
    importClip(path.toStdString());
  }
}

bool MainWindow::importClip(const std::filesystem::path& take)
{
  app::ImportedClip imported;
  try
  {
    const std::vector<model::Clip>& clips = session_.document().clips;
    // A name not taken: the take's, or the take's with a number.
    std::string name = take.stem().string();
    for (int n = 2; std::any_of(clips.begin(), clips.end(), [&](const model::Clip& c) { return c.name == name; }); ++n)
    {
      name = take.stem().string() + " " + std::to_string(n);
    }
    imported =
      app::importClip(take, session_.document().buildPrimitives(), session_.document().vocabularies, {}, {}, name);
  }
  catch (const std::exception& e)
  {
    message(tr("Import clip: %1").arg(QString::fromLocal8Bit(e.what())), true);
    return false;
  }
  for (const std::string& warning : imported.warnings)
  {
    message(QString::fromStdString(warning), true);
  }
  std::vector<model::Clip> clips = session_.document().clips;
  clips.push_back(imported.clip);
  const QString name = QString::fromStdString(imported.clip.name);
  session_.setClips(std::move(clips), tr("Import clip %1").arg(name));
  animation_->setClipIndex(static_cast<int>(session_.document().clips.size()) - 1);
  message(tr("Imported %1 (%2, %3 frames at %4 fps): %5 curves; strongest at %6 s: %7")
            .arg(name, QString::fromStdString(imported.importer))
            .arg(imported.frames)
            .arg(imported.fps)
            .arg(imported.clip.curves.size())
            .arg(imported.peakTime, 0, 'f', 2)
            .arg(QString::fromStdString(imported.peakReadout)));
  return true;
}

bool MainWindow::rigImportedMesh()
{
  const model::Face& target = session_.face();
  // The landmarks: the known topology's, else those placed with the Landmarks tool.
  model::Landmarks landmarks;
  model::RigTransferOptions transfer;
  QString origin;
  std::string why;
  if (const auto known = model::recogniseTopology(target.mesh, &why))
  {
    landmarks = known->landmarks;
    transfer = model::transferOptionsFor(*known);
    origin = tr("the known topology %1").arg(QString::fromStdString(known->topology->name));
  }
  else
  {
    landmarks = target.landmarks;
    origin = tr("the Landmarks tool");
  }
  const auto refuse = [this](const QString& reason) {
    const QString text =
      tr("Rig imported mesh: %1. Place the landmarks with the Landmarks tool (Tools ▸ Landmarks) and "
         "try again; nothing was changed.")
        .arg(reason);
    message(text, true);
    if (interactive_)
    {
      QMessageBox::warning(this, tr("Rig imported mesh"), text);
      showLandmarksTool(false);
    }
    return false;
  };
  if (const auto fault = model::landmarkFault(landmarks, target.mesh, "the mesh's landmarks"))
  {
    return refuse(QString::fromStdString(*fault) +
                  (why.empty() ? QString() : tr(" (not a known topology: %1)").arg(QString::fromStdString(why))));
  }
  const model::Document source = model::defaultDocument();
  if (!model::hasMouthInterior(target) && model::hasMouthInterior(source.face))
  {
    transfer.carryMouth = rigCarriesMouth_;
    if (interactive_)
    {
      transfer.carryMouth =
        QMessageBox::question(this, tr("Rig imported mesh"),
                              tr("The mesh has no mouth parts: if it is a face mask, an open mouth will show what "
                                 "is behind it. Carry the default face's teeth, gums, tongue and mouth lining in "
                                 "behind its lips? Their vertices come after the mesh's own, so the rigged mesh no "
                                 "longer has the imported mesh's vertex count."),
                              QMessageBox::Yes | QMessageBox::No, QMessageBox::No) == QMessageBox::Yes;
    }
  }
  QApplication::setOverrideCursor(Qt::WaitCursor);
  model::RigTransferReport report;
  model::Document out;
  // The transfer (a second or so on a 27k-vertex head) runs on a worker thread on copies, while
  // the window keeps drawing under a busy dialog that takes its input (so nothing can change the
  // document meanwhile).
  struct Job
  {
    model::Face result;
    model::RigTransferReport report;
    std::string error;
    std::atomic<bool> done{false};
  };
  const auto job = std::make_shared<Job>();
  std::thread worker([job, sourceFace = source.face, targetFace = target, landmarks, transfer] {
    try
    {
      job->result = model::transferRig(sourceFace, targetFace, landmarks, transfer, &job->report);
    }
    catch (const std::exception& e)
    {
      job->error = e.what();
    }
    job->done = true;
  });
  {
    QProgressDialog busy(tr("Rigging the mesh…"), QString(), 0, 0, this);
    busy.setWindowTitle(tr("Rig imported mesh"));
    busy.setWindowModality(Qt::WindowModal);
    busy.setMinimumDuration(interactive_ ? 0 : 1000000);
    QEventLoop loop;
    QTimer poll;
    connect(&poll, &QTimer::timeout, &loop, [&] {
      if (job->done)
      {
        loop.quit();
      }
    });
    poll.start(15);
    loop.exec(QEventLoop::ExcludeUserInputEvents);
  }
  worker.join();
  if (!job->error.empty())
  {
    QApplication::restoreOverrideCursor();
    return refuse(QString::fromStdString(job->error));
  }
  out.face = std::move(job->result);
  report = std::move(job->report);
  out.library = source.library;
  out.clips = source.clips;
  QApplication::restoreOverrideCursor();
  const int muscles = static_cast<int>(out.face.rig.muscles.size());
  const int tags = static_cast<int>(out.face.tags.tags().size());
  const int expressions = static_cast<int>(out.library.expressions().size());
  const int clips = static_cast<int>(out.clips.size());
  // The warped default face's skin, for View ▸ Warped default face (the inner parts left out: they
  // would hide the fit behind the teeth and eyes).
  const std::vector<int> outer = model::outerTriangles(source.face);
  warpedSourceTriangles_.resize(3, static_cast<Eigen::Index>(outer.size()));
  for (size_t i = 0; i < outer.size(); ++i)
  {
    warpedSourceTriangles_.col(static_cast<Eigen::Index>(i)) = source.face.mesh.triangles().col(outer[i]);
  }
  warpedSource_ = report.warp.apply(source.face.mesh.restPositions());
  session_.swapDocument(std::move(out), tr("Rig imported mesh"));
  warpedSourceUndoIndex_ = session_.undoStack()->index();
  showWarpedSource_->setChecked(true);
  updateWarpedSource();
  message(
    tr("Rig imported mesh: landmarks from %1 (%2 paired with the default face)").arg(origin).arg(report.landmarkPairs));
  message(tr("warp: scale %1, landmark residual RMS %2 (max %3 at %4), %5 surface pairs at RMS %6")
            .arg(report.scale, 0, 'g', 3)
            .arg(report.landmarkRms, 0, 'g', 3)
            .arg(report.landmarkMax, 0, 'g', 3)
            .arg(QString::fromStdString(report.worstLandmark))
            .arg(report.surfacePairs)
            .arg(report.surfaceRms, 0, 'g', 3));
  message(tr("rig: %1 muscles, %2 tags, %3 expressions, %4 clips").arg(muscles).arg(tags).arg(expressions).arg(clips));
  for (const std::string& note : report.notes)
  {
    message(tr("note: %1").arg(QString::fromStdString(note)));
  }
  return true;
}

void MainWindow::exportDialog()
{
  QStringList filters;
  for (const auto& exporter : app::registry().exporters())
  {
    QStringList own;
    for (const std::string& ext : exporter->extensions())
    {
      own << "*" + QString::fromStdString(ext);
    }
    filters << QString("%1 (%2)").arg(QString::fromStdString(exporter->name()), own.join(' '));
  }
  QString chosen;
  const QString path = QFileDialog::getSaveFileName(this, tr("Export the posed face"), {}, filters.join(";;"), &chosen);
  if (path.isEmpty())
  {
    return;
  }
  try
  {
    const std::string forced = chosen.section(' ', 0, 0).toStdString();
    const auto& exporter = app::registry().exporterFor(path.toStdString(), forced);
    const std::optional<plugin::OptionText> options = PluginOptionsDialog::ask(
      this, tr("Options of %1").arg(QString::fromStdString(exporter.name())), exporter.options());
    if (!options)
    {
      return;
    }
    plugin::writeWith(exporter, session_.document(), viewport_->posed(), path.toStdString(), *options);
    message(tr("Exported %1 with %2").arg(path, QString::fromStdString(exporter.name())));
  }
  catch (const std::exception& e)
  {
    message(QString::fromStdString(e.what()), true);
    if (interactive_)
    {
      QMessageBox::critical(this, tr("Cannot export"), QString::fromStdString(e.what()));
    }
  }
}

void MainWindow::renderImageDialog()
{
  const QString path = QFileDialog::getSaveFileName(this, tr("Render image"), "render.png", tr("PNG images (*.png)"));
  if (path.isEmpty())
  {
    return;
  }
  // What the viewport shows, at its size; written beside and renamed like every save.
  const QImage image = viewport_->grabFramebuffer();
  const QString temporary = path + ".writing.png";
  if (!image.save(temporary, "PNG") || !QFile::rename(temporary, path))
  {
    QFile::remove(temporary);
    if (QFile::exists(path) && image.save(temporary, "PNG"))
    {
      QFile::remove(path);
      QFile::rename(temporary, path);
    }
  }
  if (QFileInfo(path).exists())
  {
    message(tr("Rendered %1 (%2×%3)").arg(path).arg(image.width()).arg(image.height()));
  }
  else
  {
    message(tr("Cannot write %1").arg(path), true);
  }
}

void MainWindow::addRecent(const QString& path)
{
  QSettings settings;
  QStringList recent = settings.value("recentFiles").toStringList();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  recent.removeAll(absolute);
  recent.prepend(absolute);
  while (recent.size() > 10)
  {
    recent.removeLast();
  }
  settings.setValue("recentFiles", recent);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu()
{
  recentMenu_->clear();
  const QStringList recent = QSettings().value("recentFiles").toStringList();
  for (const QString& path : recent)
  {
    recentMenu_
      ->addAction(QFileInfo(path).fileName(), this,
                  [this, path] {
                    if (maybeSave())
                    {
                      openFile(path.toStdString());
                    }
                  })
      ->setToolTip(path);
  }
  recentMenu_->setEnabled(!recent.isEmpty());
  importMenu_->clear();
  for (const auto& importer : app::registry().importers())
  {
    const std::string name = importer->name();
    importMenu_->addAction(tr("%1…").arg(QString::fromStdString(name)), this, [this, name] { importDialog(name); });
  }
}

void MainWindow::about()
{
  QString plugins;
  for (const auto& p : app::registry().plugins())
  {
    plugins +=
      QString("<li>%1 %2 (%3)</li>")
        .arg(QString::fromStdString(p.name), QString::fromStdString(p.version), QString::fromStdString(p.origin));
  }
  QMessageBox::about(this, tr("About Mien"),
                     tr("<h3>Mien %11</h3><p>Facial expressions with simulated muscles (Waters' linear muscle "
                        "model).</p><p>Qt %1, VTK %2, Eigen %3.%4.%5, nlohmann-json %6.%7.%8, oneTBB %9</p>"
                        "<p>Plugins:</p><ul>%10</ul>")
                       .arg(qVersion(), vtkVersion::GetVTKVersion())
                       .arg(EIGEN_WORLD_VERSION)
                       .arg(EIGEN_MAJOR_VERSION)
                       .arg(EIGEN_MINOR_VERSION)
                       .arg(NLOHMANN_JSON_VERSION_MAJOR)
                       .arg(NLOHMANN_JSON_VERSION_MINOR)
                       .arg(NLOHMANN_JSON_VERSION_PATCH)
                       .arg(TBB_VERSION_STRING)
                       .arg(plugins)
                       .arg(QString::fromLatin1(mien::version())));
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
  if (event->mimeData()->hasUrls() && event->mimeData()->urls().front().isLocalFile())
  {
    event->acceptProposedAction();
  }
}

void MainWindow::dropEvent(QDropEvent* event)
{
  const QString path = event->mimeData()->urls().front().toLocalFile();
  event->acceptProposedAction();
  if (maybeSave())
  {
    openFile(path.toStdString());
  }
}

std::filesystem::path MainWindow::recoveryPath()
{
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  return std::filesystem::path(dir.toStdString()) / "recovery.mien";
}

void MainWindow::autosave()
{
  if (!session_.isModified())
  {
    return;
  }
  try
  {
    const std::filesystem::path path = recoveryPath();
    std::filesystem::create_directories(path.parent_path());
    // As a save, without the .bak: an image embedded in an imported file is written beside it.
    model::saveProject(session_.document(), path, /*keepBackup=*/false);
    QSettings settings;
    settings.setValue("recovery/origin", QString::fromStdString(session_.filePath().string()));
    settings.setValue("recovery/time", QDateTime::currentDateTime());
  }
  catch (const std::exception& e)
  {
    message(tr("Autosave failed: %1").arg(e.what()), true);
  }
}

bool MainWindow::recover()
{
  const std::filesystem::path path = recoveryPath();
  try
  {
    model::LoadedProject loaded = model::loadProject(path);
    const QString origin = QSettings().value("recovery/origin").toString();
    session_.replaceDocument(std::move(loaded.document), origin.toStdString());
    session_.markModified();
    message(tr("Recovered the unsaved document%1").arg(origin.isEmpty() ? QString() : tr(" of %1").arg(origin)));
    return true;
  }
  catch (const std::exception& e)
  {
    message(tr("Cannot recover: %1").arg(e.what()), true);
    return false;
  }
}

void MainWindow::offerRecovery()
{
  const std::filesystem::path path = recoveryPath();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
  {
    return;
  }
  const QDateTime when = QSettings().value("recovery/time").toDateTime();
  const auto answer = QMessageBox::question(
    this, tr("Recover unsaved work?"),
    tr("Mien did not close properly. Open the document autosaved at %1?").arg(when.toString(Qt::TextDate)),
    QMessageBox::Open | QMessageBox::Discard, QMessageBox::Open);
  if (answer == QMessageBox::Open)
  {
    recover();
  }
  else
  {
    std::filesystem::remove(path, ec);
  }
}

} // namespace mien::gui
