#include "Commands.h"

#include "Camera.h"
#include "FaceScene.h"
#include "OffscreenRenderer.h"
#include "PoseEvaluator.h"
#include "PoseOptions.h"
#include "DocumentLoader.h"

#include <iostream>
#include <memory>
#include <sstream>

namespace mien::cli
{
namespace
{

struct RenderOptions
{
  std::string file;
  std::string output;
  std::string display = "smooth";
  std::vector<std::string> show;
  std::string camera = "front";
  std::string size = "800x800";
  PoseOptions pose;
};

std::pair<int, int> parseSize(const std::string& text)
{
  int w = 0;
  int h = 0;
  char x = 0;
  std::istringstream in(text);
  if (!(in >> w >> x >> h) || x != 'x' || !in.eof() || w < 16 || h < 16 || w > 8192 || h > 8192)
  {
    throw std::runtime_error("--size expects WIDTHxHEIGHT between 16 and 8192, got \"" + text + "\"");
  }
  return {w, h};
}

render::DisplaySettings parseDisplay(const RenderOptions& options)
{
  render::DisplaySettings display;
  const auto mode = render::displayModeFromName(options.display);
  if (!mode)
  {
    throw std::runtime_error("--display expects smooth, flat, wireframe, points or comic, got \"" +
                             options.display + "\"");
  }
  display.mode = *mode;
  for (const std::string& item : options.show)
  {
    if (item == "muscles")
      display.showMuscles = true;
    else if (item == "normals")
      display.showNormals = true;
    else if (item == "tags")
      display.showTags = true;
    else if (item == "no-face")
      display.showFace = false;
    else if (item == "no-eyes")
      display.showLeftEye = display.showRightEye = false;
    else if (item == "no-left-eye")
      display.showLeftEye = false;
    else if (item == "no-right-eye")
      display.showRightEye = false;
    else
      throw std::runtime_error("--show expects muscles, normals, tags, no-face, no-eyes, no-left-eye or "
                               "no-right-eye, got \"" + item + "\"");
  }
  return display;
}

int runRender(const RenderOptions& options)
{
  // Everything the user typed is checked before the (slow) window is created.
  const auto [width, height] = parseSize(options.size);
  const render::DisplaySettings display = parseDisplay(options);
  const auto camera = render::cameraPresetFromName(options.camera);
  if (!camera)
  {
    throw std::runtime_error("--camera expects front, left, right, three-quarter or top, got \"" +
                             options.camera + "\"");
  }
  const LoadedProject loaded = loadDocument(options.file);
  for (const std::string& warning : loaded.warnings)
  {
    std::cerr << "warning: " << warning << '\n';
  }
  const Document& doc = loaded.document;
  const PrimitiveValues values = options.pose.resolve(doc);
  PosedFace posed;
  PoseEvaluator(doc.face).evaluate(values, posed);

  render::OffscreenRenderer renderer(width, height);
  render::FaceScene scene(doc.face);
  scene.setDisplay(display);
  scene.setPose(posed, values);
  scene.addTo(renderer.renderer());
  render::applyCameraPreset(renderer.renderer(), *camera);
  renderer.writePng(options.output);
  return 0;
}

} // namespace

Runner addRenderCommand(CLI::App& app)
{
  auto options = std::make_shared<RenderOptions>();
  CLI::App* command = app.add_subcommand("render", "Render the posed face offscreen to a PNG (needs an X server: "
                                                   "use xvfb-run where there is none)");
  command->add_option("FILE", options->file, "A Mien project (.mien) or a Waters face data folder")->required();
  command->add_option("-o,--output", options->output, "Output image (.png)")->required();
  command->add_option("--display,-d", options->display, "smooth, flat, wireframe, points or comic")
    ->capture_default_str();
  command->add_option("--show", options->show, "Overlays: muscles, normals, tags; no-face, no-eyes, ...")
    ->delimiter(',');
  command->add_option("--camera,-c", options->camera, "front, left, right, three-quarter or top")
    ->capture_default_str();
  command->add_option("--size", options->size, "Image size WIDTHxHEIGHT")->capture_default_str();
  options->pose.addTo(*command);
  return [command, options]() { return command->parsed() ? runRender(*options) : -1; };
}

} // namespace mien::cli
