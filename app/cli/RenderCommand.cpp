#include "cli/Commands.h"

#include "cli/ImageSize.h"
#include "cli/InputOptions.h"
#include "cli/PoseOptions.h"
#include "common/DocumentLoader.h"
#include "model/pose/PoseEvaluator.h"
#include "render/BatchRender.h"
#include "render/Camera.h"
#include "render/FaceScene.h"
#include "render/NormalSample.h"
#include "render/OffscreenRenderer.h"

#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <unistd.h>

namespace mien::cli
{

using app::registry;
namespace
{

struct RenderOptions
{
  InputOptions input;
  std::string output;
  std::string display = "smooth";
  std::vector<std::string> show;
  std::vector<std::string> hiddenParts;
  std::vector<std::string> shownParts;
  std::string camera = "front";
  std::string size;
  bool sheet = false;
  std::string frames; // "a:b"
  std::optional<double> fps;
  bool quiet = false;
  int subdivide = 0;
  int normalsEvery = 0; // 0: automatic
  std::string video;    // .ogv, with --clip and --frames
  PoseOptions pose;
};

std::pair<int, int> parseFrames(const std::string& text)
{
  int a = 0;
  int b = 0;
  char colon = 0;
  std::istringstream in(text);
  if (!(in >> a >> colon >> b) || colon != ':' || !in.eof() || a < 0 || b < a || b - a > 1'000'000)
  {
    throw std::runtime_error("--frames expects FIRST:LAST with 0 <= FIRST <= LAST, got \"" + text + "\"");
  }
  return {a, b};
}

// A one-line progress bar on a terminal; nothing when stderr is not one (logs stay clean).
void showProgress(int done, int total, bool quiet)
{
  if (quiet || !::isatty(2))
  {
    return;
  }
  constexpr int width = 30;
  const int filled = total == 0 ? width : done * width / total;
  std::fprintf(stderr, "\rrendering [%s%s] %d/%d", std::string(static_cast<size_t>(filled), '#').c_str(),
               std::string(static_cast<size_t>(width - filled), '.').c_str(), done, total);
  if (done == total)
  {
    std::fputc('\n', stderr);
  }
}

render::DisplaySettings parseDisplay(const RenderOptions& options)
{
  render::DisplaySettings display;
  const auto mode = render::displayModeFromName(options.display);
  if (!mode)
  {
    throw std::runtime_error("--display expects " + render::displayModeNames() + ", got \"" + options.display + "\"");
  }
  display.mode = *mode;
  if (options.subdivide < 0 || options.subdivide > 2)
  {
    throw std::runtime_error("--subdivide expects 0, 1 or 2, got " + std::to_string(options.subdivide));
  }
  display.subdivision = options.subdivide;
  if (options.normalsEvery < 0)
  {
    throw std::runtime_error("--normals-every expects 0 (automatic) or a stride of 1 or more, got " +
                             std::to_string(options.normalsEvery));
  }
  display.normalsEvery = options.normalsEvery;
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
    else if (item == "no-texture")
      display.showTexture = false;
    else
      throw std::runtime_error("--show expects muscles, normals, tags, no-face, no-eyes, no-left-eye, "
                               "no-right-eye or no-texture, got \"" +
                               item + "\"");
  }
  display.hiddenParts = options.hiddenParts;
  return display;
}

void checkPartNames(const model::Face& face, const std::vector<std::string>& names, const char* option)
{
  for (const std::string& name : names)
  {
    if (std::none_of(face.parts.begin(), face.parts.end(), [&](const model::MeshPart& p) { return p.name == name; }))
    {
      std::string known;
      for (const model::MeshPart& part : face.parts)
      {
        known += (known.empty() ? "" : ", ") + part.name;
      }
      throw std::runtime_error(std::string(option) + ": the face has no part \"" + name + "\" (" +
                               (known.empty() ? "it has no parts" : "its parts: " + known) + ")");
    }
  }
}

// Whatever the scene could not show (a missing texture) reaches the user once.
void reportSceneWarnings(const render::FaceScene& scene)
{
  for (const std::string& warning : scene.warnings())
  {
    std::cerr << "warning: " << warning << '\n';
  }
}

// One labelled tile per expression of the library, in library order: the quickest review.
void renderSheet(const model::Document& doc, const RenderOptions& options, const render::DisplaySettings& display,
                 render::CameraPreset camera)
{
  const auto [tileWidth, tileHeight] = parseImageSize(options.size.empty() ? "280x320" : options.size);
  std::vector<std::string> warnings;
  render::renderContactSheet(
    doc, {tileWidth, tileHeight}, display, camera, options.output,
    [&](int done, int total) { showProgress(done, total, options.quiet); }, &warnings);
  for (const std::string& warning : warnings)
  {
    std::cerr << "warning: " << warning << '\n';
  }
}

// The frames FIRST..LAST of the clip at the frame rate, as DIR/frame_NNNN.png, in one window.
void renderFrames(const model::Document& doc, const RenderOptions& options, const render::DisplaySettings& display,
                  render::CameraPreset camera)
{
  const model::Clip& clip = options.pose.findClip(doc);
  const auto [first, last] = parseFrames(options.frames);
  const double fps = options.fps.value_or(clip.fps);
  if (!(fps > 0 && fps <= 1000))
  {
    throw std::runtime_error("--fps expects a frame rate in (0, 1000]");
  }
  const std::filesystem::path dir(options.output);
  const bool pngs = !options.output.empty();
  std::error_code ec;
  if (pngs)
  {
    std::filesystem::create_directories(dir, ec);
    if (!std::filesystem::is_directory(dir))
    {
      throw std::runtime_error(dir.string() + ": cannot create the output folder");
    }
  }
  const auto [width, height] = parseImageSize(options.size.empty() ? "800x800" : options.size);
  const model::MorphWeights morphs = options.pose.morphWeights(doc);
  render::FrameSequence sequence(doc.face, width, height, display, camera);
  reportSceneWarnings(sequence.scene());
  render::OffscreenRenderer& renderer = sequence.window();
  for (int frame = first; frame <= last; ++frame)
  {
    sequence.showPose(options.pose.resolve(doc, frame / fps), morphs);
    if (frame == first && !options.video.empty())
    {
      renderer.beginVideo(options.video, fps);
    }
    if (pngs)
    {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%04d.png", frame);
      sequence.writeFrame(dir / name);
    }
    if (!options.video.empty())
    {
      renderer.addVideoFrame();
    }
    showProgress(frame - first + 1, last - first + 1, options.quiet);
  }
  sequence.finishWriting();
  renderer.endVideo();
}

int runRender(const RenderOptions& options)
{
  // Everything the user typed is checked before the (slow) window is created.
  const auto [width, height] = parseImageSize(options.size.empty() ? "800x800" : options.size);
  render::DisplaySettings display = parseDisplay(options);
  const auto camera = render::cameraPresetFromName(options.camera);
  if (!camera)
  {
    throw std::runtime_error("--camera expects front, left, right, three-quarter or top, got \"" + options.camera +
                             "\"");
  }
  const model::LoadedProject loaded = options.input.load();
  const model::Document& doc = loaded.document;
  checkPartNames(doc.face, display.hiddenParts, "--hide-part");
  checkPartNames(doc.face, options.shownParts, "--show-part");
  // The parts the project hides (eye shells, lash cards) stay hidden unless --show-part names them.
  for (const model::MeshPart& part : doc.face.parts)
  {
    if (part.hidden &&
        std::find(options.shownParts.begin(), options.shownParts.end(), part.name) == options.shownParts.end())
    {
      display.hiddenParts.push_back(part.name);
    }
  }
  if (options.output.empty() && (options.frames.empty() || options.video.empty()))
  {
    throw std::runtime_error("render needs -o OUT.png (or, with --frames, -o DIR and/or --video OUT.ogv)");
  }
  if (!options.video.empty() && options.frames.empty())
  {
    throw std::runtime_error("--video needs --clip and --frames");
  }
  if (options.sheet && !options.pose.morphs.empty())
  {
    throw std::runtime_error("--morph does not apply to --sheet (each tile is a library expression)");
  }
  if (options.sheet)
  {
    renderSheet(doc, options, display, *camera);
    return 0;
  }
  if (!options.frames.empty())
  {
    renderFrames(doc, options, display, *camera);
    return 0;
  }
  const model::PrimitiveValues values = options.pose.resolve(doc);
  model::PosedFace posed;
  options.pose.evaluate(doc, values, posed);

  render::OffscreenRenderer renderer(width, height);
  render::FaceScene scene(doc.face);
  reportSceneWarnings(scene);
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
  options->input.addTo(*command);
  command->add_option("-o,--output", options->output, "Output image (.png), or folder with --frames");
  command->add_option("--display,-d", options->display, render::displayModeNames())->capture_default_str();
  command
    ->add_option("--hide-part", options->hiddenParts,
                 "Leave this part of the skin out (an OBJ material, a glTF primitive; `mien import-check` "
                 "lists them); repeatable")
    ->delimiter(',');
  command
    ->add_option("--show-part", options->shownParts,
                 "Draw this part although the project hides it (eye shells, lash cards); repeatable")
    ->delimiter(',');
  command->add_option("--show", options->show, "Overlays: muscles, normals, tags; no-face, no-eyes, no-texture, ...")
    ->delimiter(',');
  command->add_option("--normals-every", options->normalsEvery,
                      "With --show normals: draw one vertex normal in N, spread evenly (1: all; default 0: "
                      "automatic, about " +
                        std::to_string(render::autoNormalCount) + ")");
  command->add_option("--camera,-c", options->camera, "front, left, right, three-quarter or top")
    ->capture_default_str();
  command->add_option("--size", options->size,
                      "Image size WIDTHxHEIGHT (800x800; with --sheet the size of one tile, 280x320)");
  command->add_flag("--sheet", options->sheet, "A contact sheet: one labelled tile per library expression");
  command->add_option("--frames", options->frames,
                      "With --clip: render frames FIRST:LAST as PNGs into the folder given by -o");
  command->add_option("--fps", options->fps, "Frame rate for --frames (default: the clip's)");
  command->add_option("--video", options->video, "With --clip and --frames: also write an Ogg Theora video (.ogv)");
  command->add_flag("--quiet,-q", options->quiet, "No progress bar");
  command->add_option("--subdivide", options->subdivide,
                      "Smooth display: show the posed skin Loop-subdivided 1 or 2 times");
  options->pose.addTo(*command, false);
  return [command, options]() { return command->parsed() ? runRender(*options) : -1; };
}

} // namespace mien::cli
