#pragma once
// The batch renders of the command line, in the library so the benchmark measures exactly what a
// user runs: the contact sheet of a library (one labelled tile per expression, one window) and a
// sequence of posed frames in one window and one scene (only the pose changes between frames).

#include "model/document/Document.h"
#include "model/pose/MorphTargets.h"
#include "model/pose/PoseEvaluator.h"
#include "render/Camera.h"
#include "render/DisplaySettings.h"
#include "render/FaceScene.h"
#include "render/OffscreenRenderer.h"
#include "render/PngQueue.h"

#include <filesystem>
#include <functional>

namespace mien::render
{

// Called after each tile or frame: (done, total).
using Progress = std::function<void(int, int)>;

struct SheetLayout
{
  int tileWidth = 280;
  int tileHeight = 320;
};

// Renders the library's contact sheet and writes it as a PNG. Throws std::runtime_error when the
// library is empty or the file cannot be written. The scene's warnings (a missing texture) are
// added to `warnings` once.
void renderContactSheet(const model::Document& doc, const SheetLayout& layout, const DisplaySettings& display,
                        CameraPreset camera, const std::filesystem::path& output, const Progress& progress = {},
                        std::vector<std::string>* warnings = nullptr);

// One window and one scene for many poses of a face.
class FrameSequence
{
public:
  // `face` must outlive the sequence.
  FrameSequence(const model::Face& face, int width, int height, const DisplaySettings& display, CameraPreset camera);
  // Evaluates and shows the pose; the camera is framed on the first one and kept after, so the
  // frames of a clip line up.
  // `morphs`: imported morph targets added over the pose (see MorphTargets.h).
  void showPose(const model::PrimitiveValues& values, const model::MorphWeights& morphs = {});
  OffscreenRenderer& window() { return window_; }
  // Renders the pose shown and writes it as PNG while the next pose is prepared (PngQueue);
  // finishWriting() waits for the last frame and reports its error.
  void writeFrame(const std::filesystem::path& path);
  void finishWriting();
  const FaceScene& scene() const { return scene_; }

private:
  const model::Face& face_;
  OffscreenRenderer window_;
  FaceScene scene_;
  model::PoseEvaluator evaluator_;
  model::PosedFace posed_;
  PngQueue frames_;
  RgbImage frame_; // the next frame is read into this (PngQueue passes images round)
  CameraPreset camera_;
  bool framed_ = false;
};

} // namespace mien::render
