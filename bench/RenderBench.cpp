// mien_render_bench: the renderer's costs on the default face at ~20k, 200k and 1M vertices.
// Needs an X server (xvfb-run -a build/bench/mien_render_bench).
//   BM_FirstFrame           window + context creation + scene + first frame
//   BM_StaticFrame          VTK rendering the same unchanged mesh: the floor
//   BM_PoseUploadAndFrame   new pose's arrays copied into VTK (setPose) + frame
//   BM_PoseUpload           setPose alone (what a pose change adds to a frame)
// Pose evaluation itself is measured by mien_bench.

#include "Camera.h"
#include "DefaultFace.h"
#include "FaceScene.h"
#include "OffscreenRenderer.h"
#include "PoseEvaluator.h"

#include <benchmark/benchmark.h>

#include <map>
#include <memory>

namespace
{

using namespace mien;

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
    const PrimitiveSet set = doc.primitives();
    values = set.defaults();
    PoseEvaluator evaluator(doc.face);
    evaluator.evaluate(values, a);
    evaluator.evaluate(toValues(*doc.library.find("Happiness"), set), b);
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

void sizes(benchmark::internal::Benchmark* b)
{
  b->ArgName("vertices")->Arg(20000)->Arg(200000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
}

} // namespace

BENCHMARK(BM_FirstFrame)->Apply(sizes)->Iterations(3);
BENCHMARK(BM_StaticFrame)->Apply(sizes);
BENCHMARK(BM_PoseUploadAndFrame)->Apply(sizes);
BENCHMARK(BM_PoseUpload)->Apply(sizes);
BENCHMARK_MAIN();
