#include "gui/Workstation.h"

#include "gui/AnimationPanel.h"
#include "gui/ExpressionLibraryPanel.h"
#include "gui/FaceViewport.h"
#include "gui/MainWindow.h"
#include "gui/MuscleEditor.h"
#include "gui/Playback.h"
#include "gui/ViewportWidget.h"

#include <CLI/CLI.hpp>

#include <QApplication>
#include <QPainter>
#include <QSurfaceFormat>
#include <QTimer>

#include <iostream>

namespace mien::gui
{
namespace
{

// The whole window as it shows: QWidget::grab() draws the widgets, and the 3D view, a native
// window of its own that grab() cannot see into, is read from its framebuffer and put in place.
QImage grabWholeWindow(MainWindow& window)
{
  QImage image = window.grab().toImage();
  FaceViewport* viewport = window.viewport();
  if (viewport->isVisible())
  {
    const QImage view = viewport->grabFramebuffer();
    QPainter painter(&image);
    painter.drawImage(QRect(viewport->mapTo(&window, QPoint(0, 0)), viewport->size()), view);
  }
  return image;
}

} // namespace

int runWorkstation(int argc, char** argv)
{
  CLI::App cli{"Mien: facial expressions with simulated muscles. With no subcommand, opens the workstation.\n"
               "Subcommands (see `mien SUBCOMMAND --help`): info, export, render, plugins.",
               "mien"};
  cli.set_version_flag("--version", "mien 0.1.0");
  std::string file;
  std::string importer;
  std::string screenshot;
  std::string size = "1600x1000";
  std::string expression;
  std::string clip;
  double time = -1;
  std::string mode = "adjust";
  std::string show;
  cli.add_option("FILE", file, "A project or anything an importer reads (default: the built-in face)");
  cli.add_option("--importer", importer, "Read FILE with this importer");
  cli.add_option("--screenshot", screenshot, "Save a grab of the whole window to this PNG and exit");
  cli.add_option("--size", size, "Window size for --screenshot, WIDTHxHEIGHT")->capture_default_str();
  cli.add_option("--expression", expression, "Start with this library expression applied");
  cli.add_option("--clip", clip, "Edit this clip in the curve editor");
  cli.add_option("--time", time, "Put the playhead here (seconds)");
  cli.add_option("--mode", mode, "adjust, animation or random")
    ->check(CLI::IsMember({"adjust", "animation", "random"}));
  cli.add_option("--show", show, "Also show: muscles,normals,tags (comma-separated)");
  try
  {
    cli.parse(argc, argv);
  }
  catch (const CLI::ParseError& e)
  {
    return cli.exit(e);
  }
  int width = 1600;
  int height = 1000;
  if (std::sscanf(size.c_str(), "%dx%d", &width, &height) != 2 || width < 320 || height < 240 || width > 8192 ||
      height > 8192)
  {
    std::cerr << "mien: --size: expected WIDTHxHEIGHT between 320x240 and 8192x8192, got \"" << size << "\"\n";
    return 2;
  }

  // Before the QApplication: the context VTK needs (PLATFORM.md).
  QSurfaceFormat::setDefaultFormat(ViewportWidget::vtkSurfaceFormat());
  QApplication::setOrganizationName("Mien");
  QApplication::setApplicationName("Mien");
  QApplication::setApplicationVersion("0.1.0");
  QApplication application(argc, argv);
  MainWindow window;
  const bool capturing = !screenshot.empty();
  if (capturing)
  {
    window.setInteractive(false);
    window.resize(width, height);
  }
  if (!file.empty() && !window.openFile(file, importer))
  {
    if (capturing)
    {
      return 1;
    }
  }
  if (!show.empty())
  {
    render::DisplaySettings d = window.viewport()->display();
    d.showMuscles = show.find("muscles") != std::string::npos;
    d.showNormals = show.find("normals") != std::string::npos;
    d.showTags = show.find("tags") != std::string::npos;
    window.viewport()->setDisplay(d);
  }
  if (!clip.empty())
  {
    const auto& clips = window.session().document().clips;
    for (size_t i = 0; i < clips.size(); ++i)
    {
      if (clips[i].name == clip)
      {
        window.animation()->setClipIndex(static_cast<int>(i));
      }
    }
  }
  if (time >= 0)
  {
    window.playback()->seek(time);
  }
  if (!expression.empty())
  {
    window.applyExpression(QString::fromStdString(expression));
    window.library()->select(QString::fromStdString(expression));
  }
  window.setMode(mode == "animation" ? Mode::Animation : mode == "random" ? Mode::Random : Mode::Adjust);
  window.show();
  if (!capturing)
  {
    QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });
    return application.exec();
  }

  // Wait for the viewport's first frame and the library's thumbnails, then grab everything.
  int result = 1;
  QTimer poll;
  int waited = 0;
  QObject::connect(&poll, &QTimer::timeout, &window, [&] {
    waited += 50;
    const bool ready = window.viewport()->framesDrawn() > 0 && !window.library()->thumbnailsPending();
    if (!ready && waited < 20000)
    {
      return;
    }
    poll.stop();
    const QImage image = grabWholeWindow(window);
    const QString path = QString::fromStdString(screenshot);
    const QString temporary = path + ".writing.png";
    if (image.save(temporary, "PNG") &&
        std::rename(temporary.toLocal8Bit().constData(), path.toLocal8Bit().constData()) == 0)
    {
      std::cout << "mien: wrote " << screenshot << " (" << image.width() << "x" << image.height() << ")\n";
      result = 0;
    }
    else
    {
      std::cerr << "mien: cannot write " << screenshot << '\n';
    }
    window.close();
    application.quit();
  });
  poll.start(50);
  application.exec();
  return result;
}

} // namespace mien::gui
