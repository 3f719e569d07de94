#include "gui/Workstation.h"
#include "model/base/Version.h"

#include "gui/AnimationPanel.h"
#include "gui/ExpressionComposer.h"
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
#include <QTabWidget>
#include <QTimer>

#include <iostream>
#include <optional>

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

// What the command line asks for.
struct StartOptions
{
  std::string file;
  std::string importer;
  std::string screenshot;
  std::string size = "1600x1000";
  std::string expression;
  std::string clip;
  double time = -1;
  std::string mode = "adjust";
  std::string show;
  std::string composer = "primitives";
  std::string muscle;
  std::vector<std::string> head; // NAME=VALUE: the default head's parameters
  model::HeadParameters headParameters;
  int width = 1600;
  int height = 1000;
};

// Parses the command line into `options`; returns the exit code if mien should exit now
// (--help, --version, an error).
std::optional<int> parseCommandLine(int argc, char** argv, StartOptions& options)
{
  CLI::App cli{
    "Mien: facial expressions with simulated muscles. With no subcommand, opens the workstation.\n"
    "Subcommands (see `mien SUBCOMMAND --help`): info, export, render, dataset, analyze, rig, conform, import-clip, export-clip, plugins, import-check.",
    "mien"};
  cli.set_version_flag("--version", std::string("mien ") + version());
  cli.add_option("FILE", options.file, "A project or anything an importer reads (default: the built-in face)");
  cli.add_option("--importer", options.importer, "Read FILE with this importer");
  cli.add_option("--screenshot", options.screenshot, "Save a grab of the whole window to this PNG and exit");
  cli.add_option("--size", options.size, "Window size for --screenshot, WIDTHxHEIGHT")->capture_default_str();
  cli.add_option("--expression", options.expression, "Start with this library expression applied");
  cli.add_option("--clip", options.clip, "Edit this clip in the curve editor");
  cli.add_option("--time", options.time, "Put the playhead here (seconds)");
  cli.add_option("--mode", options.mode, "adjust, animation or random")
    ->check(CLI::IsMember({"adjust", "animation", "random"}));
  cli.add_option("--show", options.show,
                 "Also show: muscles,normals,tags, and landmarks (the Landmarks tool, placing) (comma-separated)");
  cli.add_option("--composer", options.composer, "The composer's view: primitives, facs or arkit")
    ->check(CLI::IsMember({"primitives", "facs", "arkit"}));
  cli.add_option("--muscle", options.muscle, "Select this muscle in the muscle editor");
  cli.add_option("--head", options.head,
                 "NAME=VALUE[,...]: start on a head with these parameters (`mien render --help` lists them)");
  try
  {
    cli.parse(argc, argv);
  }
  catch (const CLI::ParseError& e)
  {
    return cli.exit(e);
  }
  if (std::sscanf(options.size.c_str(), "%dx%d", &options.width, &options.height) != 2 || options.width < 320 ||
      options.height < 240 || options.width > 8192 || options.height > 8192)
  {
    std::cerr << "mien: --size: expected WIDTHxHEIGHT between 320x240 and 8192x8192, got \"" << options.size << "\"\n";
    return 2;
  }
  if (!options.head.empty() && !options.file.empty())
  {
    std::cerr << "mien: --head shapes the built-in face; it does not go with FILE (" << options.file << ")\n";
    return 2;
  }
  try
  {
    options.headParameters = model::parseHeadParameters(options.head);
  }
  catch (const std::invalid_argument& e)
  {
    std::cerr << "mien: " << e.what() << '\n';
    return 2;
  }
  return std::nullopt;
}

// What to show, which clip, when and which expression, and the mode, as the options ask.
void applyStartState(MainWindow& window, const StartOptions& options)
{
  if (!options.show.empty())
  {
    render::DisplaySettings d = window.viewport()->display();
    d.showMuscles = options.show.find("muscles") != std::string::npos;
    d.showNormals = options.show.find("normals") != std::string::npos;
    d.showTags = options.show.find("tags") != std::string::npos;
    window.viewport()->setDisplay(d);
    if (options.show.find("landmarks") != std::string::npos)
    {
      window.showLandmarksTool(true);
    }
  }
  if (!options.clip.empty())
  {
    const auto& clips = window.session().document().clips;
    for (size_t i = 0; i < clips.size(); ++i)
    {
      if (clips[i].name == options.clip)
      {
        window.animation()->setClipIndex(static_cast<int>(i));
      }
    }
  }
  if (options.time >= 0)
  {
    window.playback()->seek(options.time);
  }
  if (!options.expression.empty())
  {
    window.applyExpression(QString::fromStdString(options.expression));
    window.library()->select(QString::fromStdString(options.expression));
  }
  window.composer()->views()->setCurrentIndex(options.composer == "facs" ? 1 : options.composer == "arkit" ? 2 : 0);
  if (!options.muscle.empty())
  {
    window.muscleEditor()->selectMuscle(window.session().face().rig.findMuscle(options.muscle));
  }
  const std::string& mode = options.mode;
  window.setMode(mode == "animation" ? Mode::Animation : mode == "random" ? Mode::Random : Mode::Adjust);
}

// Runs the application until the window is ready, saves its grab to `screenshot` and quits;
// returns the exit code.
int captureScreenshot(QApplication& application, MainWindow& window, const std::string& screenshot)
{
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

} // namespace

int runWorkstation(int argc, char** argv)
{
  StartOptions options;
  if (const std::optional<int> exitCode = parseCommandLine(argc, argv, options))
  {
    return *exitCode;
  }

  // Before the QApplication: the context VTK needs (PLATFORM.md).
  QSurfaceFormat::setDefaultFormat(ViewportWidget::vtkSurfaceFormat());
  QApplication::setOrganizationName("Mien");
  QApplication::setApplicationName("Mien");
  QApplication::setApplicationVersion(QString::fromLatin1(version()));
  QApplication application(argc, argv);
  MainWindow window;
  const bool capturing = !options.screenshot.empty();
  if (capturing)
  {
    window.setInteractive(false);
    window.resize(options.width, options.height);
  }
  if (!options.head.empty())
  {
    window.newDocument(options.headParameters);
  }
  if (!options.file.empty() && !window.openFile(options.file, options.importer))
  {
    if (capturing)
    {
      return 1;
    }
  }
  applyStartState(window, options);
  window.show();
  if (!capturing)
  {
    QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });
    return application.exec();
  }
  return captureScreenshot(application, window, options.screenshot);
}

} // namespace mien::gui
