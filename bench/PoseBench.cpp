// mien_bench: full pose evaluation (every primitive active, normals included) on synthetic heads
// of ~1k to ~1M vertices with 18 and 40 muscles, against the floor of copying the same position
// and normal arrays. Reports vertices, muscles and ns_per_vertex_muscle (time / V / M).
//
//   build/bench/mien_bench                       # all cases
//   build/bench/mien_bench --benchmark_filter=100000/18
//   build/bench/mien_bench --benchmark_format=json

#include "model/generator/HeadGenerator.h"
#include "model/pose/PoseEvaluator.h"
#include "support/SyntheticFace.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <memory>

namespace
{

using namespace mien;
using namespace mien::model;

// Faces are expensive to build at 1M vertices: build each once.
const Face& faceFor(int vertices, int muscles)
{
  static std::map<std::pair<int, int>, std::unique_ptr<Face>> cache;
  auto& slot = cache[{vertices, muscles}];
  if (!slot)
  {
    testing::SyntheticFaceOptions options;
    options.targetVertices = vertices;
    options.musclePairs = muscles / 2;
    slot = std::make_unique<Face>(testing::makeSyntheticFace(options));
  }
  return *slot;
}

// Every primitive away from its default (the same pose for every case): muscles contracted, jaw open, lids half closed, eyes and
// head turned.
PrimitiveValues activePose(const Face& face)
{
  const PrimitiveSet set(face.rig);
  PrimitiveValues values(static_cast<size_t>(set.size()));
  for (int i = 0; i < set.size(); ++i)
  {
    values[static_cast<size_t>(i)] =
      set[i].kind == PrimitiveKind::Muscle ? 0.8f + 0.02f * static_cast<float>(i % 10) : 7.0f;
  }
  return values;
}

// Runs `step` for every iteration and reports the counters. ns_per_vertex_muscle is the wall
// time of the loop divided by iterations, vertices and muscles, in nanoseconds.
template <typename Step>
void measure(benchmark::State& state, const Face& face, Step step)
{
  step(); // first touch of the output arrays outside the timing
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state)
  {
    step();
    benchmark::ClobberMemory();
  }
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
  const double v = face.mesh.vertexCount();
  const double m = static_cast<double>(face.rig.muscles.size());
  state.counters["vertices"] = v;
  state.counters["muscles"] = m;
  state.counters["ns_per_vertex_muscle"] = ns / (static_cast<double>(state.iterations()) * v * m);
}

// The fast evaluator on `face`, every primitive active.
void measureEvaluation(benchmark::State& state, const Face& face)
{
  const PrimitiveValues values = activePose(face);
  PoseEvaluator evaluator(face);
  PosedFace posed;
  measure(state, face, [&] {
    evaluator.evaluate(values, posed);
    benchmark::DoNotOptimize(posed.positions.data());
  });
}

void BM_PoseEvaluate(benchmark::State& state)
{
  measureEvaluation(state, faceFor(static_cast<int>(state.range(0)), static_cast<int>(state.range(1))));
}

void BM_PoseReference(benchmark::State& state)
{
  const Face& face = faceFor(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const PrimitiveValues values = activePose(face);
  PosedFace posed;
  measure(state, face, [&] {
    PoseEvaluator::evaluateReference(face, values, posed);
    benchmark::DoNotOptimize(posed.positions.data());
  });
}

// The floor: copying rest positions and normals into the output arrays, nothing else.
void BM_CopyFloor(benchmark::State& state)
{
  const Face& face = faceFor(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  Eigen::Matrix3Xf positions(3, face.mesh.vertexCount());
  Eigen::Matrix3Xf normals(3, face.mesh.vertexCount());
  measure(state, face, [&] {
    positions = face.mesh.restPositions();
    normals = face.mesh.restNormals();
    benchmark::DoNotOptimize(positions.data());
    benchmark::DoNotOptimize(normals.data());
  });
}

void sizes(benchmark::internal::Benchmark* b)
{
  for (const int muscles : {18, 40})
  {
    for (const int vertices : {1000, 10000, 100000, 1000000})
    {
      b->Args({vertices, muscles});
    }
  }
  b->ArgNames({"vertices", "muscles"})->Unit(benchmark::kMicrosecond)->UseRealTime();
}

} // namespace

// The default face itself at about 20k, 200k and 1M vertices, with its 18 muscles.
void BM_DefaultFaceEvaluate(benchmark::State& state)
{
  static std::map<int, std::unique_ptr<Face>> cache;
  auto& slot = cache[static_cast<int>(state.range(0))];
  if (!slot)
  {
    slot = std::make_unique<Face>(generateHead({.triangles = 2 * static_cast<int>(state.range(0))}));
  }
  measureEvaluation(state, *slot);
}

BENCHMARK(BM_PoseEvaluate)->Apply(sizes);
BENCHMARK(BM_DefaultFaceEvaluate)
  ->ArgName("vertices")
  ->Arg(20000)
  ->Arg(200000)
  ->Arg(1000000)
  ->Unit(benchmark::kMicrosecond)
  ->UseRealTime();
BENCHMARK(BM_PoseReference)->Apply(sizes);
BENCHMARK(BM_CopyFloor)->Apply(sizes);
BENCHMARK_MAIN();
