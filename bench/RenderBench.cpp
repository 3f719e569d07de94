// mien_render_bench: the renderer's costs on the default face at ~20k, 200k and 1M vertices.
// Needs an X server (xvfb-run -a build/bench/mien_render_bench).
//   BM_FirstFrame           window + context creation + scene + first frame
//   BM_StaticFrame          VTK rendering the same unchanged mesh: the floor
//   BM_PoseUploadAndFrame   new pose's arrays copied into VTK (setPose) + frame
//   BM_PoseUpload           setPose alone (what a pose change adds to a frame)
// Batch rates (frames or tiles per second, the `rate` counter), default face at 20k vertices:
//   BM_SequenceFloor        the static neutral mesh rendered frame after frame (`png`: and written)
//   BM_ClipFloor            the PNG sequence's own frames, each drawn to completion as a static
//                           mesh (posed and uploaded outside the timing): the sequence's floor
//   BM_PngSequence          `mien render --clip --frames`: pose, upload, render, PNG per frame
//   BM_SheetFloor           the sheet's tiled window of static scenes rendered and written
//   BM_ContactSheet         `mien render --sheet`: scenes built, posed, rendered, written
//   BM_DatasetFloor         a dataset's items (the sampler's poses) posed, uploaded and drawn to
//                           completion from each view: the bare render loop of the same views
//   BM_Dataset              `mien dataset`: the same, read back, written as PNGs, recorded in the
//                           manifest (items per second; goal: within 1.3x of the floor)
// Pose evaluation itself is measured by mien_bench.

#include "model/animation/DatasetSampler.h"
#include "model/generator/DefaultFace.h"
#include "model/pose/PoseEvaluator.h"
#include "render/BatchRender.h"
#include "render/Camera.h"
#include "render/DatasetRender.h"
#include "render/FaceScene.h"
#include "render/OffscreenRenderer.h"

#include <benchmark/benchmark.h>

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>

namespace
{

using namespace mien;
using namespace mien::model;

const Document& documentFor(int vertices)
{
  static std::map<int, std::unique_ptr<Document>> cache;
  auto& slot = cache[vertices];
  if (!slot)
  {
    slot = std::make_unique<Document>(defaultDocument({.triangles = 2 * vertices}));
  }
  return *slot;
}

struct Stage
{
  render::OffscreenRenderer renderer{800, 800};
  render::FaceScene scene;
  PosedFace a;
  PosedFace b;
  PrimitiveValues values;

  explicit Stage(const Document& doc)
    : scene(doc.face)
  {
    const PrimitiveSet set = doc.buildPrimitives();
    values = set.defaults();
    PoseEvaluator evaluator(doc.face);
    evaluator.evaluate(values, a);
    // Sadness keeps the mouth shut, as the neutral face does: both poses draw the same actors
    // (an open mouth also draws the inside of the head), so the frames differ only by the pose.
    evaluator.evaluate(toValues(*doc.library.find("Sadness"), set), b);
    scene.setPose(a, values);
    scene.addTo(renderer.renderer());
    render::applyCameraPreset(renderer.renderer(), render::CameraPreset::ThreeQuarter);
    renderer.render();
  }
};

void BM_FirstFrame(benchmark::State& state)
{
  const Document& doc = documentFor(static_cast<int>(state.range(0)));
  for (auto _ : state)
  {
    Stage stage(doc);
  }
}

void BM_StaticFrame(benchmark::State& state)
{
  Stage stage(documentFor(static_cast<int>(state.range(0))));
  for (auto _ : state)
  {
    stage.renderer.render();
  }
}

void BM_PoseUploadAndFrame(benchmark::State& state)
{
  Stage stage(documentFor(static_cast<int>(state.range(0))));
  bool flip = false;
  for (auto _ : state)
  {
    stage.scene.setPose((flip = !flip) ? stage.b : stage.a, stage.values);
    stage.renderer.render();
  }
}

void BM_PoseUpload(benchmark::State& state)
{
  Stage stage(documentFor(static_cast<int>(state.range(0))));
  bool flip = false;
  for (auto _ : state)
  {
    stage.scene.setPose((flip = !flip) ? stage.b : stage.a, stage.values);
  }
}

const std::filesystem::path& scratch()
{
  static const std::filesystem::path file = std::filesystem::temp_directory_path() / "mien-bench-frame.png";
  return file;
}

void BM_SequenceFloor(benchmark::State& state)
{
  const Document& doc = documentFor(20000);
  render::FrameSequence sequence(doc.face, 800, 800, {}, render::CameraPreset::Front);
  sequence.showPose(doc.buildPrimitives().defaults());
  for (auto _ : state)
  {
    if (state.range(0) != 0)
    {
      sequence.window().writePng(scratch()); // renders, then encodes and writes
    }
    else
    {
      sequence.window().render();
    }
  }
  state.counters["rate"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// The clip's time at `frame` (looping), as the sequence benchmark walks it.
double clipTime(const Clip& clip, int frame)
{
  const double span = std::max(1e-3, clip.endTime() - clip.startTime());
  return clip.startTime() + std::fmod(frame / clip.fps, span);
}

// The PNG sequence's set-up: one window and scene walking the first clip frame by frame. Shared
// by the sequence and its floor, so that both draw exactly the same frames.
struct ClipStage
{
  const Document& doc = documentFor(20000);
  const Clip& clip = doc.clips.front();
  const PrimitiveSet primitives = doc.buildPrimitives();
  render::FrameSequence sequence{doc.face, 800, 800, {}, render::CameraPreset::Front};
  int frame = 0;

  void showNextFrame() { sequence.showPose(clip.evaluate(clipTime(clip, frame++), primitives, primitives.defaults())); }
};

// The floor the PNG sequence is held to: the same frames (a frame with the mouth open draws the
// inside of the head too, and costs about half as much again as a shut one), each rendered by
// VTK as a static mesh. Each frame's pose is shown and drawn once outside the timing, so the
// timed render uploads nothing; it is waited for, as the sequence's read-back waits.
void BM_ClipFloor(benchmark::State& state)
{
  ClipStage stage;
  for (auto _ : state)
  {
    stage.showNextFrame();
    stage.sequence.window().renderToCompletion();
    const auto start = std::chrono::steady_clock::now();
    stage.sequence.window().renderToCompletion();
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  state.counters["rate"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_PngSequence(benchmark::State& state)
{
  ClipStage stage;
  for (auto _ : state)
  {
    stage.showNextFrame();
    stage.sequence.writeFrame(scratch());
  }
  stage.sequence.finishWriting();
  state.counters["rate"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_SheetFloor(benchmark::State& state)
{
  const Document& doc = documentFor(20000);
  const int count = doc.library.size();
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  const int rows = (count + columns - 1) / columns;
  for (auto _ : state)
  {
    // What the sheet costs without posing: the window, one static scene per tile, one frame.
    render::OffscreenRenderer window(columns * 280, rows * 320);
    const std::vector<vtkRenderer*> tiles = window.tile(columns, rows);
    std::vector<std::unique_ptr<render::FaceScene>> scenes;
    for (int i = 0; i < count; ++i)
    {
      scenes.push_back(std::make_unique<render::FaceScene>(doc.face));
      scenes.back()->addTo(tiles[static_cast<size_t>(i)]);
      render::applyCameraPreset(tiles[static_cast<size_t>(i)], render::CameraPreset::Front);
    }
    window.writePng(scratch());
  }
  state.counters["rate"] =
    benchmark::Counter(static_cast<double>(state.iterations() * count), benchmark::Counter::kIsRate);
}

void BM_ContactSheet(benchmark::State& state)
{
  const Document& doc = documentFor(20000);
  for (auto _ : state)
  {
    render::renderContactSheet(doc, {}, {}, render::CameraPreset::Front, scratch());
  }
  state.counters["rate"] =
    benchmark::Counter(static_cast<double>(state.iterations() * doc.library.size()), benchmark::Counter::kIsRate);
}

// The dataset both run: 40 items of the default face (20k vertices), front and three-quarter, 512x512.
render::DatasetSpec benchDataset()
{
  render::DatasetSpec spec;
  spec.count = 40;
  spec.seed = 7;
  spec.views = {"front", "three-quarter"};
  spec.lights = {"studio"};
  spec.source = "default face";
  spec.mienVersion = "bench";
  return spec;
}

void BM_DatasetFloor(benchmark::State& state)
{
  const Document& doc = documentFor(20000);
  const render::DatasetSpec spec = benchDataset();
  const PrimitiveSet primitives = doc.buildPrimitives();
  for (auto _ : state)
  {
    // The same set-up as a shard: window, scene, each view's camera framed on the rest pose.
    render::OffscreenRenderer window(spec.width, spec.height);
    render::FaceScene scene(doc.face);
    scene.addTo(window.renderer());
    PoseEvaluator evaluator(doc.face);
    PosedFace posed;
    evaluator.evaluate(primitives.defaults(), posed);
    scene.setPose(posed, primitives.defaults());
    std::vector<vtkSmartPointer<vtkCamera>> cameras;
    for (const render::CameraPreset preset : {render::CameraPreset::Front, render::CameraPreset::ThreeQuarter})
    {
      render::applyCameraPreset(window.renderer(), preset);
      cameras.push_back(vtkSmartPointer<vtkCamera>::New());
      cameras.back()->DeepCopy(window.renderer()->GetActiveCamera());
    }
    for (std::uint64_t i = 0; i < spec.count; ++i)
    {
      const PrimitiveValues values =
        datasetItemValues(DatasetSampler::libraryMix, spec.seed, i, doc.library, primitives);
      evaluator.evaluate(values, posed);
      scene.setPose(posed, values);
      for (const auto& camera : cameras)
      {
        window.renderer()->GetActiveCamera()->DeepCopy(camera);
        window.renderer()->GetActiveCamera()->Modified();
        window.renderer()->ResetCameraClippingRange();
        window.renderToCompletion();
      }
    }
  }
  state.counters["rate"] =
    benchmark::Counter(static_cast<double>(state.iterations() * benchDataset().count), benchmark::Counter::kIsRate);
}

void BM_Dataset(benchmark::State& state)
{
  const Document& doc = documentFor(20000);
  const render::DatasetSpec spec = benchDataset();
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "mien-bench-dataset";
  for (auto _ : state)
  {
    state.PauseTiming();
    std::filesystem::remove_all(folder);
    state.ResumeTiming();
    render::renderDatasetShard(doc, spec, {}, {}, folder);
  }
  std::filesystem::remove_all(folder);
  state.counters["rate"] =
    benchmark::Counter(static_cast<double>(state.iterations() * spec.count), benchmark::Counter::kIsRate);
}

void sizes(benchmark::internal::Benchmark* b)
{
  b->ArgName("vertices")->Arg(20000)->Arg(200000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
}

} // namespace

BENCHMARK(BM_FirstFrame)->Apply(sizes)->Iterations(3);
BENCHMARK(BM_StaticFrame)->Apply(sizes);
BENCHMARK(BM_PoseUploadAndFrame)->Apply(sizes);
BENCHMARK(BM_PoseUpload)->Apply(sizes);
BENCHMARK(BM_SequenceFloor)->ArgName("png")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ClipFloor)->Unit(benchmark::kMillisecond)->UseManualTime();
BENCHMARK(BM_PngSequence)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SheetFloor)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK(BM_ContactSheet)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK(BM_DatasetFloor)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_Dataset)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_MAIN();
