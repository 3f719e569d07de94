// Expression analysis: one full fit of a library expression's pose on the default face, every
// primitive free (the goal: under a second on this machine, issue 16). Counters: the poses the
// fit evaluated, its iterations, and the residual as a share of the head's size.
//
//   build/bench/mien_bench --benchmark_filter=ExpressionFit --benchmark_repetitions=3

#include "model/analysis/ExpressionFit.h"
#include "model/generator/DefaultFace.h"
#include "model/pose/PoseEvaluator.h"

#include <benchmark/benchmark.h>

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

} // namespace
