#include "render/BatchRender.h"

#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace mien::render
{

void renderContactSheet(const model::Document& doc, const SheetLayout& layout, const DisplaySettings& display,
                        CameraPreset camera, const std::filesystem::path& output, const Progress& progress,
                        std::vector<std::string>* warnings)
{
  const int count = doc.library.size();
  if (count == 0)
  {
    throw std::runtime_error("--sheet: the library has no expressions");
  }
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  const int rows = (count + columns - 1) / columns;
  OffscreenRenderer renderer(columns * layout.tileWidth, rows * layout.tileHeight);
  const std::vector<vtkRenderer*> tiles = renderer.tile(columns, rows);
  const model::PrimitiveSet primitives = doc.buildPrimitives();
  model::PoseEvaluator evaluator(doc.face);
  std::vector<std::unique_ptr<FaceScene>> scenes;
  model::PosedFace posed;
  for (int i = 0; i < count; ++i)
  {
    const model::Expression& expression = doc.library.expressions()[static_cast<size_t>(i)];
    const model::PrimitiveValues values = model::toValues(expression, primitives);
    evaluator.evaluate(values, posed);
    auto scene = std::make_unique<FaceScene>(doc.face);
    if (i == 0 && warnings != nullptr)
    {
      warnings->insert(warnings->end(), scene->warnings().begin(), scene->warnings().end());
    }
    scene->setDisplay(display);
    scene->setPose(posed, values);
    vtkRenderer* tile = tiles[static_cast<size_t>(i)];
    scene->addTo(tile);
    applyCameraPreset(tile, camera);
    auto label = vtkSmartPointer<vtkTextActor>::New();
    label->SetInput(expression.name.c_str());
    label->GetTextProperty()->SetFontSize(std::max(12, layout.tileHeight / 16));
    label->GetTextProperty()->SetColor(0.95, 0.95, 0.95);
    label->GetTextProperty()->SetJustificationToCentered();
    label->SetPosition(layout.tileWidth / 2.0, 8);
    tile->AddActor2D(label);
    scenes.push_back(std::move(scene));
    if (progress)
    {
      progress(i + 1, count);
    }
  }
  renderer.writePng(output);
}

FrameSequence::FrameSequence(const model::Face& face, int width, int height, const DisplaySettings& display,
                             CameraPreset camera)
  : face_(face)
  , window_(width, height)
  , scene_(face)
  , evaluator_(face)
  , camera_(camera)
{
  scene_.setDisplay(display);
  scene_.addTo(window_.renderer());
}

void FrameSequence::showPose(const model::PrimitiveValues& values, const model::MorphWeights& morphs)
{
  evaluator_.evaluate(values, posed_);
  model::addMorphTargets(face_, morphs, posed_);
  scene_.setPose(posed_, values);
  if (!framed_)
  {
    applyCameraPreset(window_.renderer(), camera_);
    framed_ = true;
  }
}

void FrameSequence::writeFrame(const std::filesystem::path& path)
{
  window_.grab(frame_);
  frame_ = frames_.write(path, std::move(frame_));
  frames_.takeWritten(); // a sequence keeps no record of its files
}

void FrameSequence::finishWriting()
{
  frames_.finish();
}

} // namespace mien::render
