// Expression analysis: one full fit of a library expression's pose on the default face, every
// primitive free (the goal: under a second on this machine, issue 16). Counters: the poses the
// fit evaluated, its iterations, and the residual as a share of the head's size.
//
//   build/bench/mien_bench --benchmark_filter=ExpressionFit --benchmark_repetitions=3

#include "model/analysis/ExpressionFit.h"
#include "model/generator/DefaultFace.h"
#include "model/pose/PoseEvaluator.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

namespace
{

using namespace mien::model;

const Document& defaultFaceOf(int triangles)
{
  static std::map<int, std::unique_ptr<Document>> cache;
  auto& slot = cache[triangles];
  if (!slot)
  {
    HeadParameters parameters;
    parameters.triangles = triangles;
    slot = std::make_unique<Document>(defaultDocument(parameters));
  }
  return *slot;
}

void BM_ExpressionFit(benchmark::State& state)
{
  const Document& document = defaultFaceOf(static_cast<int>(state.range(0)));
  const PrimitiveSet set(document.face.rig);
  PosedFace posed;
  PoseEvaluator::evaluateReference(document.face, toValues(*document.library.find("Anger"), set), posed);
  FitTarget target;
  target.positions = posed.positions;
  FitResult fit;
  for (auto _ : state)
  {
    fit = fitExpression(document.face, target);
    benchmark::DoNotOptimize(fit.values.data());
  }
  state.counters["vertices"] = document.face.mesh.vertexCount();
  state.counters["primitives"] = set.size();
  state.counters["poses"] = fit.evaluations;
  state.counters["iterations"] = fit.iterations;
  state.counters["rms_of_size"] = fit.rms / fit.size;
}
// 30k triangles: the default face as it ships (14.9k vertices); 40k: about 20k vertices.
BENCHMARK(BM_ExpressionFit)->ArgName("triangles")->Arg(30000)->Arg(40000)->Unit(benchmark::kMillisecond);

// A 300-frame take (ten seconds at 30 fps: a smile rising and falling, the jaw opening, a blink),
// fitted frame by frame with warm starts (the goal: under 30 s). Counters: poses per frame, the
// worst frame's residual as a share of the head's size.
void BM_SequenceFit(benchmark::State& state)
{
  const Document& document = defaultFaceOf(30000);
  const Face& face = document.face;
  const PrimitiveSet set(face.rig);
  const auto at = [&](const char* name) { return static_cast<size_t>(*set.find(name)); };
  std::vector<FitTarget> frames;
  PosedFace posed;
  for (int f = 0; f < 300; ++f)
  {
    const double t = f / 30.0;
    PrimitiveValues values = set.defaults();
    const auto smile = static_cast<float>(0.6 * (1.0 - std::cos(t * 1.3)));
    values[at("Left_Zygomatic_Major")] = smile;
    values[at("Right_Zygomatic_Major")] = smile;
    values[at("jaw")] = static_cast<float>(8.0 * std::max(0.0, std::sin(t * 2.1)));
    values[at("left_eyelid")] = values[at("right_eyelid")] = (f % 90 > 84) ? 40.0f : 0.0f;
    PoseEvaluator::evaluateReference(face, values, posed);
    frames.push_back({posed.positions, {}});
  }
  std::vector<FitResult> fits;
  for (auto _ : state)
  {
    fits = fitSequence(face, frames, {}, 1e-4f);
    benchmark::DoNotOptimize(fits.data());
  }
  int poses = 0;
  float worst = 0;
  for (const FitResult& fit : fits)
  {
    poses += fit.evaluations;
    worst = std::max(worst, fit.rms / fit.size);
  }
  state.counters["frames"] = static_cast<double>(fits.size());
  state.counters["poses_per_frame"] = static_cast<double>(poses) / static_cast<double>(fits.size());
  state.counters["worst_rms_of_size"] = worst;
}
BENCHMARK(BM_SequenceFit)->Unit(benchmark::kSecond)->Iterations(1);

} // namespace
